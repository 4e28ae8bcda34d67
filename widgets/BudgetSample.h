#pragma once
// The subset of points drawn while the camera moves: a stratified random sample of the point
// indices (one random point from each of `budget` equal windows of the index range), so every
// part of the file order - and, since scanners write points in space-coherent runs, every part of
// the scene - keeps its share. Built once per cloud in O(budget); sorted ascending.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle::widgets
{

/// All of [0, n) when n <= budget, otherwise `budget` distinct sorted indices.
std::vector<std::uint32_t> sampleForBudget(std::size_t n, std::size_t budget,
  std::uint64_t seed = 0x5eed);

} // namespace trestle::widgets
