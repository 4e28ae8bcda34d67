#pragma once
// Report formats of an EvaluationReport, all rendered from the same figures: JSON for machines,
// CSV for spreadsheets, a self-contained HTML page for people (per-class IoU bars and a
// confusion-matrix heat map, inline CSS and SVG, no external assets).
//
// Undefined figures (see SegmentationMetrics.h) are JSON null and "n/a" in CSV and HTML.
// JSON holds fractions in [0, 1]; CSV and HTML hold percentages, as the paper's tables do.

#include <filesystem>
#include <string>

namespace trestle
{

class EvaluationReport;

enum class ReportFormat
{
  Json,
  Csv,
  Html
};

std::string reportToJson(const EvaluationReport& report);
std::string reportToCsv(const EvaluationReport& report);
std::string reportToHtml(const EvaluationReport& report);
/// `text` with & < > " ' escaped, for HTML text and attribute values (every HTML report uses it).
std::string escapeHtml(const std::string& text);
/// `text` as one CSV field (RFC 4180: quoted when it holds a comma, quote or line break).
std::string csvField(const std::string& text);

/// The format for a file name's extension (.json, .csv, .html/.htm); throws Error otherwise.
ReportFormat reportFormatFor(const std::filesystem::path& file);

/// Writes the report in the format its extension names, atomically (temporary file + rename).
/// Throws FileError naming the file when it cannot be written.
void writeReport(const EvaluationReport& report, const std::filesystem::path& file);

} // namespace trestle
