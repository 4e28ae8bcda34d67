#pragma once
// Lookups the brush and the model need on a Partition (superpoint of a raw point or a voxel at a
// level) and the quality figures of a partition against the cloud's labels: purity (share of
// labelled raw points whose superpoint's majority label is their own) and oracle mIoU (each
// superpoint takes its majority label; IoU of Eq. 5 averaged over the classes present).

#include "core/partition/Partition.h"

#include <cstddef>
#include <vector>

namespace trestle
{

/// Superpoint at `level` (1..L; 0 = the voxel) of every voxel.
std::vector<std::uint32_t> voxelSuperpoints(const Partition& partition, int level);
/// Superpoint at `level` (0 = voxel) of every raw point.
std::vector<std::uint32_t> pointSuperpoints(const Partition& partition, int level);
/// Superpoint at `level` of raw point `point` (walks the parents; O(levels)).
std::uint32_t superpointOfPoint(const Partition& partition, std::size_t point, int level);

struct LevelQuality
{
  int level = 0;
  std::uint32_t count = 0;
  /// Raw points per superpoint.
  std::uint32_t minPoints = 0, maxPoints = 0;
  double meanPoints = 0, medianPoints = 0;
  bool hasLabels = false;
  double purity = 0;
  double oracleMiou = 0;
  /// Oracle IoU of each class id (NaN where the class has no labelled point).
  std::vector<double> oracleIou;
};

/// Quality of level `level` (0 = voxels) from the voxels' label histograms.
LevelQuality evaluateLevel(const Partition& partition, int level);

} // namespace trestle
