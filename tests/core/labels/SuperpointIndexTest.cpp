#include "core/labels/SuperpointIndex.h"

#include "core/util/Error.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <random>
#include <set>

using namespace trestle;

namespace
{

/// 12 points, 6 voxels, 3 level-1 and 2 level-2 superpoints, ids deliberately out of order.
Partition smallPartition()
{
  Partition p;
  p.voxels.count = 6;
  p.voxels.pointToVoxel = { 0, 1, 1, 2, 3, 3, 4, 5, 5, 0, 2, 4 };
  PartitionLevel l1;
  l1.count = 3;
  l1.parent = { 2, 0, 1, 2, 0, 1 };
  PartitionLevel l2;
  l2.count = 2;
  l2.parent = { 1, 0, 1 };
  p.levels = { l1, l2 };
  p.cloudPointCount = 12;
  return p;
}

/// Raw points of superpoint s at level, by walking every point's parent chain (the oracle).
std::set<std::uint32_t> bruteForce(const Partition& p, int level, std::uint32_t s)
{
  std::set<std::uint32_t> out;
  for (std::uint32_t point = 0; point < p.voxels.pointToVoxel.size(); ++point)
  {
    std::uint32_t id = point;
    if (level > 0)
    {
      id = p.voxels.pointToVoxel[point];
      for (int l = 0; l < level; ++l)
        id = p.levels[l].parent[id];
    }
    if (id == s)
      out.insert(point);
  }
  return out;
}

std::set<std::uint32_t> asSet(const std::vector<std::uint32_t>& v)
{
  return { v.begin(), v.end() };
}

/// A random hierarchy of `points` points over `voxels` voxels and the given level sizes.
Partition randomPartition(std::size_t points,
                          std::uint32_t voxels,
                          const std::vector<std::uint32_t>& counts,
                          unsigned seed)
{
  std::mt19937 rng(seed);
  Partition p;
  p.voxels.count = voxels;
  p.voxels.pointToVoxel.resize(points);
  for (auto& v : p.voxels.pointToVoxel)
    v = rng() % voxels;
  std::uint32_t below = voxels;
  for (std::uint32_t c : counts)
  {
    PartitionLevel level;
    level.count = c;
    level.parent.resize(below);
    for (auto& parent : level.parent)
      parent = rng() % c;
    p.levels.push_back(level);
    below = c;
  }
  return p;
}

} // namespace

TEST(SuperpointIndex, ExpandsEveryLevelToExactlyTheRawPointsOfTheSuperpoints)
{
  const Partition p = smallPartition();
  const SuperpointIndex index(p);
  ASSERT_EQ(index.levelCount(), 2);
  EXPECT_EQ(index.superpointCount(0), 12u);
  EXPECT_EQ(index.superpointCount(1), 3u);
  EXPECT_EQ(index.superpointCount(2), 2u);
  for (int level = 1; level <= 2; ++level)
    for (std::uint32_t s = 0; s < index.superpointCount(level); ++s)
    {
      const std::vector<std::uint32_t> raw = index.expand(level, { s });
      EXPECT_EQ(asSet(raw), bruteForce(p, level, s)) << "level " << level << " superpoint " << s;
      EXPECT_EQ(raw.size(), index.sizeOf(level, s));
    }
  // Level-1 superpoint 2 holds voxels 0 and 3 = points 0, 9, 4, 5.
  EXPECT_EQ(asSet(index.expand(1, { 2 })), (std::set<std::uint32_t>{ 0, 4, 5, 9 }));
  // Several superpoints at once, duplicates ignored; level 0 is the points themselves.
  EXPECT_EQ(asSet(index.expand(1, { 0, 2, 0 })),
            (std::set<std::uint32_t>{ 0, 1, 2, 4, 5, 6, 9, 11 }));
  EXPECT_EQ(index.expand(1, { 0, 2, 0 }).size(), 8u);
  EXPECT_EQ(index.expand(0, { 7, 3, 7 }), (std::vector<std::uint32_t>{ 3, 7 }));
  EXPECT_EQ(asSet(index.expand(2, { 0, 1 })).size(), 12u);
}

TEST(SuperpointIndex, SuperpointOfFollowsTheParentChain)
{
  const Partition p = smallPartition();
  const SuperpointIndex index(p);
  for (std::uint32_t point = 0; point < 12; ++point)
  {
    EXPECT_EQ(index.superpointOf(point, 0), point);
    const std::uint32_t s1 = p.levels[0].parent[p.voxels.pointToVoxel[point]];
    EXPECT_EQ(index.superpointOf(point, 1), s1);
    EXPECT_EQ(index.superpointOf(point, 2), p.levels[1].parent[s1]);
  }
}

TEST(SuperpointIndex, EverySuperpointIsOneRunNestedInItsParentsRun)
{
  // Big enough that the point scatter runs in several parallel blocks.
  const Partition p = randomPartition(1 << 20, 300000, { 5000, 300, 20 }, 7);
  const SuperpointIndex index(p);
  ASSERT_EQ(index.ordering().size(), p.voxels.pointToVoxel.size());
  std::vector<std::uint32_t> seen(index.pointCount(), 0);
  for (std::uint32_t point : index.ordering())
    ++seen[point];
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](std::uint32_t n) { return n == 1; }));
  for (int level = 1; level <= 3; ++level)
    for (std::uint32_t s = 0; s < index.superpointCount(level); s += 37)
    {
      const PointSpan run = index.pointsOf(level, s);
      for (std::uint32_t point : run)
        ASSERT_EQ(index.superpointOf(point, level), s);
      // Within a level-1 superpoint, ascending point order.
      if (level == 1)
      {
        EXPECT_TRUE(std::is_sorted(run.begin(), run.end()));
      }
      if (level < 3)
      {
        const std::uint32_t parent = p.levels[level].parent[s];
        const std::uint32_t lo = index.firstPosition(level + 1, parent);
        EXPECT_GE(index.firstPosition(level, s), lo);
        EXPECT_LE(index.firstPosition(level, s) + run.size(), lo + index.sizeOf(level + 1, parent));
      }
    }
  std::size_t total = 0;
  for (std::uint32_t s = 0; s < index.superpointCount(2); ++s)
    total += index.sizeOf(2, s);
  EXPECT_EQ(total, index.pointCount());
  // 4 bytes per point for the ordering, two uint32 per superpoint.
  EXPECT_LE(index.memoryBytes(), 4 * index.pointCount() + 8 * (5000 + 300 + 20) + 64);
}

TEST(SuperpointIndex, MajorityPicksOnlySuperpointsMoreThanHalfHit)
{
  const Partition p = smallPartition();
  const SuperpointIndex index(p);
  // Level-1 superpoint 2 = {0, 4, 5, 9}; superpoint 0 = {1, 2, 6, 11}.
  EXPECT_EQ(index.superpointsHit({ 0, 4, 1 }, 1, SuperpointPick::AnyHit),
            (std::vector<std::uint32_t>{ 0, 2 }));
  EXPECT_TRUE(index.superpointsHit({ 0, 4, 1 }, 1, SuperpointPick::Majority).empty());
  EXPECT_EQ(index.superpointsHit({ 0, 4, 5, 1 }, 1, SuperpointPick::Majority),
            (std::vector<std::uint32_t>{ 2 }));
}

TEST(SuperpointIndex, RefusesInconsistentPartitionsAndBadQueries)
{
  Partition p = smallPartition();
  p.levels[0].parent[3] = 7; // beyond the 3 level-1 superpoints
  EXPECT_THROW(SuperpointIndex{ p }, Error);
  p = smallPartition();
  p.voxels.pointToVoxel[5] = 6; // beyond the 6 voxels
  EXPECT_THROW(SuperpointIndex{ p }, Error);
  p = smallPartition();
  p.levels[1].parent.pop_back(); // does not cover level 1
  EXPECT_THROW(SuperpointIndex{ p }, Error);

  const Partition good = smallPartition();
  const SuperpointIndex index(good);
  EXPECT_THROW(index.expand(3, { 0 }), std::out_of_range);
  EXPECT_THROW(index.expand(1, { 3 }), std::out_of_range);
  EXPECT_THROW(index.superpointsHit({ 12 }, 1), std::out_of_range);
}

TEST(SuperpointIndex, PartitionWithoutLevelsOffersRawPointsOnly)
{
  Partition p;
  p.voxels.count = 2;
  p.voxels.pointToVoxel = { 0, 1, 1 };
  const SuperpointIndex index(p);
  EXPECT_EQ(index.levelCount(), 0);
  EXPECT_EQ(index.expand(0, { 2, 0 }), (std::vector<std::uint32_t>{ 0, 2 }));
  EXPECT_THROW(index.expand(1, { 0 }), std::out_of_range);
}
