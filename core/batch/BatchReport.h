#pragma once
// The inventory report of a batch: one row per bridge of the manifest with its class shares,
// mean confidence, the share of low-confidence points (the bridges to review first: the report is
// sorted by it, highest first, after the bridges that failed), its IoU where it has a truth, and
// the IoU of all bridges with a truth pooled (their confusion matrices summed).
// Written as inventory.json (fractions), inventory.csv and inventory.html (percentages), the HTML
// linking every bridge's project, prediction and IoU report by relative paths.

#include "core/batch/BatchManifest.h"
#include "core/batch/BridgeJob.h"
#include "core/cloud/ClassSchema.h"
#include "core/eval/SegmentationMetrics.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace trestle::batch
{

struct InventoryRow
{
  std::string name;
  std::string cloud;
  bool ok = false;
  std::string error; ///< why it failed
  std::string log; ///< relative to the output folder; empty when there is none
  std::string project, prediction, iouReport; ///< relative paths; empty when absent
  BridgeStats stats;
  std::vector<double> classShares; ///< schema order, of the points
  double lowConfidenceShare = 0;
  std::optional<SegmentationMetrics> metrics;
};

struct Inventory
{
  ClassSchema schema;
  double lowConfidenceThreshold = 0.5;
  std::vector<InventoryRow> rows; ///< failed first, then by low-confidence share, highest first
  std::optional<SegmentationMetrics> pooled; ///< over every bridge with a truth
  std::size_t failed = 0;
};

/// Share of the points of a confidence histogram below `threshold` (a multiple of 1/bins).
double lowConfidenceShare(const std::vector<std::uint64_t>& histogram, double threshold);

/// Builds the inventory from `results` (index = manifest index; nullopt = no result, shown as
/// failed with `missingReason`).
Inventory buildInventory(const Manifest& manifest, const std::filesystem::path& outDir,
  const std::vector<std::optional<BridgeResult>>& results, const ClassSchema& schema,
  double lowConfidenceThreshold);

std::string inventoryToJson(const Inventory& inventory);
std::string inventoryToCsv(const Inventory& inventory);
std::string inventoryToHtml(const Inventory& inventory);

/// Writes inventory.json, .csv and .html into `outDir` atomically.
void writeInventory(const Inventory& inventory, const std::filesystem::path& outDir);

} // namespace trestle::batch
