// trestle-bench partition: the whole hierarchical partition (voxel grid -> features and
// adjacency -> cut pursuit per level) on generated labelled bridge clouds: time per stage,
// total, peak memory, superpoints, purity and oracle mIoU per level, and the growth ratio
// time(20 M) / time(5 M). --input measures a cloud file instead (e.g. a simulator output).

#include "BenchCommand.h"
#include "BenchUtil.h"

#include "../core/partition/SyntheticScenes.h"
#include "core/io/CloudIO.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionQuality.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

namespace trestle::bench
{
namespace
{

double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

class PartitionBench final : public BenchCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--points", sizes_, "Point counts of the generated bridges (default 5e6 2e7)");
    app.add_option("--input", input_, "Measure this cloud file instead of generated ones");
    app.add_option("--threads", threads_, "Threads (0 = all cores)");
    app.add_option("--voxel", params_.voxelSize, "Voxel size, metres");
    app.add_option("--lambda", params_.lambdas, "Regularisation per level")->delimiter(',');
    app.add_option("--spatial-weight", params_.spatialWeights, "Spatial weight per level")->delimiter(',');
    app.add_option("--vertical-factor", params_.verticalSpatialFactor,
      "z weight relative to x and y in the spatial term");
    app.add_option("--min-size", params_.minSizes, "Minimum superpoint size per level, voxels")->delimiter(',');
    app.add_option("--refine-contacts", params_.refineContacts, "Point-level split of border voxels");
    app.add_option("--contact-passes", params_.contactPasses, "Contact refinement passes");
    app.add_option("--contact-strips", params_.contactStrips,
      "Strips dissolved up to this many times the minimum size (0 = off)");
    app.add_option("--elevation-scale", params_.elevationScale, "Elevation scale in the signal");
    app.add_option("--density", density_, "Points per square metre of the generated bridges");
    app.add_option("--crease-k", params_.creaseK, "Crease normals' neighbours (< 2 = off)");
    app.add_option("--crease-floor", params_.creaseFloor, "Crease factor at a right angle");
    app.add_option("--inlier-noise-factor", params_.inlierNoiseFactor,
      "Features from own-plane inliers within this many times the noise (0 = all neighbours)");
    app.add_option("--fine-verticality", params_.fineVerticalityWeight,
      "Weight of the fine verticality in the signal");
    app.add_option("--runs", runs_, "Partitions per size; times are medians, peak RSS the largest")
      ->check(CLI::Range(1, 100));
    app.add_option("--ground", ground_, "Ground method: terrain or ransac")
      ->check(CLI::IsMember({ "terrain", "ransac" }));
  }

  int run(const BenchContext& context) override
  {
    params_.groundMethod = *parseGroundMethod(ground_);
    if (!input_.empty())
    {
      PointCloud cloud = readCloud(input_);
      measure("input", cloud);
      return failures_;
    }
    std::vector<double> sizes = sizes_;
    if (sizes.empty())
      sizes = context.quick ? std::vector<double>{ 4e5, 1.6e6 } : std::vector<double>{ 5e6, 2e7 };
    // Quick mode: sparser bridges (200 points / m2) so that both sizes take seconds.
    const double density = context.quick && density_ == 800 ? 200 : density_;
    std::vector<double> totals;
    for (double size : sizes)
    {
      PointCloud cloud = scenes::bridgeScene(std::size_t(size), density);
      char name[32];
      std::snprintf(name, sizeof name, "%.3gM", double(cloud.size()) / 1e6);
      totals.push_back(measure(name, cloud));
    }
    if (totals.size() == 2 && totals[0] > 0)
      report("partition.time_ratio_" + std::to_string(int(sizes[1] / sizes[0])) + "x", totals[1] / totals[0], "");
    return failures_;
  }

private:
  double measure(const std::string& name, const PointCloud& cloud)
  {
    const std::string prefix = "partition." + name + ".";
    report(prefix + "points", double(cloud.size()), "points");
    PartitionParameters params = params_;
    params.threads = threads_;
    std::vector<PartitionReport> timings(static_cast<std::size_t>(runs_));
    std::vector<double> totals, cpus;
    double peak = 0;
    Partition partition;
    for (int run = 0; run < runs_; ++run)
    {
      partition = Partition{};
      resetPeakRss();
      const double cpuStart = cpuSeconds();
      const auto start = std::chrono::steady_clock::now();
      partition = computePartition(cloud, params, nullptr, &timings[std::size_t(run)]);
      totals.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      cpus.push_back(cpuSeconds() - cpuStart);
      peak = std::max(peak, double(peakRssBytes()) / (1 << 20));
    }
    for (std::size_t i = 0; i < timings[0].stages.size(); ++i)
    {
      std::string key = timings[0].stages[i].first;
      for (char& c : key)
        if (c == ' ')
          c = '_';
      std::vector<double> wall, cpu;
      for (const PartitionReport& t : timings)
      {
        wall.push_back(t.stages[i].second);
        cpu.push_back(t.cpuSeconds[i]);
      }
      report(prefix + "time." + key, median(wall), "s");
      report(prefix + "cpu." + key, median(cpu), "s");
    }
    const double total = median(totals);
    report(prefix + "time.total", total, "s");
    if (runs_ > 1)
    {
      report(prefix + "time.total_min", *std::min_element(totals.begin(), totals.end()), "s");
      report(prefix + "time.total_max", *std::max_element(totals.begin(), totals.end()), "s");
    }
    // CPU time tells a loaded machine from a slow partition (wall <= 60 s is the target).
    report(prefix + "time.cpu", median(cpus), "s");
    report(prefix + "peak_rss", peak, "MiB");
    report(prefix + "voxels", partition.voxels.count, "voxels");
    if (params_.refineContacts)
    {
      const ContactRefinementStats& c = timings.back().contactRefinement;
      report(prefix + "contacts.examined_voxels", double(c.examinedVoxels), "voxels");
      report(prefix + "contacts.split_voxels", double(c.splitVoxels), "voxels");
      report(prefix + "contacts.moved_voxels", double(c.movedVoxels), "voxels");
      report(prefix + "contacts.moved_points", double(c.movedPoints), "points");
      report(prefix + "contacts.dissolved_strips", double(c.dissolvedStrips), "superpoints");
    }
    for (std::size_t l = 0; l < partition.levels.size(); ++l)
    {
      const PartitionLevel& level = partition.levels[l];
      const LevelQuality q = evaluateLevel(partition, int(l + 1));
      const std::string lp = prefix + "level" + std::to_string(l + 1) + ".";
      report(lp + "superpoints", level.count, "superpoints");
      report(lp + "voxels_per_superpoint", double(partition.voxels.count) / std::max(1u, level.count), "");
      report(lp + "graph_edges", double(level.graph.edgeCount()), "edges");
      report(lp + "energy", level.energy, "");
      report(lp + "iterations", level.iterations, "");
      if (q.hasLabels)
      {
        report(lp + "purity", q.purity, "");
        report(lp + "oracle_miou", q.oracleMiou, "");
      }
      if (l == 0 && q.hasLabels && (q.purity < 0.99 || q.oracleMiou < 0.97))
        std::printf("# warning: level-1 quality below the issue's targets\n");
    }
    std::fflush(stdout);
    return total;
  }

  std::vector<double> sizes_;
  int runs_ = 1;
  std::string input_;
  int threads_ = 0;
  double density_ = 800;
  PartitionParameters params_;
  std::string ground_ = groundMethodName(PartitionParameters{}.groundMethod);
  int failures_ = 0;
};

} // namespace

TRESTLE_REGISTER_BENCH(PartitionBench, "partition", 40,
  "Hierarchical superpoint partition: stages, peak memory, quality, growth 5 M -> 20 M");

} // namespace trestle::bench
