#include "core/partition/HierarchicalPartition.h"

#include "core/cloud/PointCloud.h"
#include "core/geometry/VoxelFeatures.h"
#include "core/geometry/VoxelGrid.h"
#include "core/util/Hash.h"
#include "core/partition/ContactRefinement.h"
#include "core/partition/CutPursuit.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <sys/resource.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

namespace trestle
{
namespace
{

constexpr int kSignalDimension = 9;

constexpr std::uint32_t kNoSuperpoint = 0xffffffffu;

template <class T>
T levelValue(const std::vector<T>& values, std::size_t level)
{
  return values.empty() ? T{} : values[std::min(level, values.size() - 1)];
}

class StageClock
{
public:
  explicit StageClock(PartitionReport* timings)
    : timings_(timings)
    , start_(std::chrono::steady_clock::now())
    , cpuStart_(cpuNow())
  {
  }
  void lap(const std::string& name)
  {
    const auto now = std::chrono::steady_clock::now();
    const double cpu = cpuNow();
    if (timings_)
    {
      timings_->stages.emplace_back(name, std::chrono::duration<double>(now - start_).count());
      timings_->cpuSeconds.push_back(cpu - cpuStart_);
    }
    start_ = now;
    cpuStart_ = cpu;
  }
  static double cpuNow()
  {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
      1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }

private:
  PartitionReport* timings_;
  std::chrono::steady_clock::time_point start_;
  double cpuStart_;
};

/// Per-voxel raw signal: xyz relative to the centre, four shape features, elevation (metres).
std::vector<float> voxelSignal(const VoxelSet& voxels, const std::vector<float>& fineVerticality,
  double centre[3])
{
  const std::size_t n = voxels.count;
  double sum[3] = { 0, 0, 0 };
  for (std::size_t v = 0; v < n; ++v)
    for (int a = 0; a < 3; ++a)
      sum[a] += voxels.xyz[3 * v + a];
  for (int a = 0; a < 3; ++a)
    centre[a] = sum[a] / double(n);
  std::vector<float> signal;
  signal.reserve(VoxelSet::capacityFor(n) * kSignalDimension); // split voxels follow
  signal.resize(n * kSignalDimension);
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        float* s = &signal[v * kSignalDimension];
        const float* f = &voxels.features[v * kVoxelFeatureCount];
        for (int a = 0; a < 3; ++a)
          s[a] = float(voxels.xyz[3 * v + a] - centre[a]);
        s[3] = f[int(VoxelFeature::Linearity)];
        s[4] = f[int(VoxelFeature::Planarity)];
        s[5] = f[int(VoxelFeature::Scattering)];
        s[6] = f[int(VoxelFeature::Verticality)];
        s[7] = f[int(VoxelFeature::Elevation)];
        s[8] = fineVerticality.empty() ? 0.f : fineVerticality[v];
      }
    });
  return signal;
}

/// The raw signal scaled for one level's cut pursuit.
std::vector<float> scaledSignal(const std::vector<float>& raw, double spatialWeight,
  double verticalFactor, double elevationScale, double fineWeight)
{
  std::vector<float> out(raw.size());
  const std::size_t n = raw.size() / kSignalDimension;
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        const float* r = &raw[v * kSignalDimension];
        float* o = &out[v * kSignalDimension];
        o[0] = float(r[0] * spatialWeight);
        o[1] = float(r[1] * spatialWeight);
        o[2] = float(r[2] * spatialWeight * verticalFactor);
        for (int a = 3; a < 7; ++a)
          o[a] = r[a];
        o[7] = float(r[7] * elevationScale);
        o[8] = float(r[8] * fineWeight);
      }
    });
  return out;
}

/// Fills a level's per-superpoint statistics from the voxels (voxelToSp: voxel -> superpoint).
void describeLevel(const VoxelSet& voxels, const std::vector<std::uint32_t>& voxelToSp,
  PartitionLevel& level)
{
  const std::uint32_t count = level.count;
  std::vector<double> centroid(3 * std::size_t(count), 0.0);
  std::vector<double> features(std::size_t(count) * kVoxelFeatureCount, 0.0);
  std::vector<std::uint64_t> points(count, 0);
  level.voxelCount.assign(count, 0);
  for (std::size_t v = 0; v < voxels.count; ++v)
  {
    const std::uint32_t s = voxelToSp[v];
    const double w = voxels.pointCount[v];
    points[s] += voxels.pointCount[v];
    ++level.voxelCount[s];
    for (int a = 0; a < 3; ++a)
      centroid[3 * std::size_t(s) + a] += w * voxels.xyz[3 * v + a];
    for (int k = 0; k < kVoxelFeatureCount; ++k)
      features[std::size_t(s) * kVoxelFeatureCount + k] += w * voxels.features[v * kVoxelFeatureCount + k];
  }
  level.pointCount.resize(count);
  level.centroid.resize(3 * std::size_t(count));
  level.features.resize(std::size_t(count) * kVoxelFeatureCount);
  for (std::uint32_t s = 0; s < count; ++s)
  {
    const double inv = points[s] ? 1.0 / double(points[s]) : 0.0;
    level.pointCount[s] = std::uint32_t(std::min<std::uint64_t>(points[s], 0xffffffffu));
    for (int a = 0; a < 3; ++a)
      level.centroid[3 * std::size_t(s) + a] = float(centroid[3 * std::size_t(s) + a] * inv);
    for (int k = 0; k < kVoxelFeatureCount; ++k)
      level.features[std::size_t(s) * kVoxelFeatureCount + k] =
        float(features[std::size_t(s) * kVoxelFeatureCount + k] * inv);
  }
}

/// The superpoint graph of a level with its edge features, from the level's reduced graph.
void describeGraph(const AdjacencyGraph& reduced, PartitionLevel& level)
{
  SuperpointGraph& g = level.graph;
  const std::size_t edges = reduced.edgeCount();
  g.source.resize(edges);
  g.target.resize(edges);
  g.edgeFeatures.resize(edges * kEdgeFeatureCount);
  for (std::uint32_t a = 0; a < reduced.vertexCount; ++a)
    for (std::uint64_t k = reduced.offsets[a]; k < reduced.offsets[a + 1]; ++k)
    {
      const std::uint32_t b = reduced.targets[k];
      g.source[k] = a;
      g.target[k] = b;
      float* f = &g.edgeFeatures[k * kEdgeFeatureCount];
      double d2 = 0;
      for (int c = 0; c < 3; ++c)
      {
        const float off = level.centroid[3 * std::size_t(b) + c] - level.centroid[3 * std::size_t(a) + c];
        f[int(EdgeFeature::OffsetX) + c] = off;
        d2 += double(off) * off;
      }
      f[int(EdgeFeature::Distance)] = float(std::sqrt(d2));
      f[int(EdgeFeature::LogSizeRatio)] =
        float(std::log(double(std::max(1u, level.pointCount[b])) / std::max(1u, level.pointCount[a])));
      const float* na = &level.features[std::size_t(a) * kVoxelFeatureCount + int(VoxelFeature::NormalX)];
      const float* nb = &level.features[std::size_t(b) * kVoxelFeatureCount + int(VoxelFeature::NormalX)];
      const double dot = double(na[0]) * nb[0] + double(na[1]) * nb[1] + double(na[2]) * nb[2];
      const double la = std::sqrt(double(na[0]) * na[0] + double(na[1]) * na[1] + double(na[2]) * na[2]);
      const double lb = std::sqrt(double(nb[0]) * nb[0] + double(nb[1]) * nb[1] + double(nb[2]) * nb[2]);
      f[int(EdgeFeature::NormalAngle)] = la > 0 && lb > 0 ? float(std::abs(dot) / (la * lb)) : 0.f;
    }
}

} // namespace

void validatePartitionParameters(const PartitionParameters& p)
{
  if (!(p.voxelSize > 0) || !std::isfinite(p.voxelSize))
    throw Error("voxel size must be a positive number of metres");
  if (p.knn < 1 || p.knn > 1000)
    throw Error("knn must be between 1 and 1000");
  if (p.adjacencyK < 1 || p.adjacencyK > 100)
    throw Error("adjacency k must be between 1 and 100");
  if (p.lambdas.empty() || p.lambdas.size() > 16)
    throw Error("give between 1 and 16 regularisation strengths (one per level)");
  for (double l : p.lambdas)
    if (!(l > 0) || !std::isfinite(l))
      throw Error("every lambda must be a positive number");
  for (double s : p.spatialWeights)
    if (!(s >= 0) || !std::isfinite(s))
      throw Error("spatial weights must be >= 0");
  for (int m : p.minSizes)
    if (m < 0)
      throw Error("minimum superpoint sizes must be >= 0");
  if (p.maxIterations < 1 || p.maxIterations > 1000)
    throw Error("cut pursuit iterations must be between 1 and 1000");
  if (p.threads < 0)
    throw Error("threads must be >= 0 (0 = all cores)");
  if (!(p.elevationScale >= 0) || !(p.groundCellSize > 0) || !(p.groundOpeningRadius >= 0))
    throw Error("elevation scale, ground cell size and opening radius must be positive");
  if (p.groundMethod != GroundMethod::Terrain && p.groundMethod != GroundMethod::Ransac)
    throw Error("unknown ground method (terrain or ransac)");
  if (p.creaseK < 0 || p.creaseK > 1000 || !(p.creaseFloor >= 0 && p.creaseFloor <= 1))
    throw Error("crease k must be between 0 and 1000 and the crease floor between 0 and 1");
  if (!(p.inlierNoiseFactor >= 0) || !std::isfinite(p.inlierNoiseFactor))
    throw Error("the inlier noise factor must be a number >= 0 (0 = off)");
  if (!(p.fineVerticalityWeight >= 0) || !std::isfinite(p.fineVerticalityWeight))
    throw Error("the fine verticality weight must be >= 0");
  if (!(p.verticalSpatialFactor > 0) || !std::isfinite(p.verticalSpatialFactor))
    throw Error("the vertical spatial factor must be a positive number");
  if (!(p.contactMargin >= 0) || !std::isfinite(p.contactMargin))
    throw Error("the contact margin must be a number of voxel sizes >= 0");
  if (p.contactPasses < 1 || p.contactPasses > 10)
    throw Error("contact refinement passes must be between 1 and 10");
  if (!(p.contactStrips >= 0 && p.contactStrips <= 100))
    throw Error("the contact strip size must be between 0 and 100 times the minimum size");
  if (!(p.groundRansacThreshold > 0) || !std::isfinite(p.groundRansacThreshold))
    throw Error("the RANSAC ground threshold must be a positive number of metres");
}

std::string partitionRecipeDifferences(const PartitionParameters& used, const PartitionParameters& recipe)
{
  std::string out;
  auto add = [&](const std::string& what, const std::string& a, const std::string& b)
  {
    if (a == b)
      return;
    out += (out.empty() ? "" : ", ") + what + " " + a + " instead of " + b;
  };
  auto number = [](double v)
  {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return std::string(text);
  };
  auto list = [&](const auto& values)
  {
    std::string s;
    for (const auto& v : values)
      s += (s.empty() ? "" : ",") + number(double(v));
    return s;
  };
  auto onOff = [](bool on) { return std::string(on ? "on" : "off"); };
  add("voxel", number(used.voxelSize) + " m", number(recipe.voxelSize) + " m");
  add("knn", number(used.knn), number(recipe.knn));
  add("adjacency k", number(used.adjacencyK), number(recipe.adjacencyK));
  add("lambda", list(used.lambdas), list(recipe.lambdas));
  add("spatial weight", list(used.spatialWeights), list(recipe.spatialWeights));
  add("min size", list(used.minSizes), list(recipe.minSizes));
  add("elevation scale", number(used.elevationScale), number(recipe.elevationScale));
  add("ground", groundMethodName(used.groundMethod), groundMethodName(recipe.groundMethod));
  add("crease k", number(used.creaseK), number(recipe.creaseK));
  add("inlier noise factor", number(used.inlierNoiseFactor), number(recipe.inlierNoiseFactor));
  add("fine verticality", number(used.fineVerticalityWeight), number(recipe.fineVerticalityWeight));
  add("vertical factor", number(used.verticalSpatialFactor), number(recipe.verticalSpatialFactor));
  add("contact refinement", onOff(used.refineContacts), onOff(recipe.refineContacts));
  return out;
}

std::string cloudPositionChecksum(const PointCloud& cloud)
{
  StreamHasher sum;
  sum.update(cloud.origin().data(), sizeof(double) * 3);
  if (cloud.size())
    sum.update(cloud.xyz(), cloud.size() * 3 * sizeof(float));
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(sum.digest()));
  return text;
}

namespace
{
/// TBB's worker limit for one run (null = all cores).
std::unique_ptr<tbb::global_control> threadLimitFor(int threads)
{
  if (threads <= 0)
    return nullptr;
  return std::make_unique<tbb::global_control>(
    tbb::global_control::max_allowed_parallelism, std::size_t(threads));
}

VoxelFeatureParameters featureParametersOf(const PartitionParameters& parameters)
{
  VoxelFeatureParameters fp;
  fp.knn = parameters.knn;
  fp.adjacencyK = parameters.adjacencyK;
  fp.ground.cellSize = parameters.groundCellSize;
  fp.ground.openingRadius = parameters.groundOpeningRadius;
  fp.creaseK = parameters.creaseK;
  fp.creaseFloor = parameters.creaseFloor;
  fp.inlierNoiseFactor = parameters.inlierNoiseFactor;
  fp.ground.method = parameters.groundMethod;
  fp.ground.ransacThreshold = parameters.groundRansacThreshold;
  return fp;
}

/// One level's cut-pursuit problem: the graph's vertices (voxels at level 1, weighing 1;
/// superpoints of the level below after, weighing their voxels) carrying the level's signal.
struct LevelProblem
{
  const PartitionParameters& parameters;
  std::size_t level;
  const AdjacencyGraph& graph;
  const std::vector<float>& weights; ///< empty: every vertex weighs 1
  const std::vector<float>& raw;

  /// This level's scaled signal (as large as `raw`: it lives only as long as a solve).
  std::vector<float> signal() const
  {
    return scaledSignal(raw, levelValue(parameters.spatialWeights, level),
      parameters.verticalSpatialFactor, parameters.elevationScale, parameters.fineVerticalityWeight);
  }
  /// Cut pursuit's view of `signal` on the graph.
  CutPursuitProblem on(const std::vector<float>& signal) const
  {
    CutPursuitProblem problem;
    problem.vertexCount = graph.vertexCount;
    problem.dimension = kSignalDimension;
    problem.values = signal.data();
    problem.vertexWeights = weights.empty() ? nullptr : weights.data();
    problem.graph = &graph;
    return problem;
  }
};

/// The refinement moves voxels out of superpoints: those it left under the minimum size merge
/// again, as after cut pursuit (Eq. 1 cost, the graph's voxels weighing 1; the split voxels
/// follow their superpoint). J keeps cut pursuit's figure.
void mergeAfterRefinement(const LevelProblem& level, double lambda, CutPursuitResult& result)
{
  const AdjacencyGraph& graph = level.graph;
  const double minSize = levelValue(level.parameters.minSizes, level.level);
  std::vector<std::uint32_t> size(result.componentCount, 0);
  for (std::uint32_t v = 0; v < graph.vertexCount; ++v)
    ++size[result.component[v]];
  if (std::none_of(size.begin(), size.end(), [&](std::uint32_t z) { return z < minSize; }))
    return;
  const std::vector<float> signal = level.signal();
  CutPursuitResult merged;
  merged.component.assign(result.component.begin(), result.component.begin() + graph.vertexCount);
  merged.componentCount = result.componentCount;
  mergeSmallComponents(level.on(signal), lambda, minSize, merged);
  // Old id -> new id; a superpoint of split voxels only (no graph voxel left) keeps one.
  std::vector<std::uint32_t> renumber(result.componentCount, kNoSuperpoint);
  for (std::uint32_t v = 0; v < graph.vertexCount; ++v)
    renumber[result.component[v]] = merged.component[v];
  std::uint32_t count = merged.componentCount;
  for (std::uint32_t& c : renumber)
    if (c == kNoSuperpoint)
      c = count++;
  for (std::uint32_t& c : result.component)
    c = renumber[c];
  result.componentCount = count;
}

/// Level 1's contact refinement: points move to the surface they lie on, splitting voxels. A
/// split voxel keeps its parent's signal at its own position; the parent's moved too.
void refineLevelOneContacts(const PointCloud& cloud, const LevelProblem& level, double lambda,
  VoxelSet& voxels, AdjacencyGraph& graph, std::vector<float>& raw,
  std::vector<std::uint32_t>& voxelToSp, const double centre[3], CutPursuitResult& result,
  StageClock& clock, PartitionReport* timings, Progress* progress)
{
  const PartitionParameters& parameters = level.parameters;
  const std::uint32_t before = voxels.count;
  ContactRefinementParameters rp;
  rp.neighbours = parameters.knn;
  rp.passes = parameters.contactPasses;
  rp.margin = parameters.contactMargin * voxels.voxelSize;
  rp.stripVoxels =
    std::uint32_t(std::floor(parameters.contactStrips * levelValue(parameters.minSizes, level.level)));
  const ContactRefinementResult r =
    refineContacts(cloud, voxels, graph, result.component, result.componentCount, rp, progress);
  raw.resize(std::size_t(voxels.count) * kSignalDimension);
  voxelToSp.resize(voxels.count);
  for (std::uint32_t j = 0; j < voxels.count - before; ++j)
  {
    const std::uint32_t v = before + j, from = r.splitFrom[j];
    voxelToSp[v] = v;
    std::copy_n(&raw[std::size_t(from) * kSignalDimension], kSignalDimension,
      &raw[std::size_t(v) * kSignalDimension]);
    for (std::uint32_t u : { from, v })
      for (int a = 0; a < 3; ++a)
        raw[std::size_t(u) * kSignalDimension + a] = float(voxels.xyz[3 * std::size_t(u) + a] - centre[a]);
  }
  if (timings)
    timings->contactRefinement = r.stats;
  clock.lap("contact refinement");
  mergeAfterRefinement(level, lambda, result);
  clock.lap("minimum size after refinement");
}

/// The next level's graph and signal: this level's superpoints as vertices weighing what their
/// members weighed, carrying their members' weighted mean signal (split voxels too).
void coarsen(AdjacencyGraph& graph, const CutPursuitResult& result, std::vector<float>& weights,
  std::vector<float>& raw, PartitionLevel& level)
{
  AdjacencyGraph reduced = reduceGraph(graph, result.component.data(), result.componentCount);
  describeGraph(reduced, level);
  std::vector<double> sum(std::size_t(level.count) * kSignalDimension, 0.0);
  std::vector<double> w(level.count, 0.0);
  for (std::uint32_t v = 0; v < std::uint32_t(result.component.size()); ++v)
  {
    const std::uint32_t c = result.component[v];
    const double wv = weights.empty() ? 1.0 : weights[v];
    w[c] += wv;
    for (int k = 0; k < kSignalDimension; ++k)
      sum[std::size_t(c) * kSignalDimension + k] += wv * raw[std::size_t(v) * kSignalDimension + k];
  }
  raw.assign(sum.size(), 0.f);
  for (std::size_t i = 0; i < sum.size(); ++i)
    raw[i] = float(sum[i] / w[i / kSignalDimension]);
  weights.assign(w.begin(), w.end());
  graph = std::move(reduced);
}
} // namespace

void refuseGeographicCoordinates(const PointCloud& cloud)
{
  if (cloud.size() < 100)
    return;
  const Bounds b = cloud.bounds();
  const double dx = b.max[0] - b.min[0], dy = b.max[1] - b.min[1], dz = b.max[2] - b.min[2];
  const bool lonLat = b.min[0] >= -180 && b.max[0] <= 360 && b.min[1] >= -90 && b.max[1] <= 90;
  // A few hundredths of a unit across and tens of units tall: longitude and latitude in
  // degrees, heights in metres (a metric scan that thin and tall would be a wire).
  if (lonLat && std::max(dx, dy) < 1.0 && dz > 20.0 * std::max(dx, dy))
  {
    char text[256];
    std::snprintf(text, sizeof text,
      "the cloud spans %.4g x %.4g in x and y but %.4g in z: its x and y look like degrees of "
      "longitude and latitude. Superpoint features are in metres; reproject the cloud to a "
      "metric coordinate system (UTM or a national grid) first", dx, dy, dz);
    throw Error(text);
  }
}

Partition computePartition(const PointCloud& cloud, const PartitionParameters& parameters,
  Progress* progress, PartitionReport* timings)
{
  validatePartitionParameters(parameters);
  refuseGeographicCoordinates(cloud);
  const std::unique_ptr<tbb::global_control> threadLimit = threadLimitFor(parameters.threads);

  const std::size_t levels = parameters.lambdas.size();
  // Progress: voxels 10 %, features 30 %, levels the rest (level 1 dominates).
  auto span = [&](double a, double b) { return ProgressSpan(progress, a, b); };
  StageClock clock(timings);
  Partition partition;
  partition.parameters = parameters;
  partition.cloudPointCount = cloud.size();

  if (progress)
    progress->setStage("Voxel grid");
  {
    ProgressSpan s = span(0.0, 0.1);
    partition.voxels = voxelize(cloud, parameters.voxelSize, &s);
  }
  partition.cloudChecksum = cloudPositionChecksum(cloud);
  clock.lap("voxel grid");

  if (progress)
    progress->setStage("Neighbours and features");
  AdjacencyGraph graph;
  std::vector<float> fineVerticality;
  {
    ProgressSpan s = span(0.1, 0.4);
    computeVoxelFeatures(partition.voxels, featureParametersOf(parameters), &graph, &s, &fineVerticality);
  }
  clock.lap("features and adjacency");

  VoxelSet& voxels = partition.voxels;
  double centre[3];
  std::vector<float> raw = voxelSignal(voxels, fineVerticality, centre);
  std::vector<float>().swap(fineVerticality);
  std::vector<float> weights; // empty at level 1: every voxel weighs 1
  std::vector<std::uint32_t> voxelToSp(voxels.count);
  for (std::uint32_t v = 0; v < voxels.count; ++v)
    voxelToSp[v] = v;

  for (std::size_t l = 0; l < levels; ++l)
  {
    char stage[64];
    std::snprintf(stage, sizeof stage, "Cut pursuit level %zu", l + 1);
    if (progress)
      progress->setStage(stage);
    const double begin = 0.4 + 0.6 * (l == 0 ? 0.0 : 0.8 + 0.2 * double(l - 1) / double(levels));
    const double end = 0.4 + 0.6 * (l == 0 ? 0.8 : 0.8 + 0.2 * double(l) / double(levels));
    ProgressSpan s = span(begin, end);

    CutPursuitParameters cp;
    cp.lambda = parameters.lambdas[l];
    cp.maxIterations = parameters.maxIterations;
    const LevelProblem problem{ parameters, l, graph, weights, raw };
    CutPursuitResult result;
    {
      const std::vector<float> signal = problem.signal();
      const CutPursuitProblem view = problem.on(signal);
      result = solveCutPursuit(view, cp, &s);
      mergeSmallComponents(view, cp.lambda, levelValue(parameters.minSizes, l), result);
    }
    throwIfCancelled(progress);
    if (l == 0 && parameters.refineContacts)
    {
      clock.lap("cut pursuit level 1");
      if (progress)
        progress->setStage("Contact refinement");
      refineLevelOneContacts(cloud, problem, cp.lambda, voxels, graph, raw, voxelToSp, centre,
        result, clock, timings, &s);
    }

    PartitionLevel level;
    level.lambda = cp.lambda;
    level.count = result.componentCount;
    level.energy = result.energy;
    level.iterations = result.iterations;
    level.energyHistory = result.energyHistory;
    level.parent = result.component;
    for (auto& sp : voxelToSp)
      sp = level.parent[sp];
    describeLevel(voxels, voxelToSp, level);
    coarsen(graph, result, weights, raw, level);
    partition.levels.push_back(std::move(level));
    clock.lap(l == 0 && parameters.refineContacts ? std::string("superpoint graph level 1")
                                                  : std::string("cut pursuit level ") + std::to_string(l + 1));
  }
  reportProgress(progress, 1.0);
  return partition;
}

} // namespace trestle
