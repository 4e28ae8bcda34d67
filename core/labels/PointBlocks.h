#pragma once
// Short runs of a point ordering with their bounding boxes, so that a screen-space query projects
// a run's eight box corners first and reads its points only when the box reaches the brush: a
// 40-pixel brush on a 20 M-point cloud then projects a small share of the points.
//
// With a SuperpointIndex the runs follow its ordering and never cross a level-1 superpoint, whose
// points lie close together; without one they are runs of the file order (scanners write points
// along their path, so those are compact too). Either way the culling is conservative: a point is
// never skipped because of its box.

#include "core/labels/SuperpointIndex.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle
{

class PointBlocks
{
public:
  PointBlocks() = default;
  /// `xyz` holds 3 floats per point (local coordinates); `index` may be null. Blocks hold at most
  /// `maxBlockSize` points. O(points), parallel.
  PointBlocks(const float* xyz,
              std::size_t pointCount,
              const SuperpointIndex* index,
              std::uint32_t maxBlockSize = 1024);

  std::size_t blockCount() const noexcept { return first_.empty() ? 0 : first_.size() - 1; }
  std::size_t pointCount() const noexcept { return pointCount_; }
  /// Positions [first(b), first(b + 1)) of the ordering belong to block b.
  std::uint32_t first(std::size_t block) const noexcept { return first_[block]; }
  /// Point at an ordering position.
  std::uint32_t pointAt(std::uint32_t position) const noexcept
  {
    return order_ ? order_[position] : position;
  }
  /// Box of block b: min x, y, z then max x, y, z.
  const float* box(std::size_t block) const noexcept { return boxes_.data() + 6 * block; }

  /// Groups of kGroupSize consecutive blocks (neighbours in the ordering, so close in space) with
  /// the union of their boxes: a query tests the groups first and only their blocks after.
  static constexpr std::size_t kGroupSize = 32;
  std::size_t groupCount() const noexcept { return groupBoxes_.size() / 6; }
  const float* groupBox(std::size_t group) const noexcept { return groupBoxes_.data() + 6 * group; }

private:
  std::size_t pointCount_ = 0;
  const std::uint32_t* order_ = nullptr; ///< null = identity
  std::vector<std::uint32_t> first_;
  std::vector<float> boxes_;
  std::vector<float> groupBoxes_;
};

} // namespace trestle
