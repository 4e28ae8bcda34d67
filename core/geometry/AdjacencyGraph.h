#pragma once
// The undirected adjacency graph of the voxels (or of the superpoints of a level), stored once
// per edge as a forward CSR: the neighbours of vertex u listed are those with a larger index,
// so every undirected edge appears exactly once, under its smaller endpoint.

#include <cstdint>
#include <vector>

namespace trestle
{

struct AdjacencyGraph
{
  std::uint32_t vertexCount = 0;
  /// vertexCount + 1 offsets into targets / weights.
  std::vector<std::uint64_t> offsets;
  /// For each u, its neighbours v > u, ascending.
  std::vector<std::uint32_t> targets;
  /// Edge weights, 1 / (1 + d / mean d) for the voxel graph.
  std::vector<float> weights;
  /// Mean Euclidean length of the voxel graph's edges (0 for reduced graphs).
  double meanDistance = 0;

  std::size_t edgeCount() const noexcept { return targets.size(); }
};

} // namespace trestle
