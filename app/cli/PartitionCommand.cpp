// trestle-cli partition IN --out OUT.tpart: the hierarchical superpoint partition of a cloud,
// optionally with the cloud written back with one superpoint-id column per level. Also the
// summary `trestle-cli info` prints for a partition file.

#include "CliCommand.h"
#include "TerminalProgress.h"

#include "core/cloud/ClassSchema.h"
#include "core/io/CloudIO.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionFile.h"
#include "core/partition/PartitionQuality.h"
#include "core/util/Error.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace trestle::cli
{

/// Prints what a partition file holds; used by `trestle-cli info` (class names from `schema`).
int printPartitionInfo(const std::string& file, bool quiet, const ClassSchema& schema)
{
  Partition p;
  {
    TerminalProgress progress(quiet);
    progress.setStage("Reading " + file);
    p = readPartition(file, &progress);
    progress.finish();
  }
  std::printf("file:        %s\n", file.c_str());
  std::printf("format:      Trestle partition (version %u)\n", partitionFileVersion(file));
  std::printf("points:      %llu\n", static_cast<unsigned long long>(p.cloudPointCount));
  std::printf("cloud digest %s\n", p.cloudChecksum.c_str());
  std::printf("voxels:      %u (%.3g m), knn %d, adjacency k %d\n", p.voxels.count,
    p.voxels.voxelSize, p.parameters.knn, p.parameters.adjacencyK);
  std::printf("spatial:     weight");
  for (double w : p.parameters.spatialWeights)
    std::printf(" %g", w);
  std::printf(" per level, z x %g\n", p.parameters.verticalSpatialFactor);
  if (p.parameters.refineContacts)
    std::printf("contacts:    border voxels split point by point (margin %g voxel, %d pass%s, "
                "strips up to %g x the minimum size dissolved)\n",
      p.parameters.contactMargin, p.parameters.contactPasses, p.parameters.contactPasses > 1 ? "es" : "",
      p.parameters.contactStrips);
  if (p.parameters.groundMethod == GroundMethod::Ransac)
    std::printf("ground:      ransac plane (threshold %.3g m, cells %.3g m)\n",
      p.parameters.groundRansacThreshold, p.parameters.groundCellSize);
  else
    std::printf("ground:      terrain (cells %.3g m, opening radius %.3g m)\n",
      p.parameters.groundCellSize, p.parameters.groundOpeningRadius);
  const bool labels = !p.voxels.labelHistogram.empty();
  std::printf("%-6s %10s %9s %9s %9s %9s %8s %8s %12s %5s\n", "level", "count", "min pts",
    "median", "mean", "max pts", "purity", "oracle", "energy", "iter");
  std::vector<LevelQuality> quality;
  for (int l = 0; l <= int(p.levelCount()); ++l)
  {
    const LevelQuality& q = quality.emplace_back(evaluateLevel(p, l));
    std::printf("%-6d %10u %9u %9.0f %9.1f %9u", l, q.count, q.minPoints, q.medianPoints,
      q.meanPoints, q.maxPoints);
    if (q.hasLabels)
      std::printf(" %7.2f%% %7.2f%%", 100 * q.purity, 100 * q.oracleMiou);
    else
      std::printf(" %8s %8s", "-", "-");
    if (l > 0)
      std::printf(" %12.6g %5d  (lambda %g)", p.levels[l - 1].energy, p.levels[l - 1].iterations,
        p.levels[l - 1].lambda);
    std::printf("\n");
  }
  if (!labels)
    std::printf("purity / oracle mIoU: the cloud had no labels when it was partitioned\n");
  else
  {
    std::printf("oracle IoU per class:\n");
    for (int l = 1; l <= int(p.levelCount()); ++l)
    {
      const LevelQuality& q = quality[l];
      std::printf("  level %d:", l);
      for (std::size_t c = 0; c < q.oracleIou.size(); ++c)
        if (std::isfinite(q.oracleIou[c]))
          std::printf("  %s %.2f%%", schema.label(static_cast<std::uint8_t>(c)).c_str(),
            100 * q.oracleIou[c]);
      std::printf("\n");
    }
  }
  return 0;
}

namespace
{

class PartitionCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("IN", in_, "Input point cloud (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV)")->required();
    app.add_option("--out,-o", out_, "Partition file to write (.tpart)")->required();
    app.add_option("--cloud-out", cloudOut_,
      "Also write the cloud with one uint32 column per level (sp1, sp2, ...)");
    app.add_option("--voxel", params_.voxelSize, "Voxel size, metres")->check(CLI::PositiveNumber);
    app.add_option("--knn", params_.knn, "Neighbours for the PCA features")->check(CLI::Range(1, 1000));
    app.add_option("--adjacency-k", params_.adjacencyK, "Neighbours joined in the adjacency graph")
      ->check(CLI::Range(1, 100));
    app.add_option("--lambda", params_.lambdas, "Regularisation per level, comma separated")
      ->delimiter(',');
    app.add_option("--spatial-weight", params_.spatialWeights, "Weight of xyz per level")->delimiter(',');
    app.add_option("--vertical-factor", params_.verticalSpatialFactor,
         "z counts this many times x and y in the spatial term (1 = isotropic, as SPT)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
    app.add_option("--min-size", params_.minSizes, "Minimum superpoint size per level, voxels")
      ->delimiter(',');
    app.add_option("--refine-contacts", params_.refineContacts,
         "Split level-1 border voxels point by point where two surfaces meet (true/false)")
      ->capture_default_str();
    app.add_option("--contact-margin", params_.contactMargin,
         "Voxel sizes another superpoint's surface must be closer by to take a point")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
    app.add_option("--contact-passes", params_.contactPasses,
         "Contact refinement passes (each after the first looks again near the changes)")
      ->check(CLI::Range(1, 10))
      ->capture_default_str();
    app.add_option("--contact-strips", params_.contactStrips,
         "Dissolve level-1 superpoints of at most this many times the minimum size into their "
         "neighbours when those explain every point (strips along a contact; 0 = off)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
    app.add_option("--elevation-scale", params_.elevationScale, "Weight of the elevation (per metre)");
    app.add_option("--ground", ground_,
         "Ground under the elevation feature: terrain (follows rolling ground) or ransac (one "
         "RANSAC plane through the lowest points of an XY grid, as SPT)")
      ->check(CLI::IsMember({ "terrain", "ransac" }))
      ->capture_default_str();
    app.add_option("--crease-k", params_.creaseK,
      "Edge weights drop where the normals of the voxel and its N nearest differ (< 2 = off)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
    app.add_option("--crease-floor", params_.creaseFloor,
      "Edge weight factor between perpendicular surfaces")->check(CLI::Range(0.0, 1.0));
    app.add_option("--inlier-noise-factor", params_.inlierNoiseFactor,
      "Features from the inliers of each voxel's own plane, within this many times the cloud's "
      "noise (at least 0.2 voxel), so that voxels at a contact do not blend two surfaces "
      "(0 = from all knn neighbours, as SPT)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
    app.add_option("--fine-verticality", params_.fineVerticalityWeight,
      "Weight of the small-neighbourhood verticality in the signal (0 = off)");
    app.add_option("--ground-threshold", params_.groundRansacThreshold,
      "RANSAC ground: inlier distance, metres")->check(CLI::PositiveNumber);
    app.add_option("--max-iterations", params_.maxIterations, "Cut-pursuit iterations per level")
      ->check(CLI::Range(1, 1000));
    app.add_option("--threads", params_.threads, "Threads (0 = all cores)")->check(CLI::Range(0, 1024));
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    params_.groundMethod = *parseGroundMethod(ground_);
    validatePartitionParameters(params_);
    TerminalProgress progress(quiet_);
    ProgressSpan readPart(&progress, 0.0, 0.15), computePart(&progress, 0.15, 0.9),
      writePart(&progress, 0.9, 0.95), cloudPart(&progress, 0.95, 1.0);
    progress.setStage("Reading " + in_);
    PointCloud cloud = readCloud(in_, {}, &readPart);
    PartitionReport timings;
    const Partition partition = computePartition(cloud, params_, &computePart, &timings);
    progress.setStage("Writing " + out_);
    writePartition(partition, out_, &writePart);
    if (!cloudOut_.empty())
    {
      progress.setStage("Writing " + cloudOut_);
      for (std::size_t l = 1; l <= partition.levelCount(); ++l)
      {
        const std::string name = "sp" + std::to_string(l);
        if (cloud.findColumn(name))
          cloud.takeColumn(name);
        const std::vector<std::uint32_t> sp = pointSuperpoints(partition, int(l));
        std::uint32_t* column = cloud.addColumn(name, ScalarType::UInt32).as<std::uint32_t>();
        std::copy(sp.begin(), sp.end(), column);
      }
      writeCloud(cloud, cloudOut_, {}, &cloudPart);
    }
    progress.finish();
    if (!quiet_)
    {
      std::fprintf(stderr, "%zu points -> %u voxels", cloud.size(), partition.voxels.count);
      for (const PartitionLevel& l : partition.levels)
        std::fprintf(stderr, " -> %u", l.count);
      std::fprintf(stderr, " superpoints\n");
      if (params_.refineContacts)
      {
        const ContactRefinementStats& c = timings.contactRefinement;
        std::fprintf(stderr, "contact refinement: %zu border voxels examined, %zu split, %zu "
                     "moved whole, %zu raw points changed superpoint, %zu strips dissolved\n",
          c.examinedVoxels, c.splitVoxels, c.movedVoxels, c.movedPoints, c.dissolvedStrips);
      }
      for (std::size_t l = 0; l < partition.levelCount(); ++l)
        std::fprintf(stderr, "level %zu: lambda %g, energy %.6g after %d iterations\n", l + 1,
          partition.levels[l].lambda, partition.levels[l].energy, partition.levels[l].iterations);
      for (std::size_t i = 0; i < timings.stages.size(); ++i)
        std::fprintf(stderr, "%-24s %8.2f s wall %8.2f s cpu\n", timings.stages[i].first.c_str(),
          timings.stages[i].second, timings.cpuSeconds[i]);
      std::fprintf(stderr, "%-24s %8.2f s\n", "total", timings.total());
    }
    return 0;
  }

private:
  std::string in_, out_, cloudOut_;
  PartitionParameters params_;
  std::string ground_ = groundMethodName(PartitionParameters{}.groundMethod);
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(PartitionCommand, "partition");

} // namespace trestle::cli
