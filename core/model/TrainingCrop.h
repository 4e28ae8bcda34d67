#pragma once
// Training crops: the part of a partitioned cloud around one point, as a Partition of its own
// (voxels, levels 1 and 2 and their graphs, re-indexed). Training on crops gives many more
// optimiser steps per second of CPU than whole bridges (batch 1), the way the reference SPT
// trains on sampled sub-graphs. A crop keeps whole level-2 superpoints, so every level-1
// superpoint in it has all its voxels.

#include <array>
#include <cstdint>

namespace trestle
{

struct Partition;

/// Centre (local xyz) and radius of the whole cloud, as SceneFeatures uses for level-2
/// positions; a crop is assembled with its cloud's sphere so the inputs mean what they mean in
/// prediction.
std::array<double, 4> cloudSphereOf(const Partition& partition);

/// The level-2 superpoints whose centroid lies within `radius` metres (in XY) of (x, y), their
/// level-1 superpoints and voxels. Raw points are not kept (pointToVoxel is empty): a crop is for
/// training only. Levels above 2 are dropped.
Partition cropPartition(const Partition& partition, double x, double y, double radius);

} // namespace trestle
