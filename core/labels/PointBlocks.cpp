#include "core/labels/PointBlocks.h"

#include "core/util/Parallel.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace trestle
{

PointBlocks::PointBlocks(const float* xyz,
                         std::size_t pointCount,
                         const SuperpointIndex* index,
                         std::uint32_t maxBlockSize)
  : pointCount_(pointCount)
{
  if (maxBlockSize == 0)
    throw std::invalid_argument("point blocks need room for at least one point");
  if (index && index->pointCount() != pointCount)
    throw std::invalid_argument("superpoint index covers " + std::to_string(index->pointCount()) +
                                " points, the cloud has " + std::to_string(pointCount));
  first_.push_back(0);
  if (index && index->levelCount() > 0)
  {
    order_ = index->ordering().data();
    // Level-1 runs in ordering order, each cut into blocks of at most maxBlockSize.
    const std::uint32_t count = index->superpointCount(1);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> runs; // first position, size
    runs.reserve(count);
    for (std::uint32_t s = 0; s < count; ++s)
      if (index->sizeOf(1, s) > 0)
        runs.emplace_back(index->firstPosition(1, s), index->sizeOf(1, s));
    std::sort(runs.begin(), runs.end());
    for (const auto& [position, size] : runs)
    {
      const std::uint32_t pieces = (size + maxBlockSize - 1) / maxBlockSize;
      for (std::uint32_t k = 1; k <= pieces; ++k)
        first_.push_back(position + static_cast<std::uint32_t>(std::uint64_t(size) * k / pieces));
    }
  }
  else
    for (std::size_t p = maxBlockSize; p < pointCount + maxBlockSize; p += maxBlockSize)
      first_.push_back(static_cast<std::uint32_t>(std::min(p, pointCount)));
  if (first_.back() != pointCount)
    throw std::logic_error("point blocks do not cover the cloud");

  const std::size_t blocks = blockCount();
  boxes_.resize(6 * blocks);
  parallelForBlocks(
    blocks,
    [&](std::size_t b0, std::size_t b1)
    {
      for (std::size_t b = b0; b < b1; ++b)
      {
        float lo[3] = { std::numeric_limits<float>::max(),
                        std::numeric_limits<float>::max(),
                        std::numeric_limits<float>::max() };
        float hi[3] = { -lo[0], -lo[1], -lo[2] };
        for (std::uint32_t i = first_[b]; i < first_[b + 1]; ++i)
        {
          const float* q = xyz + 3 * std::size_t(pointAt(i));
          for (int a = 0; a < 3; ++a)
          {
            lo[a] = std::min(lo[a], q[a]);
            hi[a] = std::max(hi[a], q[a]);
          }
        }
        float* box = boxes_.data() + 6 * b;
        for (int a = 0; a < 3; ++a)
        {
          box[a] = lo[a];
          box[a + 3] = hi[a];
        }
      }
    },
    64);

  const std::size_t groups = (blocks + kGroupSize - 1) / kGroupSize;
  groupBoxes_.resize(6 * groups);
  for (std::size_t g = 0; g < groups; ++g)
  {
    float* group = groupBoxes_.data() + 6 * g;
    std::copy_n(box(g * kGroupSize), 6, group);
    for (std::size_t b = g * kGroupSize + 1; b < std::min(blocks, (g + 1) * kGroupSize); ++b)
      for (int a = 0; a < 3; ++a)
      {
        group[a] = std::min(group[a], box(b)[a]);
        group[a + 3] = std::max(group[a + 3], box(b)[a + 3]);
      }
  }
}

} // namespace trestle
