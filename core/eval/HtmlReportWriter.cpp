// reportToHtml: the evaluation report for people — one self-contained page (inline CSS and SVG,
// no scripts, no external assets) with a Table 8 style summary, per-class IoU bars and a
// row-normalised confusion-matrix heat map for all clouds and for each cloud.

#include "core/eval/EvaluationReport.h"
#include "core/eval/ReportWriters.h"

#include <cstdio>

namespace trestle
{
namespace
{

std::string escape(const std::string& s) { return escapeHtml(s); }

std::string format(const char* fmt, double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string percent(const std::optional<double>& v)
{
  return v ? format("%.3f", *v * 100.0) : std::string("n/a");
}

std::string count(std::uint64_t n)
{
  // Thousands separators, as the paper's tables print point counts.
  std::string digits = std::to_string(n);
  std::string out;
  for (std::size_t i = 0; i < digits.size(); ++i)
  {
    if (i && (digits.size() - i) % 3 == 0)
      out += ',';
    out += digits[i];
  }
  return out;
}

std::string hexColor(const std::array<std::uint8_t, 3>& rgb)
{
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buf;
}

std::string iouBars(const SegmentationMetrics& m, const ClassSchema& schema)
{
  const int labelWidth = 150, barWidth = 320, rowHeight = 28, top = 24;
  const int height = top + rowHeight * static_cast<int>(m.classes.size()) + 10;
  const int width = labelWidth + barWidth + 90;
  std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='" + std::to_string(width) +
    "' height='" + std::to_string(height) + "' role='img' aria-label='IoU per class'>";
  for (int pct = 0; pct <= 100; pct += 25)
  {
    const int x = labelWidth + barWidth * pct / 100;
    svg += "<line x1='" + std::to_string(x) + "' y1='" + std::to_string(top - 4) + "' x2='" +
      std::to_string(x) + "' y2='" + std::to_string(height - 8) +
      "' stroke='#ddd'/><text x='" + std::to_string(x) + "' y='14' font-size='11' "
      "text-anchor='middle' fill='#666'>" + std::to_string(pct) + "%</text>";
  }
  for (std::size_t i = 0; i < m.classes.size(); ++i)
  {
    const ClassMetrics& c = m.classes[i];
    const int y = top + rowHeight * static_cast<int>(i);
    svg += "<text x='" + std::to_string(labelWidth - 8) + "' y='" + std::to_string(y + 18) +
      "' font-size='13' text-anchor='end'>" + escape(c.name) + "</text>";
    if (c.iou)
    {
      const int w = static_cast<int>(barWidth * *c.iou + 0.5);
      svg += "<rect x='" + std::to_string(labelWidth) + "' y='" + std::to_string(y + 4) +
        "' width='" + std::to_string(w) + "' height='" + std::to_string(rowHeight - 8) +
        "' fill='" + hexColor(schema.color(c.id)) + "'/>";
      svg += "<text x='" + std::to_string(labelWidth + w + 6) + "' y='" + std::to_string(y + 18) +
        "' font-size='12'>" + percent(c.iou) + "</text>";
    }
    else
    {
      svg += "<text x='" + std::to_string(labelWidth + 6) + "' y='" + std::to_string(y + 18) +
        "' font-size='12' fill='#888'>n/a (absent and never predicted)</text>";
    }
  }
  return svg + "</svg>";
}

std::string heatMap(const ConfusionMatrix& matrix)
{
  const std::size_t k = matrix.classCount();
  bool anyInvalid = false;
  for (std::size_t t = 0; t < k; ++t)
    anyInvalid = anyInvalid || matrix.invalidPredictions(t) > 0;
  const std::size_t columns = k + (anyInvalid ? 1 : 0);
  const int labelWidth = 130, cell = 92, cellHeight = 46, top = 70;
  const int width = labelWidth + cell * static_cast<int>(columns) + 10;
  const int height = top + cellHeight * static_cast<int>(k) + 10;
  const auto& classes = matrix.schema().classes();
  std::string svg = "<svg xmlns='http://www.w3.org/2000/svg' width='" + std::to_string(width) +
    "' height='" + std::to_string(height) + "' role='img' aria-label='confusion matrix'>";
  svg += "<text x='" + std::to_string(labelWidth + cell * static_cast<int>(columns) / 2) +
    "' y='16' font-size='12' text-anchor='middle' fill='#555'>predicted class</text>";
  svg += "<text x='12' y='" + std::to_string(top + cellHeight * static_cast<int>(k) / 2) +
    "' font-size='12' fill='#555' transform='rotate(-90 12 " +
    std::to_string(top + cellHeight * static_cast<int>(k) / 2) +
    ")' text-anchor='middle'>truth class</text>";
  for (std::size_t p = 0; p < columns; ++p)
  {
    const std::string name = p < k ? classes[p].name : std::string("outside schema");
    svg += "<text x='" + std::to_string(labelWidth + cell * static_cast<int>(p) + cell / 2) +
      "' y='" + std::to_string(top - 10) + "' font-size='12' text-anchor='middle'>" +
      escape(name) + "</text>";
  }
  for (std::size_t t = 0; t < k; ++t)
  {
    std::uint64_t rowTotal = matrix.invalidPredictions(t);
    for (std::size_t p = 0; p < k; ++p)
      rowTotal += matrix.count(t, p);
    const int y = top + cellHeight * static_cast<int>(t);
    svg += "<text x='" + std::to_string(labelWidth - 8) + "' y='" +
      std::to_string(y + cellHeight / 2 + 4) + "' font-size='12' text-anchor='end'>" +
      escape(classes[t].name) + "</text>";
    for (std::size_t p = 0; p < columns; ++p)
    {
      const std::uint64_t n = p < k ? matrix.count(t, p) : matrix.invalidPredictions(t);
      const double f = rowTotal ? static_cast<double>(n) / static_cast<double>(rowTotal) : 0.0;
      // White to dark blue by the share of the truth row; the diagonal reads as recall.
      const int r = static_cast<int>(255 - f * (255 - 24));
      const int g = static_cast<int>(255 - f * (255 - 64));
      const int b = static_cast<int>(255 - f * (255 - 140));
      char fill[8];
      std::snprintf(fill, sizeof fill, "#%02x%02x%02x", r, g, b);
      const int x = labelWidth + cell * static_cast<int>(p);
      const char* ink = f > 0.5 ? "#fff" : "#222";
      svg += "<rect x='" + std::to_string(x) + "' y='" + std::to_string(y) + "' width='" +
        std::to_string(cell - 2) + "' height='" + std::to_string(cellHeight - 2) + "' fill='" +
        fill + "' stroke='#ccc'/>";
      svg += "<text x='" + std::to_string(x + cell / 2) + "' y='" + std::to_string(y + 19) +
        "' font-size='12' text-anchor='middle' fill='" + ink + "'>" + count(n) + "</text>";
      svg += "<text x='" + std::to_string(x + cell / 2) + "' y='" + std::to_string(y + 35) +
        "' font-size='10' text-anchor='middle' fill='" + ink + "'>" +
        (rowTotal ? format("%.1f%%", f * 100.0) : std::string("–")) + "</text>";
    }
  }
  return svg + "</svg>";
}

std::string classTable(const SegmentationMetrics& m)
{
  std::string html = "<table><tr><th>class</th><th>IoU %</th><th>precision %</th>"
                     "<th>recall %</th><th>truth points</th><th>predicted points</th>"
                     "<th>TP</th><th>FP</th><th>FN</th></tr>";
  for (const ClassMetrics& c : m.classes)
    html += "<tr><td>" + escape(c.name) + "</td><td>" + percent(c.iou) + "</td><td>" +
      percent(c.precision) + "</td><td>" + percent(c.recall) + "</td><td>" +
      count(c.truthPoints) + "</td><td>" + count(c.predictedPoints) + "</td><td>" +
      count(c.truePositives) + "</td><td>" + count(c.falsePositives) + "</td><td>" +
      count(c.falseNegatives) + "</td></tr>";
  return html + "</table>";
}

std::string ignoredNote(const ConfusionMatrix& matrix, const SegmentationMetrics& m)
{
  std::string note = "<p class='note'>" + count(m.evaluatedPoints) + " points evaluated";
  if (m.ignoredPoints)
  {
    note += "; " + count(m.ignoredPoints) + " ignored (truth not a class of the schema:";
    for (int id = 0; id < 256; ++id)
      if (matrix.ignoredByTruthId()[id])
        note += " id " + std::to_string(id) + " × " + count(matrix.ignoredByTruthId()[id]);
    note += ")";
  }
  if (m.invalidPredictions)
    note += "; " + count(m.invalidPredictions) +
      " labelled points predicted outside the schema (counted as false negatives)";
  return note + ".</p>";
}

std::string section(const ConfusionMatrix& matrix, const SegmentationMetrics& m)
{
  return ignoredNote(matrix, m) +
    "<div class='charts'><figure>" + iouBars(m, matrix.schema()) +
    "<figcaption>IoU per class (Eq. 5)</figcaption></figure><figure>" + heatMap(matrix) +
    "<figcaption>confusion matrix, colour = share of the truth row</figcaption></figure></div>" +
    classTable(m);
}

} // namespace

std::string reportToHtml(const EvaluationReport& report)
{
  const ClassSchema& schema = report.schema();
  std::string html = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Trestle segmentation report</title>
<style>
body{font-family:system-ui,-apple-system,"Segoe UI",sans-serif;margin:24px 32px;color:#222}
h1{font-size:22px;margin-bottom:4px}h2{font-size:18px;margin-top:28px}h3{font-size:16px}
table{border-collapse:collapse;margin:8px 0 16px}td,th{border:1px solid #ccc;padding:4px 10px;
text-align:right}th{background:#f2f2f2}td:first-child,th:first-child{text-align:left}
tr.total td{font-weight:600;background:#f8f8f8}.note{color:#555;font-size:13px}
.charts{display:flex;flex-wrap:wrap;gap:32px}figure{margin:0}figcaption{font-size:12px;
color:#666;text-align:center}details{margin:12px 0}summary{cursor:pointer;font-weight:600}
</style></head><body>
)";
  html += "<h1>Segmentation report</h1><p class='note'>Schema <b>" + escape(schema.name()) +
    "</b>, " + std::to_string(report.clouds().size()) +
    " cloud(s). IoU = TP / (TP + FP + FN); n/a when a class is absent from the truth and never "
    "predicted, and then left out of mIoU. Points whose truth is not a class of the schema are "
    "ignored. &ldquo;All clouds&rdquo; pools the points of every cloud.</p>";

  html += "<h2>IoU per cloud (%)</h2><table><tr><th>cloud</th>";
  for (const ClassInfo& info : schema.classes())
    html += "<th>" + escape(info.name) + "</th>";
  html += "<th>mIoU</th><th>overall accuracy</th><th>points evaluated</th><th>ignored</th></tr>";
  auto summaryRow = [&](const std::string& name, const SegmentationMetrics& m, bool total)
  {
    std::string row = total ? "<tr class='total'>" : "<tr>";
    row += "<td>" + escape(name) + "</td>";
    for (const ClassMetrics& c : m.classes)
      row += "<td>" + percent(c.iou) + "</td>";
    return row + "<td>" + percent(m.meanIou) + "</td><td>" + percent(m.overallAccuracy) +
      "</td><td>" + count(m.evaluatedPoints) + "</td><td>" + count(m.ignoredPoints) +
      "</td></tr>";
  };
  for (const CloudEvaluation& c : report.clouds())
    html += summaryRow(c.name, c.metrics, false);
  html += summaryRow("All clouds", report.totalMetrics(), true) + "</table>";

  html += "<h2>All clouds</h2>" + section(report.totalMatrix(), report.totalMetrics());
  html += "<h2>Per cloud</h2>";
  for (const CloudEvaluation& c : report.clouds())
    html += "<details><summary>" + escape(c.name) + " — mIoU " + percent(c.metrics.meanIou) +
      " %</summary><p class='note'>truth: " + escape(c.truthSource) + "<br>prediction: " +
      escape(c.predictionSource) + "</p>" + section(c.matrix, c.metrics) + "</details>";
  return html + "</body></html>\n";
}

std::string escapeHtml(const std::string& text)
{
  std::string out;
  out.reserve(text.size());
  for (char c : text)
    switch (c)
    {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  return out;
}

} // namespace trestle
