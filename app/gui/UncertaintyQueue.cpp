#include "UncertaintyQueue.h"

#include <algorithm>
#include <numeric>

namespace trestle::gui
{

void UncertaintyQueue::reset(const std::vector<float>& confidence)
{
  order_.resize(confidence.size());
  std::iota(order_.begin(), order_.end(), 0u);
  std::stable_sort(order_.begin(),
                   order_.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return confidence[a] < confidence[b]; });
  reviewed_.assign(confidence.size(), false);
  cursor_ = 0;
  reviewedCount_ = 0;
}

std::optional<std::uint32_t> UncertaintyQueue::next()
{
  while (cursor_ < order_.size() && reviewed_[order_[cursor_]])
    ++cursor_;
  if (cursor_ == order_.size())
    return std::nullopt;
  const std::uint32_t superpoint = order_[cursor_++];
  markReviewed(superpoint);
  return superpoint;
}

std::vector<std::uint32_t> UncertaintyQueue::upcoming(std::size_t count) const
{
  std::vector<std::uint32_t> out;
  for (std::size_t k = cursor_; k < order_.size() && out.size() < count; ++k)
    if (!reviewed_[order_[k]])
      out.push_back(order_[k]);
  return out;
}

void UncertaintyQueue::markReviewed(std::uint32_t superpoint)
{
  if (superpoint >= reviewed_.size() || reviewed_[superpoint])
    return;
  reviewed_[superpoint] = true;
  ++reviewedCount_;
}

bool UncertaintyQueue::isReviewed(std::uint32_t superpoint) const
{
  return superpoint < reviewed_.size() && reviewed_[superpoint];
}

} // namespace trestle::gui
