#pragma once
// One bridge of a batch: partition, predict, write its outputs, record what was done.
//
// Outputs of bridge NAME under OUT/bridges/NAME/:
//   NAME.pred.ply   the cloud with `pred` and `confidence` columns
//   NAME.trestle    a project on the input cloud: its partition and prediction, its own labels
//                   unchanged (File > Open Project in the window)
//   NAME.iou.json, NAME.iou.html   the evaluation against the truth (only with a truth)
//   result.json     written last: the input key, the outputs' sizes and the bridge's figures
//
// Every file is written atomically (temporary + rename), and result.json is removed before a
// bridge is recomputed, so a bridge whose result.json says "ok" and whose outputs have the sizes
// it lists was completed from the inputs its key names.

#include "core/batch/BatchManifest.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace trestle
{
class Progress;
class SuperpointTransformer;
}

namespace trestle::batch
{

/// Version of result.json; a result of another version is recomputed.
inline constexpr int kResultVersion = 1;
/// Confidence histogram bins over [0, 1] (low-confidence thresholds are multiples of 1/bins).
inline constexpr int kConfidenceBins = 100;

struct BridgePaths
{
  std::filesystem::path dir, prediction, project, iouJson, iouHtml, result, log;
};
BridgePaths bridgePaths(const std::filesystem::path& outDir, const std::string& name);

struct BridgeStats
{
  std::uint64_t points = 0;
  std::uint32_t superpoints = 0; ///< level 1
  std::map<int, std::uint64_t> predictedPoints; ///< by class id
  double meanConfidence = 0; ///< over points
  std::vector<std::uint64_t> confidenceHistogram; ///< kConfidenceBins bins of points
  bool hasTruth = false;
  /// (truth id, predicted id) -> points, every pair present; rebuilds the confusion matrix.
  std::map<std::pair<int, int>, std::uint64_t> truthPairs;
  double seconds = 0; ///< wall time of the bridge
  std::uint64_t peakRssBytes = 0; ///< of the process that ran it
  int threads = 0;
};

struct BridgeResult
{
  int version = kResultVersion;
  std::string name;
  std::string status; ///< "ok" or "failed"
  std::string error; ///< why it failed
  std::string key; ///< bridgeInputKey() of the inputs it was computed from
  std::string cloud;
  std::string truth;
  std::map<std::string, std::uint64_t> outputs; ///< file name in the bridge folder -> bytes
  BridgeStats stats;

  bool ok() const { return status == "ok"; }
};

std::string resultToJson(const BridgeResult& result);
/// Throws Error when the text is not a result.
BridgeResult resultFromJson(const std::string& text);
/// Nullopt when the file is missing or is not a readable result.
std::optional<BridgeResult> readResult(const std::filesystem::path& file);
/// Writes result.json atomically.
void writeResult(const BridgeResult& result, const std::filesystem::path& file);

/// What a bridge's outputs depend on: the checksums of its cloud, truth file (or the truth
/// column's name) and model. Throws FileError when the cloud or truth cannot be read.
std::string bridgeInputKey(const BridgeEntry& entry, const std::string& modelChecksum);

/// Whether `result` (read from the bridge's folder) is complete for inputs of key `key`: it is
/// "ok", of this version, of that key, and every output it lists exists with its size.
bool isComplete(const std::optional<BridgeResult>& result, const std::string& key,
  const BridgePaths& paths);

struct BridgeRunOptions
{
  std::filesystem::path outDir;
  std::string modelChecksum;
  int threads = 1; ///< partition and LibTorch threads
};

/// Runs one bridge and writes its outputs and result.json (also when it fails: status "failed"
/// and the error). Returns the result. Throws only Cancelled.
BridgeResult runBridge(const BridgeEntry& entry, const SuperpointTransformer& model,
  const BridgeRunOptions& options, Progress* progress = nullptr);

/// Records a failure that happened outside runBridge (a task killed, a submission refused, a
/// cloud that cannot be read): writes result.json with status "failed" and `why`.
BridgeResult recordFailure(const BridgeEntry& entry, const std::filesystem::path& outDir,
  const std::string& key, const std::string& why);

} // namespace trestle::batch
