#pragma once
// Parallel loops over index ranges, on TBB. Bodies receive [begin, end) blocks so that per-point
// work stays a tight loop without per-element calls through a std::function.

#include <cstddef>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace trestle
{

/// Calls body(begin, end) over blocks of [0, n) in parallel; blocks hold at least `grain` items.
template <class Body>
void parallelForBlocks(std::size_t n, Body&& body, std::size_t grain = 1 << 16)
{
  if (n == 0)
    return;
  if (n <= grain)
  {
    body(std::size_t{ 0 }, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
    [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

} // namespace trestle
