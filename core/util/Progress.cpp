#include "core/util/Progress.h"

#include "core/util/Error.h"

#include <algorithm>

namespace trestle
{

ProgressSpan::ProgressSpan(Progress* parent, double begin, double end)
  : parent_(parent)
  , begin_(begin)
  , end_(end)
{
}

void ProgressSpan::setStage(const std::string& stage)
{
  if (parent_)
    parent_->setStage(stage);
}

void ProgressSpan::update(double fraction)
{
  if (parent_)
    parent_->update(begin_ + (end_ - begin_) * std::clamp(fraction, 0.0, 1.0));
}

bool ProgressSpan::isCancelRequested() const
{
  return parent_ && parent_->isCancelRequested();
}

void throwIfCancelled(const Progress* progress)
{
  if (progress && progress->isCancelRequested())
    throw Cancelled();
}

void reportProgress(Progress* progress, double fraction)
{
  if (!progress)
    return;
  progress->update(fraction);
  if (progress->isCancelRequested())
    throw Cancelled();
}

} // namespace trestle
