#include "core/labels/LabelHistory.h"

#include <algorithm>
#include <stdexcept>
#include <tbb/parallel_sort.h>

namespace trestle
{

LabelHistory::LabelHistory(std::uint8_t* labels, std::size_t size)
  : labels_(labels)
  , size_(size)
{
}

const LabelEdit* LabelHistory::paint(std::vector<std::uint32_t> points, std::uint8_t newClass,
  int level, std::optional<std::uint8_t> onlyFrom)
{
  if (points.size() > (1u << 16))
    tbb::parallel_sort(points.begin(), points.end());
  else
    std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());

  LabelEdit edit;
  edit.newClass = newClass;
  edit.level = level;
  for (std::uint32_t p : points)
  {
    if (p >= size_)
      throw std::out_of_range("label edit names point " + std::to_string(p) + " of " +
        std::to_string(size_));
    const std::uint8_t old = labels_[p];
    if (old == newClass || (onlyFrom && old != *onlyFrom))
      continue;
    edit.points.push_back(p);
    edit.previous.push_back(old);
  }
  if (edit.points.empty())
    return nullptr;
  for (std::uint32_t p : edit.points)
    labels_[p] = newClass;

  edits_.resize(applied_); // a new edit drops the redo stack
  edit.id = nextId_++;
  edits_.push_back(std::move(edit));
  applied_ = edits_.size();
  notify(Event::Applied, edits_.back());
  return &edits_.back();
}

const LabelEdit* LabelHistory::undo()
{
  if (!canUndo())
    return nullptr;
  const LabelEdit& e = edits_[--applied_];
  for (std::size_t i = 0; i < e.points.size(); ++i)
    labels_[e.points[i]] = e.previous[i];
  notify(Event::Undone, e);
  return &e;
}

const LabelEdit* LabelHistory::redo()
{
  if (!canRedo())
    return nullptr;
  const LabelEdit& e = edits_[applied_++];
  for (std::uint32_t p : e.points)
    labels_[p] = e.newClass;
  notify(Event::Redone, e);
  return &e;
}

void LabelHistory::restore(std::vector<LabelEdit> edits, std::size_t applied)
{
  if (applied > edits.size())
    throw std::invalid_argument("restored history applies more edits than it holds");
  edits_ = std::move(edits);
  applied_ = applied;
  nextId_ = 1;
  for (const auto& e : edits_)
    nextId_ = std::max(nextId_, e.id + 1);
}

void LabelHistory::notify(Event event, const LabelEdit& edit) const
{
  if (observer_)
    observer_(event, edit);
}

} // namespace trestle
