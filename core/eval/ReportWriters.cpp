#include "core/eval/ReportWriters.h"

#include "core/util/AtomicFile.h"
#include "core/util/Error.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <system_error>

namespace trestle
{

ReportFormat reportFormatFor(const std::filesystem::path& file)
{
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json")
    return ReportFormat::Json;
  if (ext == ".csv")
    return ReportFormat::Csv;
  if (ext == ".html" || ext == ".htm")
    return ReportFormat::Html;
  throw FileError(file, "unknown report format '" + ext + "' (use .json, .csv or .html)");
}

void writeReport(const EvaluationReport& report, const std::filesystem::path& file)
{
  const ReportFormat format = reportFormatFor(file);
  const std::string text = format == ReportFormat::Json ? reportToJson(report)
    : format == ReportFormat::Csv                       ? reportToCsv(report)
                                                        : reportToHtml(report);
  writeFileAtomically(file, text);
}

} // namespace trestle
