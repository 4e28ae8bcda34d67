#pragma once
// The voxel grid (level 0 of the superpoint hierarchy) and its per-voxel features: what
// core/geometry computes and core/partition, core/model and the project file read.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle
{

/// Per-voxel geometric features (Fig. 4 of the paper), in this order in VoxelSet::features.
enum class VoxelFeature : int
{
  Linearity = 0,
  Planarity,
  Scattering,
  Verticality,
  Elevation, ///< height above the ground model, metres
  NormalX,
  NormalY,
  NormalZ,
  Count
};
inline constexpr int kVoxelFeatureCount = static_cast<int>(VoxelFeature::Count);

/// The voxel grid (level 0).
struct VoxelSet
{
  /// Capacity to reserve for the per-voxel arrays of `count` voxels: the contact refinement
  /// appends the voxels it splits (1.3 % more on the 21 M-point generated bridge), and
  /// reallocating arrays of ten million voxels took seconds. Reserved pages stay off the
  /// resident set until written.
  static std::size_t capacityFor(std::size_t count) { return count + count / 32; }

  double voxelSize = 0.05;
  std::uint32_t count = 0;
  /// For each raw point, its voxel (size = number of raw points).
  std::vector<std::uint32_t> pointToVoxel;
  /// Raw points per voxel.
  std::vector<std::uint32_t> pointCount;
  /// Mean position of the voxel's raw points, local cloud coordinates, xyz interleaved (3 * count).
  std::vector<float> xyz;
  /// Mean intensity rank (0..1, VoxelGrid.h) of the voxel's points, [0, 1] (0 when the cloud has none).
  std::vector<float> intensity;
  /// kVoxelFeatureCount floats per voxel, VoxelFeature order.
  std::vector<float> features;
  /// Raw-point label histogram per voxel: (classCount + 1) counts per voxel, the last one for
  /// unlabelled / out-of-schema points. Empty when the cloud has no labels.
  std::vector<std::uint32_t> labelHistogram;
  int classCount = 0;

  /// The histogram bin of a raw point's label: the class id, or the last bin for unlabelled
  /// and out-of-schema labels.
  std::size_t histogramBin(int label) const noexcept
  {
    return std::size_t(label < classCount ? label : classCount);
  }
};

} // namespace trestle
