// trestle-cli features IN --out OUT.ply: the five geometric features of the paper's Fig. 4
// (linearity, planarity, scattering, verticality, elevation) as scalar fields of every point,
// computed per voxel and given to the voxel's points.

#include "CliCommand.h"
#include "TerminalProgress.h"

#include "core/geometry/VoxelFeatures.h"
#include "core/geometry/VoxelGrid.h"
#include "core/partition/Partition.h"
#include "core/io/CloudIO.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"

#include <cstdio>

namespace trestle::cli
{
namespace
{

class FeaturesCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("IN", in_, "Input point cloud (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV)")->required();
    app.add_option("--out,-o", out_, "Output cloud (the extension names the format)")->required();
    app.add_option("--voxel", voxel_, "Voxel size, metres")->check(CLI::PositiveNumber);
    app.add_option("--knn", params_.knn, "Neighbours for the PCA")->check(CLI::Range(1, 1000));
    app.add_option("--ground-radius", params_.ground.openingRadius,
      "Terrain ground: objects narrower than twice this (metres) are not ground");
    app.add_option("--ground", ground_,
         "Ground under the elevation: terrain (follows rolling ground) or ransac (one RANSAC "
         "plane through the lowest points of an XY grid, as SPT)")
      ->check(CLI::IsMember({ "terrain", "ransac" }))
      ->capture_default_str();
    app.add_option("--ground-threshold", params_.ground.ransacThreshold,
      "RANSAC ground: inlier distance, metres")->check(CLI::PositiveNumber);
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    params_.ground.method = *parseGroundMethod(ground_);
    TerminalProgress progress(quiet_);
    ProgressSpan readPart(&progress, 0.0, 0.3), voxelPart(&progress, 0.3, 0.4),
      featurePart(&progress, 0.4, 0.8), writePart(&progress, 0.8, 1.0);
    progress.setStage("Reading " + in_);
    PointCloud cloud = readCloud(in_, {}, &readPart);
    progress.setStage("Voxel grid");
    VoxelSet voxels = voxelize(cloud, voxel_, &voxelPart);
    progress.setStage("Features");
    computeVoxelFeatures(voxels, params_, nullptr, &featurePart);
    const std::pair<const char*, VoxelFeature> fields[] = { { "linearity", VoxelFeature::Linearity },
      { "planarity", VoxelFeature::Planarity }, { "scattering", VoxelFeature::Scattering },
      { "verticality", VoxelFeature::Verticality }, { "elevation", VoxelFeature::Elevation } };
    for (const auto& [name, feature] : fields)
    {
      if (cloud.findColumn(name))
        cloud.takeColumn(name);
      float* out = cloud.addColumn(name, ScalarType::Float32).as<float>();
      const int k = int(feature);
      parallelForBlocks(cloud.size(),
        [&](std::size_t b, std::size_t e)
        {
          for (std::size_t i = b; i < e; ++i)
            out[i] = voxels.features[std::size_t(voxels.pointToVoxel[i]) * kVoxelFeatureCount + k];
        });
    }
    progress.setStage("Writing " + out_);
    writeCloud(cloud, out_, {}, &writePart);
    progress.finish();
    if (!quiet_)
      std::fprintf(stderr, "wrote %zu points with linearity, planarity, scattering, verticality, "
                           "elevation (%u voxels of %.3g m) to %s\n",
        cloud.size(), voxels.count, voxel_, out_.c_str());
    return 0;
  }

private:
  std::string in_, out_;
  double voxel_ = PartitionParameters{}.voxelSize;
  /// The partition's defaults, so that these features are the ones the partition computes.
  VoxelFeatureParameters params_ = featureDefaults();
  std::string ground_ = groundMethodName(PartitionParameters{}.groundMethod);

  static VoxelFeatureParameters featureDefaults()
  {
    const PartitionParameters p;
    VoxelFeatureParameters f;
    f.knn = p.knn;
    f.adjacencyK = p.adjacencyK;
    f.ground.cellSize = p.groundCellSize;
    f.ground.openingRadius = p.groundOpeningRadius;
    f.ground.method = p.groundMethod;
    f.ground.ransacThreshold = p.groundRansacThreshold;
    return f;
  }
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(FeaturesCommand, "features");

} // namespace trestle::cli
