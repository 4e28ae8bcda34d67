#include "core/labels/BrushStroke.h"

#include "core/util/Parallel.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace trestle
{

BrushStroke::BrushStroke(const SuperpointIndex* index,
                         std::size_t pointCount,
                         BrushSettings settings)
  : index_(index)
  , pointCount_(pointCount)
  , settings_(settings)
  , hitBits_((pointCount + 63) / 64, 0)
{
  const int levels = index ? index->levelCount() : 0;
  if (settings.level < 0 || settings.level > levels)
    throw std::out_of_range("brush level " + std::to_string(settings.level) + " outside 0.." +
                            std::to_string(levels) + (index ? "" : " (no partition)"));
  if (index && index->pointCount() != pointCount)
    throw std::invalid_argument("superpoint index covers " + std::to_string(index->pointCount()) +
                                " points, the cloud has " + std::to_string(pointCount));
  if (settings.level > 0)
  {
    hitCount_.assign(index->superpointCount(settings.level), 0);
    isChosen_.assign(hitCount_.size(), 0);
  }
}

const std::vector<std::uint32_t>& BrushStroke::add(const std::vector<std::uint32_t>& selected)
{
  joined_.clear();
  for (std::uint32_t p : selected)
    if (p >= pointCount_)
      throw std::out_of_range("brush selected point " + std::to_string(p) + " of " +
                              std::to_string(pointCount_));
  // Points under the brush for the first time this stroke (a dab overlaps the previous one).
  fresh_.clear();
  for (std::uint32_t p : selected)
  {
    std::uint64_t& word = hitBits_[p >> 6];
    const std::uint64_t bit = std::uint64_t{ 1 } << (p & 63);
    if (word & bit)
      continue;
    word |= bit;
    fresh_.push_back(p);
  }
  if (settings_.level == 0)
  {
    chosen_.insert(chosen_.end(), fresh_.begin(), fresh_.end());
    joined_ = fresh_;
    return joined_;
  }
  // Their superpoints (parent-chain lookups, in parallel), then the counts in order.
  const int level = settings_.level;
  parallelForBlocks(
    fresh_.size(),
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
        fresh_[i] = index_->superpointOf(fresh_[i], level);
    },
    1 << 14);
  freshSuperpoints_.clear();
  for (std::uint32_t s : fresh_)
  {
    const std::uint32_t hits = ++hitCount_[s];
    if (isChosen_[s])
      continue;
    if (settings_.pick == SuperpointPick::AnyHit || 2ull * hits > index_->sizeOf(level, s))
    {
      isChosen_[s] = 1;
      chosen_.push_back(s);
      freshSuperpoints_.push_back(s);
    }
  }
  index_->expand(level, freshSuperpoints_, joined_);
  return joined_;
}

std::vector<std::uint32_t> BrushStroke::points() const
{
  if (settings_.level == 0)
    return chosen_;
  return index_->expand(settings_.level, chosen_);
}

const LabelEdit* BrushStroke::commit(LabelHistory& history)
{
  // Emptied only once the edit is in: a stroke the history refused is not lost.
  const LabelEdit* edit =
    history.paint(points(), settings_.classId, settings_.level, settings_.onlyFrom);
  clear();
  return edit;
}

void BrushStroke::clear()
{
  std::fill(hitBits_.begin(), hitBits_.end(), 0);
  std::fill(hitCount_.begin(), hitCount_.end(), 0);
  std::fill(isChosen_.begin(), isChosen_.end(), 0);
  chosen_.clear();
  joined_.clear();
}

} // namespace trestle
