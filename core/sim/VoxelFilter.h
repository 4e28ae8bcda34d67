#pragma once
// Voxel-grid thinning that keeps, in every occupied voxel, the point that came first (the way a
// SLAM map filter keeps the earliest scan's point). Every column survives; order is kept.

#include "core/cloud/PointCloud.h"

namespace trestle::sim
{

/// Throws Error for a non-positive voxel or a grid too fine for the cloud's extent.
PointCloud voxelDownsample(const PointCloud& cloud, double voxel);

} // namespace trestle::sim
