// trestle-bench infer: Superpoint Transformer inference after partition — predict() on a
// partition of the size a 20 M-point bridge gives (~10 M voxels at 0.05 m, ~47 k level-1
// superpoints, as in ARCHITECTURE.md's reference run), then the per-point class and
// confidence. The partition is a synthetic grid (cells of 6^3 voxels, level 2 = 4^3 cells,
// face-adjacent graphs) so that the figure measures the model alone; weights are random
// (inference cost does not depend on their values). Also: parameters and model file size.

#include "BenchCommand.h"
#include "BenchUtil.h"

#include "core/cloud/ClassSchema.h"
#include "core/model/SceneFeatures.h"
#include "core/model/SuperpointTransformer.h"
#include "core/partition/Partition.h"
#include "core/util/DataPaths.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace trestle::bench
{
namespace
{

double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
    1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Fills one level: parent over the level below, counts, centroids, mean features, graph.
void gridLevel(PartitionLevel& level, const std::vector<std::uint32_t>& belowToLevel,
  const std::vector<std::uint32_t>& voxelToLevel, const VoxelSet& voxels, int nx, int ny, int nz)
{
  level.count = static_cast<std::uint32_t>(nx * ny * nz);
  level.parent = belowToLevel;
  level.pointCount.assign(level.count, 0);
  level.centroid.assign(3 * static_cast<std::size_t>(level.count), 0.0f);
  level.features.assign(static_cast<std::size_t>(level.count) * kVoxelFeatureCount, 0.0f);
  std::vector<double> sum(3 * static_cast<std::size_t>(level.count), 0.0);
  for (std::uint32_t v = 0; v < voxels.count; ++v)
  {
    const std::uint32_t s = voxelToLevel[v];
    level.pointCount[s] += voxels.pointCount[v];
    for (int k = 0; k < 3; ++k)
      sum[3 * s + k] += voxels.pointCount[v] * voxels.xyz[3 * static_cast<std::size_t>(v) + k];
  }
  for (std::uint32_t s = 0; s < level.count; ++s)
  {
    for (int k = 0; k < 3; ++k)
      level.centroid[3 * s + k] =
        static_cast<float>(sum[3 * s + k] / std::max<std::uint32_t>(1, level.pointCount[s]));
    float* f = &level.features[static_cast<std::size_t>(s) * kVoxelFeatureCount];
    f[0] = 0.2f;
    f[1] = 0.7f;
    f[2] = 0.1f;
    f[3] = 0.5f;
    f[4] = level.centroid[3 * s + 2];
    f[7] = 1.0f;
  }
  auto id = [&](int x, int y, int z) { return static_cast<std::uint32_t>((z * ny + y) * nx + x); };
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
      {
        if (x + 1 < nx)
          level.graph.source.push_back(id(x, y, z)), level.graph.target.push_back(id(x + 1, y, z));
        if (y + 1 < ny)
          level.graph.source.push_back(id(x, y, z)), level.graph.target.push_back(id(x, y + 1, z));
        if (z + 1 < nz)
          level.graph.source.push_back(id(x, y, z)), level.graph.target.push_back(id(x, y, z + 1));
      }
  level.graph.edgeFeatures.assign(level.graph.source.size() * kEdgeFeatureCount, 0.0f);
}

Partition gridPartition(std::uint64_t points)
{
  // Voxels on a 4 : 2.5 : 1 grid, two raw points per voxel.
  const double voxelsWanted = static_cast<double>(points) / 2.0;
  const int nz = std::max(6, static_cast<int>(std::cbrt(voxelsWanted / 10.0)));
  const int nx = std::max(6, 4 * nz), ny = std::max(6, static_cast<int>(2.5 * nz));
  Partition p;
  VoxelSet& v = p.voxels;
  v.voxelSize = 0.05;
  v.count = static_cast<std::uint32_t>(nx) * ny * nz;
  v.pointCount.assign(v.count, 2);
  v.pointToVoxel.resize(2 * static_cast<std::size_t>(v.count));
  for (std::size_t i = 0; i < v.pointToVoxel.size(); ++i)
    v.pointToVoxel[i] = static_cast<std::uint32_t>(i / 2);
  v.xyz.resize(3 * static_cast<std::size_t>(v.count));
  v.intensity.resize(v.count);
  v.features.resize(static_cast<std::size_t>(v.count) * kVoxelFeatureCount);
  const int c1 = 6, c2 = 4;
  const int n1x = (nx + c1 - 1) / c1, n1y = (ny + c1 - 1) / c1, n1z = (nz + c1 - 1) / c1;
  const int n2x = (n1x + c2 - 1) / c2, n2y = (n1y + c2 - 1) / c2, n2z = (n1z + c2 - 1) / c2;
  std::vector<std::uint32_t> toL1(v.count), toL2(v.count);
  std::uint32_t i = 0;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x, ++i)
      {
        v.xyz[3 * static_cast<std::size_t>(i)] = 0.05f * x;
        v.xyz[3 * static_cast<std::size_t>(i) + 1] = 0.05f * y;
        v.xyz[3 * static_cast<std::size_t>(i) + 2] = 0.05f * z;
        v.intensity[i] = static_cast<float>((x * 7 + y * 3 + z) % 100) / 100.0f;
        float* f = &v.features[static_cast<std::size_t>(i) * kVoxelFeatureCount];
        f[0] = static_cast<float>(x % 10) / 10.0f;
        f[1] = static_cast<float>(y % 10) / 10.0f;
        f[2] = static_cast<float>(z % 10) / 10.0f;
        f[3] = 0.5f;
        f[4] = 0.05f * z;
        f[5] = f[6] = 0.0f;
        f[7] = 1.0f;
        const int x1 = x / c1, y1 = y / c1, z1 = z / c1;
        toL1[i] = static_cast<std::uint32_t>((z1 * n1y + y1) * n1x + x1);
        toL2[i] = static_cast<std::uint32_t>(((z1 / c2) * n2y + y1 / c2) * n2x + x1 / c2);
      }
  p.cloudPointCount = v.pointToVoxel.size();
  p.levels.resize(2);
  gridLevel(p.levels[0], toL1, toL1, v, n1x, n1y, n1z);
  std::vector<std::uint32_t> l1ToL2(p.levels[0].count);
  for (int z = 0; z < n1z; ++z)
    for (int y = 0; y < n1y; ++y)
      for (int x = 0; x < n1x; ++x)
        l1ToL2[(z * n1y + y) * n1x + x] =
          static_cast<std::uint32_t>(((z / c2) * n2y + y / c2) * n2x + x / c2);
  gridLevel(p.levels[1], l1ToL2, toL2, v, n2x, n2y, n2z);
  return p;
}

class InferBench final : public BenchCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--points", points_, "Raw points of the synthetic partition (default 2e7)");
    app.add_option("--threads", threads_, "LibTorch threads (0 = all cores)");
    app.add_option("--model", model_,
      "Model file whose network shape, voxel sample and neighbour cap to time (default: the "
      "shipped model when installed, else a fresh default network)");
  }

  int run(const BenchContext& context) override
  {
    const double points = points_ > 0 ? points_ : context.quick ? 1e6 : 2e7;
    setModelThreadCount(threads_);
    retainFreedMemory();
    const Partition partition = gridPartition(static_cast<std::uint64_t>(points));
    std::filesystem::path modelFile = model_;
    if (modelFile.empty())
      if (const auto shipped = findDataFile("models/bridge-spt.tmodel"))
        modelFile = *shipped;
    const SuperpointTransformer model = modelFile.empty()
      ? SuperpointTransformer(ClassSchema::bridge4())
      : SuperpointTransformer::load(modelFile, &ClassSchema::bridge4());
    std::printf("model: %s (%d voxels per superpoint, %d neighbours)\n",
      modelFile.empty() ? "fresh default network" : modelFile.string().c_str(),
      model.config().voxelsPerSuperpoint, model.config().maxNeighbours);
    report("infer.parameters", static_cast<double>(model.parameterCount()), "");
    std::filesystem::create_directories(context.workdir);
    const auto file = context.workdir / "infer-bench.tmdl";
    model.save(file);
    report("infer.model_file", static_cast<double>(std::filesystem::file_size(file)) / 1e6, "MB");
    const std::string tag = "infer." + std::to_string(static_cast<long long>(points / 1e6)) + "M";
    report(tag + ".voxels", partition.voxels.count, "");
    report(tag + ".level1_superpoints", partition.levels[0].count, "");

    // Feature assembly alone (the part of predict() before the network), for the breakdown.
    resetPeakRss();
    const std::uint64_t before = currentRssBytes();
    const double assembleCpu0 = cpuSeconds();
    const double assembleSeconds = timeSeconds(
      [&]
      {
        const SceneFeatures f = assembleScene(
          partition, model.schema(), 10.0, {}, model.config().maxNeighbours);
      });
    report(tag + ".assemble_scene", assembleSeconds, "s");
    report(tag + ".assemble_scene_cpu", cpuSeconds() - assembleCpu0, "s");
    report(tag + ".assemble_scene_peak_rss_above_partition",
      static_cast<double>(peakRssBytes() - std::min(peakRssBytes(), before)) / 1e6, "MB");
    resetPeakRss();
    std::vector<std::uint8_t> pointClass(partition.cloudPointCount);
    std::vector<float> confidence(partition.cloudPointCount);
    SuperpointPrediction prediction;
    const int repeats = context.quick ? 1 : std::max(1, std::min(context.repeats, 3));
    const double cpuBefore = cpuSeconds();
    const double predictSeconds =
      medianSeconds(repeats, [&] { prediction = model.predict(partition); });
    // CPU time as well: on a machine shared with other jobs the wall time says little alone.
    const double predictCpu = (cpuSeconds() - cpuBefore) / repeats;
    const double applySeconds = medianSeconds(repeats,
      [&] { applyPrediction(partition, prediction, pointClass.data(), confidence.data()); });
    report(tag + ".predict", predictSeconds, "s");
    report(tag + ".predict_cpu", predictCpu, "s");
    report(tag + ".per_point_output", applySeconds, "s");
    report(tag + ".total", predictSeconds + applySeconds, "s");
    report(tag + ".peak_rss", static_cast<double>(peakRssBytes()) / 1e6, "MB");
    report(tag + ".peak_rss_above_partition",
      static_cast<double>(peakRssBytes() - std::min(peakRssBytes(), before)) / 1e6, "MB");
    return prediction.classId.size() == partition.levels[0].count ? 0 : 1;
  }

private:
  double points_ = 0;
  int threads_ = 0;
  std::string model_;
};

} // namespace

TRESTLE_REGISTER_BENCH(InferBench, "infer", 50,
  "Superpoint Transformer inference after partition (20 M points: time, peak memory)");

} // namespace trestle::bench
