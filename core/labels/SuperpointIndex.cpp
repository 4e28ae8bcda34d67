#include "core/labels/SuperpointIndex.h"

#include "core/util/Error.h"
#include "core/util/Parallel.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace trestle
{
namespace
{

/// True when every value of `ids` is below `limit` (checked in parallel).
bool allBelow(const std::vector<std::uint32_t>& ids, std::uint32_t limit)
{
  std::atomic<bool> ok{ true };
  parallelForBlocks(ids.size(),
                    [&](std::size_t b, std::size_t e)
                    {
                      std::uint32_t worst = 0;
                      for (std::size_t i = b; i < e; ++i)
                        worst = std::max(worst, ids[i]);
                      if (e > b && worst >= limit)
                        ok = false;
                    });
  return ok;
}

/// Every parent array must cover the level below and point inside the level above.
void checkLevels(const Partition& partition)
{
  std::uint32_t below = partition.voxels.count;
  for (std::size_t l = 0; l < partition.levels.size(); ++l)
  {
    const PartitionLevel& level = partition.levels[l];
    if (level.parent.size() != below)
      throw Error("partition level " + std::to_string(l + 1) + " has " +
                  std::to_string(level.parent.size()) + " parents for " + std::to_string(below) +
                  " elements below it");
    if (!allBelow(level.parent, level.count))
      throw Error("partition level " + std::to_string(l + 1) + " names a superpoint beyond its " +
                  std::to_string(level.count));
    below = level.count;
  }
}

/// Raw points per level-1 superpoint, counted per block of points so that the scatter can run
/// in parallel and stay stable (ascending point index within a superpoint). The blocks'
/// histograms together stay within the point count.
struct BlockCounts
{
  std::size_t blocks = 1, blockSize = 0;
  std::vector<std::uint32_t> histogram; ///< blocks x level-1 superpoints
};

BlockCounts countPerBlock(const std::uint32_t* pointToVoxel, const std::uint32_t* voxelParent,
  std::size_t pointCount, std::uint32_t voxelCount, std::uint32_t count1)
{
  BlockCounts c;
  const std::size_t threads = static_cast<std::size_t>(tbb::this_task_arena::max_concurrency());
  c.blocks = std::min<std::size_t>(4 * threads, std::max<std::size_t>(1, pointCount >> 18));
  c.blocks = std::max<std::size_t>(1, std::min(c.blocks, pointCount / std::max<std::uint32_t>(1, count1)));
  c.blockSize = (pointCount + c.blocks - 1) / std::max<std::size_t>(1, c.blocks);
  c.histogram.assign(c.blocks * count1, 0);
  std::atomic<bool> voxelsOk{ true };
  tbb::parallel_for(std::size_t{ 0 }, c.blocks,
                    [&](std::size_t b)
                    {
                      std::uint32_t* h = c.histogram.data() + b * count1;
                      const std::size_t first = b * c.blockSize,
                                        last = std::min(pointCount, first + c.blockSize);
                      std::uint32_t worst = 0;
                      for (std::size_t p = first; p < last; ++p)
                      {
                        const std::uint32_t v = pointToVoxel[p];
                        worst = std::max(worst, v);
                        if (v < voxelCount)
                          ++h[voxelParent[v]];
                      }
                      if (last > first && worst >= voxelCount)
                        voxelsOk = false;
                    });
  if (!voxelsOk)
    throw Error("partition maps a point to a voxel beyond its " + std::to_string(voxelCount));
  return c;
}

/// Sizes bottom-up, then each level's runs top-down: a superpoint's children are laid out one
/// after the other inside its run, in id order.
void layOutRuns(const Partition& partition, const BlockCounts& counts,
  const std::vector<const std::uint32_t*>& parents, std::vector<std::vector<std::uint32_t>>& size,
  std::vector<std::vector<std::uint32_t>>& begin)
{
  const std::size_t levels = partition.levels.size();
  const std::uint32_t count1 = partition.levels[0].count;
  begin.resize(levels);
  size.resize(levels);
  size[0].assign(count1, 0);
  for (std::size_t b = 0; b < counts.blocks; ++b)
    for (std::uint32_t s = 0; s < count1; ++s)
      size[0][s] += counts.histogram[b * count1 + s];
  for (std::size_t l = 1; l < levels; ++l)
  {
    size[l].assign(partition.levels[l].count, 0);
    for (std::size_t s = 0; s < size[l - 1].size(); ++s)
      size[l][parents[l][s]] += size[l - 1][s];
  }
  std::vector<std::uint32_t>& top = begin[levels - 1];
  top.resize(size[levels - 1].size());
  std::uint32_t position = 0;
  for (std::size_t s = 0; s < top.size(); ++s)
  {
    top[s] = position;
    position += size[levels - 1][s];
  }
  for (std::size_t l = levels - 1; l-- > 0;)
  {
    std::vector<std::uint32_t> cursor = begin[l + 1];
    begin[l].resize(size[l].size());
    for (std::size_t s = 0; s < size[l].size(); ++s)
    {
      std::uint32_t& c = cursor[parents[l + 1][s]];
      begin[l][s] = c;
      c += size[l][s];
    }
  }
}

/// Each block scatters its points behind the earlier blocks' points of each superpoint.
void scatterPoints(BlockCounts& counts, const std::vector<std::uint32_t>& begin1,
  const std::uint32_t* pointToVoxel, const std::uint32_t* voxelParent, std::size_t pointCount,
  Array<std::uint32_t>& order)
{
  const std::size_t count1 = begin1.size();
  tbb::parallel_for(std::size_t{ 0 }, count1,
                    [&](std::size_t s)
                    {
                      std::uint32_t position = begin1[s];
                      for (std::size_t b = 0; b < counts.blocks; ++b)
                      {
                        std::uint32_t& h = counts.histogram[b * count1 + s];
                        const std::uint32_t n = h;
                        h = position;
                        position += n;
                      }
                    });
  order = Array<std::uint32_t>(pointCount);
  tbb::parallel_for(std::size_t{ 0 }, counts.blocks,
                    [&](std::size_t b)
                    {
                      std::uint32_t* cursor = counts.histogram.data() + b * count1;
                      const std::size_t first = b * counts.blockSize,
                                        last = std::min(pointCount, first + counts.blockSize);
                      for (std::size_t p = first; p < last; ++p)
                        order[cursor[voxelParent[pointToVoxel[p]]]++] = static_cast<std::uint32_t>(p);
                    });
}

} // namespace

SuperpointIndex::SuperpointIndex(const Partition& partition)
{
  const VoxelSet& voxels = partition.voxels;
  pointCount_ = voxels.pointToVoxel.size();
  if (pointCount_ >= std::numeric_limits<std::uint32_t>::max())
    throw Error("partition has " + std::to_string(pointCount_) +
                " points; the superpoint index holds at most 2^32 - 1");
  if (partition.cloudPointCount != 0 && partition.cloudPointCount != pointCount_)
    throw Error("partition maps " + std::to_string(pointCount_) +
                " points to voxels but was made for " + std::to_string(partition.cloudPointCount));
  const std::size_t levels = partition.levels.size();
  if (levels == 0)
    return; // only level 0 (raw points): nothing to invert
  checkLevels(partition);
  pointToVoxel_ = voxels.pointToVoxel.data();
  voxelParent_ = partition.levels[0].parent.data();
  parents_.resize(levels);
  for (std::size_t l = 0; l < levels; ++l)
    parents_[l] = partition.levels[l].parent.data();
  BlockCounts counts =
    countPerBlock(pointToVoxel_, voxelParent_, pointCount_, voxels.count, partition.levels[0].count);
  layOutRuns(partition, counts, parents_, size_, begin_);
  scatterPoints(counts, begin_[0], pointToVoxel_, voxelParent_, pointCount_, order_);
}

std::uint32_t SuperpointIndex::superpointCount(int level) const
{
  checkLevel(level);
  return level == 0 ? static_cast<std::uint32_t>(pointCount_)
                    : static_cast<std::uint32_t>(size_[static_cast<std::size_t>(level - 1)].size());
}

void SuperpointIndex::checkLevel(int level) const
{
  if (level < 0 || level > levelCount())
    throw std::out_of_range("brush level " + std::to_string(level) + " outside 0.." +
                            std::to_string(levelCount()));
}

void SuperpointIndex::expand(int level,
                             const std::vector<std::uint32_t>& superpoints,
                             std::vector<std::uint32_t>& out) const
{
  checkLevel(level);
  const std::uint32_t count = superpointCount(level);
  std::vector<std::uint32_t> unique(superpoints);
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  if (!unique.empty() && unique.back() >= count)
    throw std::out_of_range("superpoint " + std::to_string(unique.back()) + " at level " +
                            std::to_string(level) + " of " + std::to_string(count));
  if (level == 0)
  {
    out = std::move(unique);
    return;
  }
  // Offsets of each superpoint's run in the output, then one memcpy per superpoint.
  std::vector<std::size_t> offset(unique.size() + 1, 0);
  for (std::size_t i = 0; i < unique.size(); ++i)
    offset[i + 1] = offset[i] + sizeOf(level, unique[i]);
  out.resize(offset.back());
  const auto copy = [&](std::size_t i)
  {
    const PointSpan run = pointsOf(level, unique[i]);
    if (run.count)
      std::memcpy(out.data() + offset[i], run.first, run.count * sizeof(std::uint32_t));
  };
  if (out.size() < (1u << 18))
    for (std::size_t i = 0; i < unique.size(); ++i)
      copy(i);
  else
    tbb::parallel_for(std::size_t{ 0 }, unique.size(), copy);
}

std::vector<std::uint32_t> SuperpointIndex::expand(
  int level,
  const std::vector<std::uint32_t>& superpoints) const
{
  std::vector<std::uint32_t> out;
  expand(level, superpoints, out);
  return out;
}

std::vector<std::uint32_t> SuperpointIndex::superpointsHit(const std::vector<std::uint32_t>& points,
                                                           int level,
                                                           SuperpointPick pick) const
{
  checkLevel(level);
  for (std::uint32_t p : points)
    if (p >= pointCount_)
      throw std::out_of_range("point " + std::to_string(p) + " of " + std::to_string(pointCount_));
  if (level == 0)
  {
    std::vector<std::uint32_t> hit(points);
    std::sort(hit.begin(), hit.end());
    hit.erase(std::unique(hit.begin(), hit.end()), hit.end());
    return hit;
  }
  // Dense counts: a superpoint count is at most the voxel count, and only touched pages are paid.
  std::vector<std::uint32_t> hits(superpointCount(level), 0);
  std::vector<std::uint32_t> touched;
  for (std::uint32_t p : points)
  {
    const std::uint32_t s = superpointOf(p, level);
    if (hits[s]++ == 0)
      touched.push_back(s);
  }
  std::vector<std::uint32_t> chosen;
  chosen.reserve(touched.size());
  for (std::uint32_t s : touched)
    if (pick == SuperpointPick::AnyHit || 2ull * hits[s] > sizeOf(level, s))
      chosen.push_back(s);
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

std::size_t SuperpointIndex::memoryBytes() const noexcept
{
  std::size_t bytes = order_.bytes() + parents_.size() * sizeof(void*);
  for (std::size_t l = 0; l < begin_.size(); ++l)
    bytes += (begin_[l].size() + size_[l].size()) * sizeof(std::uint32_t);
  return bytes;
}

} // namespace trestle
