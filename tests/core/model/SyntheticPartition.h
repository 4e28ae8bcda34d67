#pragma once
// Small hand-made partitions for the model tests, standing in for core/partition's output: a
// toy bridge (ground, two piers, a deck, two parapets) voxelised on a grid, level-1 superpoints
// = pure-class grid cells, level-2 = coarser cells (mixed classes), graphs = touching cells.

#include "core/partition/Partition.h"

#include <cstdint>
#include <vector>

namespace trestle::test
{

struct SyntheticScene
{
  Partition partition;
  std::vector<std::uint8_t> pointLabels; ///< truth per raw point
};

/// `seed` varies the geometry slightly (deck height, pier positions, feature noise).
SyntheticScene makeToyBridge(std::uint64_t seed, double voxel = 0.5);

} // namespace trestle::test
