#include "core/batch/BatchReport.h"

#include "core/eval/ConfusionMatrix.h"
#include "core/eval/ReportWriters.h"
#include "core/util/AtomicFile.h"
#include "core/util/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace trestle::batch
{
namespace fs = std::filesystem;
using nlohmann::json;

namespace
{

std::string fixed(double v, int digits)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string percentOrNa(const std::optional<double>& v)
{
  return v ? fixed(*v * 100.0, 2) : std::string("n/a");
}

json optionalJson(const std::optional<double>& v)
{
  return v ? json(*v) : json(nullptr);
}

json metricsJson(const SegmentationMetrics& m)
{
  json j;
  j["miou"] = optionalJson(m.meanIou);
  j["overall_accuracy"] = optionalJson(m.overallAccuracy);
  j["evaluated_points"] = m.evaluatedPoints;
  json iou = json::object();
  for (const ClassMetrics& c : m.classes)
    iou[c.name] = optionalJson(c.iou);
  j["iou"] = iou;
  return j;
}

std::string relativeIfExists(const fs::path& file, const fs::path& outDir)
{
  std::error_code ec;
  if (!fs::exists(file, ec))
    return {};
  return file.lexically_relative(outDir).generic_string();
}

} // namespace

double lowConfidenceShare(const std::vector<std::uint64_t>& histogram, double threshold)
{
  std::uint64_t low = 0, total = 0;
  const int below = static_cast<int>(std::lround(threshold * double(histogram.size())));
  for (std::size_t b = 0; b < histogram.size(); ++b)
  {
    total += histogram[b];
    if (static_cast<int>(b) < below)
      low += histogram[b];
  }
  return total ? double(low) / double(total) : 0.0;
}

Inventory buildInventory(const Manifest& manifest, const fs::path& outDir,
  const std::vector<std::optional<BridgeResult>>& results, const ClassSchema& schema,
  double lowConfidenceThreshold)
{
  Inventory inv{ schema, lowConfidenceThreshold, {}, std::nullopt, 0 };
  ConfusionMatrix pooled(schema);
  bool anyTruth = false;
  for (std::size_t i = 0; i < manifest.bridges.size(); ++i)
  {
    const BridgeEntry& entry = manifest.bridges[i];
    const std::optional<BridgeResult>& result = i < results.size() ? results[i] : std::nullopt;
    InventoryRow row;
    row.name = entry.name;
    row.cloud = entry.cloud.string();
    const BridgePaths paths = bridgePaths(outDir, entry.name);
    if (entry.problem.empty()) // a duplicate's folder and log are the other bridge's
      row.log = relativeIfExists(paths.log, outDir);
    if (!entry.problem.empty())
      row.error = "manifest line " + std::to_string(entry.line) + ": " + entry.problem;
    else if (!result)
      row.error = "no result (not run yet, or the task ended without writing one)";
    else if (!result->ok())
      row.error = result->error;
    else
    {
      row.ok = true;
      row.stats = result->stats;
      row.project = relativeIfExists(paths.project, outDir);
      row.prediction = relativeIfExists(paths.prediction, outDir);
      row.iouReport = relativeIfExists(paths.iouHtml, outDir);
      for (const ClassInfo& c : schema.classes())
      {
        const auto it = row.stats.predictedPoints.find(c.id);
        const std::uint64_t n = it == row.stats.predictedPoints.end() ? 0 : it->second;
        row.classShares.push_back(row.stats.points ? double(n) / double(row.stats.points) : 0.0);
      }
      row.lowConfidenceShare =
        lowConfidenceShare(row.stats.confidenceHistogram, lowConfidenceThreshold);
      if (row.stats.hasTruth)
      {
        ConfusionMatrix matrix(schema);
        for (const auto& [pair, n] : row.stats.truthPairs)
          matrix.addCount(static_cast<std::uint8_t>(pair.first),
            static_cast<std::uint8_t>(pair.second), n);
        row.metrics = SegmentationMetrics::fromMatrix(matrix);
        pooled.merge(matrix);
        anyTruth = true;
      }
    }
    if (!row.ok)
      ++inv.failed;
    inv.rows.push_back(std::move(row));
  }
  if (anyTruth)
    inv.pooled = SegmentationMetrics::fromMatrix(pooled);
  std::stable_sort(inv.rows.begin(), inv.rows.end(),
    [](const InventoryRow& a, const InventoryRow& b)
    {
      if (a.ok != b.ok)
        return !a.ok;
      if (a.lowConfidenceShare != b.lowConfidenceShare)
        return a.lowConfidenceShare > b.lowConfidenceShare;
      return a.name < b.name;
    });
  return inv;
}

std::string inventoryToJson(const Inventory& inv)
{
  json j;
  j["schema"] = inv.schema.name();
  j["low_confidence_threshold"] = inv.lowConfidenceThreshold;
  j["bridges_total"] = inv.rows.size();
  j["bridges_failed"] = inv.failed;
  json rows = json::array();
  for (const InventoryRow& r : inv.rows)
  {
    json row;
    row["name"] = r.name;
    row["cloud"] = r.cloud;
    row["status"] = r.ok ? "ok" : "failed";
    if (!r.ok)
      row["error"] = r.error;
    if (!r.log.empty())
      row["log"] = r.log;
    if (r.ok)
    {
      row["project"] = r.project;
      row["prediction"] = r.prediction;
      row["points"] = r.stats.points;
      row["superpoints"] = r.stats.superpoints;
      json shares = json::object();
      for (std::size_t c = 0; c < inv.schema.classes().size(); ++c)
        shares[inv.schema.classes()[c].name] = r.classShares[c];
      row["class_shares"] = shares;
      row["mean_confidence"] = r.stats.meanConfidence;
      row["low_confidence_share"] = r.lowConfidenceShare;
      row["seconds"] = r.stats.seconds;
      row["peak_rss_bytes"] = r.stats.peakRssBytes;
      if (r.metrics)
      {
        row["iou_report"] = r.iouReport;
        row["metrics"] = metricsJson(*r.metrics);
      }
    }
    rows.push_back(row);
  }
  j["bridges"] = rows;
  j["pooled_metrics"] = inv.pooled ? metricsJson(*inv.pooled) : json(nullptr);
  return j.dump(2) + "\n";
}

std::string inventoryToCsv(const Inventory& inv)
{
  std::string out = "name,status,points";
  for (const ClassInfo& c : inv.schema.classes())
    out += "," + csvField(c.name + " %");
  out += ",mean confidence,low confidence %,mIoU %";
  for (const ClassInfo& c : inv.schema.classes())
    out += "," + csvField("IoU " + c.name + " %");
  out += ",project,error\n";
  auto row = [&](const std::string& name, const std::string& status, const InventoryRow* r,
               const std::optional<SegmentationMetrics>& m)
  {
    out += csvField(name) + "," + status + ",";
    out += r && r->ok ? std::to_string(r->stats.points) : "";
    for (std::size_t c = 0; c < inv.schema.classes().size(); ++c)
      out += "," + (r && r->ok ? fixed(r->classShares[c] * 100.0, 2) : std::string());
    out += "," + (r && r->ok ? fixed(r->stats.meanConfidence, 4) : std::string());
    out += "," + (r && r->ok ? fixed(r->lowConfidenceShare * 100.0, 2) : std::string());
    out += "," + (m ? percentOrNa(m->meanIou) : std::string());
    for (std::size_t c = 0; c < inv.schema.classes().size(); ++c)
      out += "," + (m && c < m->classes.size() ? percentOrNa(m->classes[c].iou) : std::string());
    out += "," + csvField(r ? r->project : "") + "," + csvField(r ? r->error : "") + "\n";
  };
  for (const InventoryRow& r : inv.rows)
    row(r.name, r.ok ? "ok" : "failed", &r, r.metrics);
  if (inv.pooled)
    row("all bridges with a truth", "pooled", nullptr, inv.pooled);
  return out;
}

std::string inventoryToHtml(const Inventory& inv)
{
  std::string h = "<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
                  "<title>Bridge inventory</title><style>"
                  "body{font-family:sans-serif;margin:2em;color:#222}"
                  "table{border-collapse:collapse;font-size:14px}"
                  "th,td{border:1px solid #ccc;padding:4px 8px;text-align:right}"
                  "td.l,th.l{text-align:left}tr.failed td{background:#fde2e2}"
                  ".bar{display:inline-block;height:10px;background:#c0392b;vertical-align:middle}"
                  ".note{color:#555;font-size:13px}</style></head><body>\n";
  h += "<h1>Bridge inventory</h1>\n<p class='note'>" + std::to_string(inv.rows.size()) +
    " bridges, " + std::to_string(inv.failed) + " failed. Sorted by the share of points whose "
    "confidence is below " + fixed(inv.lowConfidenceThreshold, 2) +
    ": review the first bridges first. Open a project in Trestle with File &gt; Open Project "
    "(or with the link, when .trestle files open with Trestle).</p>\n";
  h += "<table><tr><th class='l'>bridge</th><th>points</th>";
  for (const ClassInfo& c : inv.schema.classes())
    h += "<th>" + escapeHtml(c.name) + " %</th>";
  h += "<th>mean confidence</th><th class='l'>low confidence %</th><th>mIoU %</th>"
       "<th class='l'>files</th></tr>\n";
  for (const InventoryRow& r : inv.rows)
  {
    if (!r.ok)
    {
      h += "<tr class='failed'><td class='l'>" + escapeHtml(r.name) + "</td><td colspan='" +
        std::to_string(inv.schema.classes().size() + 4) + "' class='l'>failed: " +
        escapeHtml(r.error) + "</td><td class='l'>" +
        (r.log.empty() ? std::string() : "<a href='" + escapeHtml(r.log) + "'>log</a>") +
        "</td></tr>\n";
      continue;
    }
    h += "<tr><td class='l'>" + escapeHtml(r.name) + "</td><td>" +
      std::to_string(r.stats.points) + "</td>";
    for (double s : r.classShares)
      h += "<td>" + fixed(s * 100.0, 1) + "</td>";
    h += "<td>" + fixed(r.stats.meanConfidence, 3) + "</td><td class='l'><span class='bar' "
      "style='width:" + fixed(r.lowConfidenceShare * 100.0, 0) + "px'></span> " +
      fixed(r.lowConfidenceShare * 100.0, 1) + "</td><td>" +
      (r.metrics ? percentOrNa(r.metrics->meanIou) : std::string("-")) + "</td>";
    h += "<td class='l'><a href='" + escapeHtml(r.project) + "'>project</a> · <a href='" +
      escapeHtml(r.prediction) + "'>prediction</a>";
    if (r.metrics && !r.iouReport.empty())
      h += " · <a href='" + escapeHtml(r.iouReport) + "'>IoU report</a>";
    if (!r.log.empty())
      h += " · <a href='" + escapeHtml(r.log) + "'>log</a>";
    h += "</td></tr>\n";
  }
  h += "</table>\n";
  if (inv.pooled)
  {
    h += "<h2>All bridges with a truth, pooled</h2>\n<table><tr><th class='l'>class</th>"
         "<th>IoU %</th></tr>\n";
    for (const ClassMetrics& c : inv.pooled->classes)
      h += "<tr><td class='l'>" + escapeHtml(c.name) + "</td><td>" + percentOrNa(c.iou) +
        "</td></tr>\n";
    h += "<tr><td class='l'><b>mIoU</b></td><td><b>" + percentOrNa(inv.pooled->meanIou) +
      "</b></td></tr></table>\n";
  }
  h += "</body></html>\n";
  return h;
}

void writeInventory(const Inventory& inventory, const fs::path& outDir)
{
  writeFileAtomically(outDir / "inventory.json", inventoryToJson(inventory));
  writeFileAtomically(outDir / "inventory.csv", inventoryToCsv(inventory));
  writeFileAtomically(outDir / "inventory.html", inventoryToHtml(inventory));
}

} // namespace trestle::batch
