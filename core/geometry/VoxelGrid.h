#pragma once
// Voxel-grid subsampling of a point cloud (level 0 of the superpoint hierarchy): one voxel per
// occupied cell, with the mean position, mean intensity, raw-point count, label histogram and
// the map raw point -> voxel. Voxels are numbered in Morton (Z-order) order of their cells, so
// consecutive voxel indices are spatially compact; cut pursuit relies on that to split large
// components into local pieces.

#include "core/geometry/VoxelSet.h"

namespace trestle
{

class PointCloud;
class Progress;

/// Largest number of cells along one axis (21 bits of a 63-bit Morton key).
inline constexpr std::uint32_t kMaxVoxelCellsPerAxis = 1u << 21;

/// Builds the voxel grid of `cloud`. Throws Error for an empty cloud, non-finite coordinates,
/// a non-positive voxel size, more than 2^32 - 1 points, or a cloud so wide that an axis would
/// need more than kMaxVoxelCellsPerAxis cells (the message gives the smallest usable size).
/// Intensity is taken from PointCloud::intensityColumn() as each point's rank in the cloud
/// (0..1, robust to the sensor's scale and to saturated returns); non-finite intensities are
/// left out of the mean. The label histogram holds
/// classCount + 1 bins where classCount = 1 + the largest label below kUnlabelled.
VoxelSet voxelize(const PointCloud& cloud, double voxelSize, Progress* progress = nullptr);

/// Thinning to one point per cell of a `voxelSize` grid: the point nearest its cell's centre,
/// indices in increasing order (pass them to PointCloud::subset). The density of a sparser
/// sensor, with every kept point a measured one. Throws Error as voxelize does.
std::vector<std::uint32_t> thinToVoxel(const PointCloud& cloud, double voxelSize);

} // namespace trestle
