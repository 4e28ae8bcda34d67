#pragma once
// Which raw points each superpoint holds, at every level of a Partition, for the brush: a stroke
// names superpoints and has to become raw point indices within a frame.
//
// Levels here are brush levels, as in LabelEdit: 0 = the raw points themselves, l >= 1 = the
// superpoints of Partition::levels[l - 1]. (PartitionQuality calls the voxels level 0; the brush
// never paints voxels.)
//
// Layout: one ordering of all raw points, sorted by their top-level superpoint, then the level
// below ... then level 1, and by point index within a level-1 superpoint. Because the levels nest,
// every superpoint of every level is one contiguous run of that ordering, so the whole index costs
// 4 bytes per raw point for all levels together plus two uint32 per superpoint. Expanding a
// superpoint is a memcpy of its run.

#include "core/partition/Partition.h"
#include "core/util/Array.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle
{

/// A read-only run of raw point indices.
struct PointSpan
{
  const std::uint32_t* first = nullptr;
  std::size_t count = 0;
  const std::uint32_t* begin() const noexcept { return first; }
  const std::uint32_t* end() const noexcept { return first + count; }
  std::size_t size() const noexcept { return count; }
  bool empty() const noexcept { return count == 0; }
};

/// How touched superpoints are chosen from the raw points a brush hit.
enum class SuperpointPick
{
  AnyHit,  ///< every superpoint with at least one hit point
  Majority ///< only superpoints with more than half of their raw points hit
};

class SuperpointIndex
{
public:
  /// Builds the index in O(points + superpoints), in parallel. `partition` must outlive the index:
  /// its point -> voxel map and parent arrays are read in place, not copied. Throws Error when the
  /// partition is inconsistent (a parent or voxel id out of range, sizes that do not match).
  explicit SuperpointIndex(const Partition& partition);

  /// Superpoint levels L; valid brush levels are 0..L.
  int levelCount() const noexcept { return static_cast<int>(begin_.size()); }
  std::size_t pointCount() const noexcept { return pointCount_; }
  /// Superpoints at `level` (the point count at level 0).
  std::uint32_t superpointCount(int level) const;

  /// Superpoint at `level` of raw point `point` (itself at level 0), through the parent chain:
  /// O(level) lookups, no bounds checks (callers pass valid points and levels).
  std::uint32_t superpointOf(std::uint32_t point, int level) const noexcept
  {
    if (level <= 0)
      return point;
    std::uint32_t s = voxelParent_[pointToVoxel_[point]];
    for (int l = 1; l < level; ++l)
      s = parents_[l][s];
    return s;
  }

  /// Raw points of one superpoint at `level` >= 1, ascending within each level-1 superpoint.
  PointSpan pointsOf(int level, std::uint32_t superpoint) const noexcept
  {
    const std::size_t l = static_cast<std::size_t>(level - 1);
    return { order_.data() + begin_[l][superpoint], size_[l][superpoint] };
  }
  /// Raw points in one superpoint (1 at level 0).
  std::uint32_t sizeOf(int level, std::uint32_t superpoint) const noexcept
  {
    return level <= 0 ? 1u : size_[static_cast<std::size_t>(level - 1)][superpoint];
  }

  /// All raw points of `superpoints` at `level` (duplicates ignored; level 0: the points
  /// themselves, sorted and unique) into `out`, which is replaced. Parallel for big results.
  /// Throws std::out_of_range for a bad level or superpoint id.
  void expand(int level,
              const std::vector<std::uint32_t>& superpoints,
              std::vector<std::uint32_t>& out) const;
  std::vector<std::uint32_t> expand(int level, const std::vector<std::uint32_t>& superpoints) const;

  /// Superpoints at `level` touched by raw `points` (no duplicates expected among them), ascending.
  /// At level 0 the points themselves, sorted and unique.
  std::vector<std::uint32_t> superpointsHit(const std::vector<std::uint32_t>& points,
                                            int level,
                                            SuperpointPick pick = SuperpointPick::AnyHit) const;

  /// The shared ordering (empty when the partition has no levels).
  const Array<std::uint32_t>& ordering() const noexcept { return order_; }
  /// First position in ordering() of a superpoint at `level` >= 1.
  std::uint32_t firstPosition(int level, std::uint32_t superpoint) const noexcept
  {
    return begin_[static_cast<std::size_t>(level - 1)][superpoint];
  }
  /// Bytes this index owns (the partition's own arrays not counted).
  std::size_t memoryBytes() const noexcept;

private:
  void checkLevel(int level) const;

  std::size_t pointCount_ = 0;
  const std::uint32_t* pointToVoxel_ = nullptr;
  const std::uint32_t* voxelParent_ = nullptr; ///< levels[0].parent
  std::vector<const std::uint32_t*> parents_;  ///< parents_[l] = levels[l].parent (l >= 1 used)
  Array<std::uint32_t> order_;
  std::vector<std::vector<std::uint32_t>> begin_; ///< per level - 1: first position per superpoint
  std::vector<std::vector<std::uint32_t>> size_;  ///< per level - 1: raw points per superpoint
};

} // namespace trestle
