#pragma once
// Small hand-made partitions for the model tests, standing in for core/partition's output: a
// toy bridge (ground, two piers, a deck, two parapets) voxelised on a grid, level-1 superpoints
// = pure-class grid cells, level-2 = coarser cells (mixed classes), graphs = touching cells.

#include "core/model/ModelConfig.h"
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

/// A network small enough for the tests to train in milliseconds.
inline ModelConfig smallModelConfig()
{
  ModelConfig c;
  c.pointHidden = 8;
  c.pointDim = 8;
  c.dim = 8;
  c.heads = 2;
  c.adjacencyHidden = 8;
  c.level1Blocks = 1;
  c.level2Blocks = 1;
  c.decoderBlocks = 1;
  return c;
}

} // namespace trestle::test
