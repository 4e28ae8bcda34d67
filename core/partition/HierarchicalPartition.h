#pragma once
// The whole superpoint hierarchy of a cloud: voxel grid -> k-NN features and adjacency graph ->
// one l0 cut pursuit per level, each on the reduced graph of the level below.
//
// Cut-pursuit signal, per voxel (level 1) or per superpoint (levels >= 2, the voxel-count
// weighted mean of its voxels' signal), 9 values:
//   [ (x, y, verticalSpatialFactor * z) - centre ] * spatialWeight[l],  linearity, planarity, scattering, verticality,
//   elevation * elevationScale,  fine verticality * fineVerticalityWeight
// with vertex weights 1 per voxel (level 1) or the voxel count (levels >= 2), edge weights
// 1 / (1 + d / mean d) times the crease factor (VoxelFeatureParameters) on the voxel graph and
// their sums between superpoints above. Minimum sizes are in voxels.
//
// The fine verticality and the crease factor come from normals of small neighbourhoods (the
// voxel and its creaseK nearest): the knn-PCA features blend two surfaces within ~3 voxels of
// a contact (a wall's foot and the floor look alike), the small-neighbourhood normals still
// tell them apart. On the generated pieces scene they cut stray voxels at contacts by ~25 %;
// on a 7.6 M-point simulated UAV bridge level-1 purity went 99.21 -> 99.32 % and oracle mIoU
// 96.68 -> 96.94 % (voxels per superpoint 117 -> 107, CPU +3 %).

#include "core/partition/ContactRefinement.h"
#include "core/partition/Partition.h"

#include <string>
#include <utility>
#include <vector>

namespace trestle
{

class PointCloud;
class Progress;

/// What a run of computePartition did: the wall and CPU time of each stage, and the contact
/// refinement's figures (diagnostics, not part of the partition or its file).
struct PartitionReport
{
  std::vector<std::pair<std::string, double>> stages;
  /// Process CPU time (user + system, all threads) of each stage, seconds, same order.
  std::vector<double> cpuSeconds;
  ContactRefinementStats contactRefinement;
  double total() const
  {
    double t = 0;
    for (const auto& s : stages)
      t += s.second;
    return t;
  }
};

/// Computes the hierarchy. Throws Error on unusable input or parameters (see voxelize) and
/// Cancelled when `progress` asks to stop. A cloud of one point, or of identical points, gives
/// one voxel and one superpoint per level.
Partition computePartition(const PointCloud& cloud, const PartitionParameters& parameters,
  Progress* progress = nullptr, PartitionReport* report = nullptr);

/// Throws Error when the cloud's x and y look like degrees (longitude / latitude: a few
/// hundredths across, tens of metres tall); computePartition calls it, features are metric.
void refuseGeographicCoordinates(const PointCloud& cloud);

/// Fails with Error naming the first unusable parameter.
void validatePartitionParameters(const PartitionParameters& parameters);

/// How a partition's parameters differ from a recipe (a model's), in the terms that change the
/// superpoints: "voxel 0.05 m instead of 0.1 m", "contact refinement on instead of off" ..., joined
/// by ", "; empty when they partition alike. Threads and iteration caps are not compared.
std::string partitionRecipeDifferences(const PartitionParameters& used, const PartitionParameters& recipe);

/// A digest of a cloud's positions and origin (hex), as stored in Partition::cloudChecksum.
std::string cloudPositionChecksum(const PointCloud& cloud);

} // namespace trestle
