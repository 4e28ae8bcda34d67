#pragma once
// "Next most uncertain": the level-1 superpoints in order of rising prediction confidence, each
// handed out once. A superpoint counts as reviewed when the queue handed it out or when the user
// painted it, so N never sends the user back to something already looked at.

#include <cstdint>
#include <optional>
#include <vector>

namespace trestle::gui
{

class UncertaintyQueue
{
public:
  /// Orders the superpoints by `confidence` (one per level-1 superpoint), lowest first; ties by id.
  void reset(const std::vector<float>& confidence);
  void clear() { reset({}); }
  /// The least confident superpoint not yet reviewed, now marked reviewed; nullopt when all are.
  std::optional<std::uint32_t> next();
  void markReviewed(std::uint32_t superpoint);
  /// The next `count` superpoints next() would hand out, in order (none marked).
  std::vector<std::uint32_t> upcoming(std::size_t count) const;
  bool isReviewed(std::uint32_t superpoint) const;
  std::size_t reviewedCount() const noexcept { return reviewedCount_; }
  std::size_t size() const noexcept { return order_.size(); }

private:
  std::vector<std::uint32_t> order_;
  std::vector<bool> reviewed_;
  std::size_t cursor_ = 0; ///< everything before it in order_ is reviewed
  std::size_t reviewedCount_ = 0;
};

} // namespace trestle::gui
