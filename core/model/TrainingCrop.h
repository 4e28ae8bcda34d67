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

/// Shrinks a labelled partition to what training reads, in place: no raw-point map, levels 1
/// and 2 only, and at most `maxVoxels` voxels per level-1 superpoint (the one farthest from its
/// centroid, so the superpoint's radius is unchanged, and others spread evenly over the rest).
/// A dropped voxel's raw points and labels move to a kept voxel of the same superpoint, so every
/// superpoint's label histogram, and a prediction's confusion matrix, stay exact; voxel counts
/// per superpoint stay those of the full partition (PartitionLevel::voxelCount). The point
/// stage samples fewer voxels than this per superpoint, so it sees what it would have seen;
/// 64 bridges of 5 cm voxels fit in memory this way (about 1 voxel a raw point).
void compactForTraining(Partition& partition, int maxVoxels);

} // namespace trestle
