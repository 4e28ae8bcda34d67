#include "core/batch/BridgeJob.h"

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "core/eval/EvaluationReport.h"
#include "core/eval/ReportWriters.h"
#include "core/io/CloudIO.h"
#include "core/model/CloudSegmentation.h"
#include "core/model/SuperpointTransformer.h"
#include "core/project/ProjectBlobs.h"
#include "core/project/ProjectFile.h"
#include "core/util/AtomicFile.h"
#include "core/util/Error.h"
#include "core/util/Hash.h"
#include "core/util/Progress.h"

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

namespace trestle::batch
{
namespace fs = std::filesystem;
using nlohmann::json;

namespace
{

void removeDatabaseFiles(const fs::path& file)
{
  std::error_code ec;
  for (const char* suffix : { "", "-wal", "-shm", "-journal" })
    fs::remove(file.string() + suffix, ec);
}

std::uint64_t peakRssBytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
}

/// The truth classes of `entry` for `cloud` (same point count), read from its truth file or
/// column. Throws FileError / Error naming what is wrong.
std::vector<std::uint8_t> readTruth(const BridgeEntry& entry, const PointCloud& cloud)
{
  if (entry.truthIsColumn)
  {
    if (cloud.hasLabels() && cloud.labelOrigin().name == entry.truth)
      return { cloud.labels(), cloud.labels() + cloud.size() };
    const Column* column = cloud.findColumn(entry.truth);
    if (!column)
      throw FileError(entry.cloud, "has no column '" + entry.truth + "' (the manifest's truth)");
    std::vector<std::uint8_t> truth(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
      const double v = column->get(i);
      truth[i] = std::isfinite(v) && v >= 0 && v <= 254 && v == std::floor(v)
        ? static_cast<std::uint8_t>(v)
        : kUnlabelled;
    }
    return truth;
  }
  const PointCloud truthCloud = readCloud(entry.truth);
  if (!truthCloud.hasLabels())
    throw FileError(entry.truth, "has no class column to use as the truth");
  if (truthCloud.size() != cloud.size())
    throw FileError(entry.truth, "has " + std::to_string(truthCloud.size()) +
      " points but the cloud has " + std::to_string(cloud.size()) +
      "; the truth must be the same cloud in the same point order");
  return { truthCloud.labels(), truthCloud.labels() + truthCloud.size() };
}

/// A project on the input cloud with the partition and prediction; labels as in the cloud.
void writeProject(const fs::path& target, const CloudReference& reference, PointCloud& cloud,
  const Partition& partition, const SuperpointPrediction& prediction)
{
  fs::path scratch = target;
  scratch += ".writing-" + std::to_string(::getpid());
  removeDatabaseFiles(scratch);
  try
  {
    {
      ProjectFile project = ProjectFile::create(scratch, reference);
      cloud.ensureLabels();
      project.storeBlob(blob::kBaseLabels, cloud.labels(), cloud.size());
      storePartition(project, partition);
      project.storeBlob(blob::kPrediction, cloud.prediction(), cloud.size());
      storeFloats(project, blob::kSuperpointConfidence, prediction.confidence);
      project.setMetadata("schema", ClassSchema::bridge4().name());
      project.setMetadata("batch.prediction", "trestle-cli batch");
    } // closed: the WAL is folded into the file before the rename
    fs::rename(scratch, target);
  }
  catch (const std::exception& e)
  {
    removeDatabaseFiles(scratch);
    throw FileError(target, std::string("the project was not written: ") + e.what());
  }
}

} // namespace

BridgePaths bridgePaths(const fs::path& outDir, const std::string& name)
{
  BridgePaths p;
  p.dir = outDir / "bridges" / name;
  p.prediction = p.dir / (name + ".pred.ply");
  p.project = p.dir / (name + ".trestle");
  p.iouJson = p.dir / (name + ".iou.json");
  p.iouHtml = p.dir / (name + ".iou.html");
  p.result = p.dir / "result.json";
  p.log = outDir / "logs" / (name + ".log");
  return p;
}

std::string resultToJson(const BridgeResult& r)
{
  json j;
  j["version"] = r.version;
  j["name"] = r.name;
  j["status"] = r.status;
  if (!r.error.empty())
    j["error"] = r.error;
  j["key"] = r.key;
  j["cloud"] = r.cloud;
  if (!r.truth.empty())
    j["truth"] = r.truth;
  j["outputs"] = r.outputs;
  if (r.ok())
  {
    const BridgeStats& s = r.stats;
    json st;
    st["points"] = s.points;
    st["superpoints"] = s.superpoints;
    json predicted = json::object();
    for (const auto& [id, n] : s.predictedPoints)
      predicted[std::to_string(id)] = n;
    st["predicted_points"] = predicted;
    st["mean_confidence"] = s.meanConfidence;
    st["confidence_histogram"] = s.confidenceHistogram;
    st["has_truth"] = s.hasTruth;
    json pairs = json::array();
    for (const auto& [tp, n] : s.truthPairs)
      pairs.push_back({ tp.first, tp.second, n });
    st["truth_pairs"] = pairs;
    st["seconds"] = s.seconds;
    st["peak_rss_bytes"] = s.peakRssBytes;
    st["threads"] = s.threads;
    j["stats"] = st;
  }
  return j.dump(2) + "\n";
}

BridgeResult resultFromJson(const std::string& text)
{
  try
  {
    const json j = json::parse(text);
    BridgeResult r;
    r.version = j.at("version").get<int>();
    r.name = j.at("name").get<std::string>();
    r.status = j.at("status").get<std::string>();
    r.error = j.value("error", std::string());
    r.key = j.at("key").get<std::string>();
    r.cloud = j.value("cloud", std::string());
    r.truth = j.value("truth", std::string());
    r.outputs = j.at("outputs").get<std::map<std::string, std::uint64_t>>();
    if (r.ok())
    {
      const json& st = j.at("stats");
      BridgeStats& s = r.stats;
      s.points = st.at("points").get<std::uint64_t>();
      s.superpoints = st.at("superpoints").get<std::uint32_t>();
      for (const auto& [id, n] : st.at("predicted_points").items())
        s.predictedPoints[std::stoi(id)] = n.get<std::uint64_t>();
      s.meanConfidence = st.at("mean_confidence").get<double>();
      s.confidenceHistogram = st.at("confidence_histogram").get<std::vector<std::uint64_t>>();
      if (s.confidenceHistogram.size() != std::size_t(kConfidenceBins))
        throw Error("confidence histogram of another size");
      s.hasTruth = st.at("has_truth").get<bool>();
      for (const auto& p : st.at("truth_pairs"))
        s.truthPairs[{ p.at(0).get<int>(), p.at(1).get<int>() }] = p.at(2).get<std::uint64_t>();
      s.seconds = st.value("seconds", 0.0);
      s.peakRssBytes = st.value("peak_rss_bytes", std::uint64_t(0));
      s.threads = st.value("threads", 0);
    }
    return r;
  }
  catch (const json::exception& e)
  {
    throw Error(std::string("not a bridge result: ") + e.what());
  }
  catch (const std::invalid_argument&)
  {
    throw Error("not a bridge result: a class id is not a number");
  }
}

std::optional<BridgeResult> readResult(const fs::path& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  try
  {
    return resultFromJson(text.str());
  }
  catch (const Error&)
  {
    return std::nullopt;
  }
}

void writeResult(const BridgeResult& result, const fs::path& file)
{
  writeFileAtomically(file, resultToJson(result));
}

namespace
{
std::string inputKey(const BridgeEntry& entry, const std::string& cloudChecksum,
  const std::string& modelChecksum)
{
  std::string key = "cloud:" + cloudChecksum;
  if (!entry.truth.empty())
    key += entry.truthIsColumn ? ";truth-column:" + entry.truth
                               : ";truth:" + fileChecksum(entry.truth);
  key += ";model:" + modelChecksum;
  return key;
}
} // namespace

std::string bridgeInputKey(const BridgeEntry& entry, const std::string& modelChecksum)
{
  return inputKey(entry, fileChecksum(entry.cloud), modelChecksum);
}

bool isComplete(const std::optional<BridgeResult>& result, const std::string& key,
  const BridgePaths& paths)
{
  if (!result || !result->ok() || result->version != kResultVersion || result->key != key ||
    result->outputs.empty())
    return false;
  for (const auto& [file, size] : result->outputs)
  {
    std::error_code ec;
    const auto actual = fs::file_size(paths.dir / file, ec);
    if (ec || actual != size)
      return false;
  }
  return true;
}

BridgeResult recordFailure(const BridgeEntry& entry, const fs::path& outDir,
  const std::string& key, const std::string& why)
{
  BridgeResult r;
  r.name = entry.name;
  r.status = "failed";
  r.error = why;
  r.key = key;
  r.cloud = entry.cloud.string();
  r.truth = entry.truth;
  const BridgePaths paths = bridgePaths(outDir, entry.name);
  std::error_code ec;
  fs::create_directories(paths.dir, ec);
  if (!ec)
  {
    try
    {
      writeResult(r, paths.result);
    }
    catch (const Error&)
    {
      // The failure is still reported; only its record for the next run is lost.
    }
  }
  return r;
}

BridgeResult runBridge(const BridgeEntry& entry, const SuperpointTransformer& model,
  const BridgeRunOptions& options, Progress* progress)
{
  const auto started = std::chrono::steady_clock::now();
  const BridgePaths paths = bridgePaths(options.outDir, entry.name);
  std::string key;
  try
  {
    if (!entry.problem.empty())
      throw Error(entry.problem);
    fs::create_directories(paths.dir);
    std::error_code ec;
    fs::remove(paths.result, ec); // from here on the bridge is not complete until it is again
    for (const fs::path& stale : { paths.iouJson, paths.iouHtml })
      fs::remove(stale, ec);
    const std::string cloudChecksum = fileChecksum(entry.cloud);
    key = inputKey(entry, cloudChecksum, options.modelChecksum);
    setModelThreadCount(options.threads);

    ProgressSpan readPart(progress, 0.0, 0.1), segmentPart(progress, 0.1, 0.85),
      writePart(progress, 0.85, 1.0);
    if (progress)
      progress->setStage("Reading");
    PointCloud cloud = readCloud(entry.cloud, {}, &readPart);
    if (cloud.empty())
      throw FileError(entry.cloud, "holds no points");
    std::vector<std::uint8_t> truth;
    if (!entry.truth.empty())
      truth = readTruth(entry, cloud);
    const CloudSegmentation seg = segmentCloud(cloud, model, &segmentPart, options.threads);
    addPredictionColumns(cloud, seg.partition, seg.prediction);

    if (progress)
      progress->setStage("Writing");
    BridgeResult r;
    r.name = entry.name;
    r.key = key;
    r.cloud = entry.cloud.string();
    r.truth = entry.truth;
    writeCloud(cloud, paths.prediction);
    reportProgress(progress, 0.9);
    CloudReference reference;
    reference.path = fs::absolute(entry.cloud);
    reference.fileSize = fs::file_size(entry.cloud);
    reference.checksum = cloudChecksum;
    reference.pointCount = cloud.size();
    writeProject(paths.project, reference, cloud, seg.partition, seg.prediction);

    BridgeStats& s = r.stats;
    s.points = cloud.size();
    s.superpoints = seg.partition.levels.at(0).count;
    s.confidenceHistogram.assign(kConfidenceBins, 0);
    const float* confidence = cloud.findColumn("confidence")->as<float>();
    const std::uint8_t* predicted = cloud.prediction();
    std::array<std::uint64_t, 256> counts{};
    double confidenceSum = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
      ++counts[predicted[i]];
      confidenceSum += confidence[i];
      const int bin = std::clamp(static_cast<int>(std::floor(double(confidence[i]) * kConfidenceBins)),
        0, kConfidenceBins - 1);
      ++s.confidenceHistogram[bin];
    }
    for (int id = 0; id < 256; ++id)
      if (counts[id])
        s.predictedPoints[id] = counts[id];
    s.meanConfidence = confidenceSum / double(cloud.size());
    if (!truth.empty())
    {
      s.hasTruth = true;
      std::vector<std::uint64_t> pairs(256 * 256, 0);
      for (std::size_t i = 0; i < cloud.size(); ++i)
        ++pairs[truth[i] * 256u + predicted[i]];
      for (int t = 0; t < 256; ++t)
        for (int p = 0; p < 256; ++p)
          if (pairs[t * 256 + p])
            s.truthPairs[{ t, p }] = pairs[t * 256 + p];
      EvaluationReport report(model.schema());
      report.addCloud(entry.name,
        entry.truthIsColumn ? entry.cloud.string() + " (" + entry.truth + ")" : entry.truth,
        paths.prediction.filename().string() + " (pred)", truth.data(), truth.size(), predicted,
        cloud.size());
      writeReport(report, paths.iouJson);
      writeReport(report, paths.iouHtml);
    }
    for (const fs::path& f : { paths.prediction, paths.project, paths.iouJson, paths.iouHtml })
      if (fs::exists(f))
        r.outputs[f.filename().string()] = fs::file_size(f);
    s.threads = options.threads;
    s.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    s.peakRssBytes = peakRssBytes();
    r.status = "ok";
    writeResult(r, paths.result);
    reportProgress(progress, 1.0);
    return r;
  }
  catch (const Cancelled&)
  {
    throw;
  }
  catch (const std::bad_alloc&)
  {
    return recordFailure(entry, options.outDir, key, "out of memory");
  }
  catch (const std::exception& e)
  {
    return recordFailure(entry, options.outDir, key, e.what());
  }
}

} // namespace trestle::batch
