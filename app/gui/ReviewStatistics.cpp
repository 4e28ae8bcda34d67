#include "ReviewStatistics.h"

#include "core/eval/ConfusionMatrix.h"

#include <numeric>

namespace trestle::gui
{

ReviewStatistics::ReviewStatistics(const ClassSchema& schema)
  : schema_(schema)
  , classCount_(schema.size())
  , counts_((classCount_ + 1) * (classCount_ + 1), 0)
  , changed_(classCount_ + 1, 0)
{
  indexOfId_.fill(classCount_);
  for (std::size_t i = 0; i < classCount_; ++i)
    indexOfId_[schema.classes()[i].id] = i;
}

void ReviewStatistics::reset(const std::uint8_t* labels,
                             const std::uint8_t* prediction,
                             const std::uint8_t* base,
                             std::size_t size)
{
  std::fill(counts_.begin(), counts_.end(), 0);
  std::fill(changed_.begin(), changed_.end(), 0);
  hasPrediction_ = prediction != nullptr;
  // One pass over (label, prediction) byte pairs into a 256 x 256 table, then folded into the
  // schema's cells: no per-point branching on the schema.
  std::vector<std::uint64_t> pairs(hasPrediction_ ? 256 * 256 : 0, 0);
  std::array<std::uint64_t, 256> changedById{};
  for (std::size_t i = 0; i < size; ++i)
  {
    if (hasPrediction_)
      ++pairs[labels[i] * 256u + prediction[i]];
    changedById[labels[i]] += base && labels[i] != base[i];
  }
  for (std::size_t t = 0; t < 256 && hasPrediction_; ++t)
    for (std::size_t p = 0; p < 256; ++p)
      counts_[indexOfId_[t] * (classCount_ + 1) + indexOfId_[p]] += pairs[t * 256 + p];
  for (std::size_t id = 0; id < 256; ++id)
    changed_[indexOfId_[id]] += changedById[id];
}

void ReviewStatistics::move(std::uint32_t point,
                            std::uint8_t from,
                            std::uint8_t to,
                            const std::uint8_t* prediction,
                            const std::uint8_t* base)
{
  if (hasPrediction_ && prediction)
  {
    const std::size_t p = indexOf(prediction[point]);
    --counts_[indexOf(from) * (classCount_ + 1) + p];
    ++counts_[indexOf(to) * (classCount_ + 1) + p];
  }
  if (base)
  {
    changed_[indexOf(from)] -= from != base[point];
    changed_[indexOf(to)] += to != base[point];
  }
}

void ReviewStatistics::apply(LabelHistory::Event event,
                             const LabelEdit& edit,
                             const std::uint8_t* prediction,
                             const std::uint8_t* base)
{
  const bool undo = event == LabelHistory::Event::Undone;
  for (std::size_t i = 0; i < edit.points.size(); ++i)
  {
    const std::uint8_t before = undo ? edit.newClass : edit.previous[i];
    const std::uint8_t after = undo ? edit.previous[i] : edit.newClass;
    move(edit.points[i], before, after, prediction, base);
  }
}

std::optional<double> ReviewStatistics::iou(std::size_t c) const
{
  if (!hasPrediction_)
    return std::nullopt;
  const std::uint64_t tp = count(c, c);
  std::uint64_t fn = 0;
  std::uint64_t fp = 0;
  for (std::size_t k = 0; k <= classCount_; ++k)
    if (k != c)
      fn += count(c, k);
  for (std::size_t t = 0; t < classCount_; ++t) // truth must be a class
    if (t != c)
      fp += count(t, c);
  const std::uint64_t denominator = tp + fp + fn;
  if (denominator == 0)
    return std::nullopt;
  return static_cast<double>(tp) / static_cast<double>(denominator);
}

std::optional<double> ReviewStatistics::meanIou() const
{
  double sum = 0;
  int defined = 0;
  for (std::size_t c = 0; c < classCount_; ++c)
    if (const auto value = iou(c))
    {
      sum += *value;
      ++defined;
    }
  if (defined == 0)
    return std::nullopt;
  return sum / defined;
}

std::optional<double> ReviewStatistics::accuracy() const
{
  if (!hasPrediction_)
    return std::nullopt;
  std::uint64_t right = 0;
  std::uint64_t all = 0;
  for (std::size_t t = 0; t < classCount_; ++t)
    for (std::size_t p = 0; p <= classCount_; ++p)
    {
      all += count(t, p);
      right += t == p ? count(t, p) : 0;
    }
  if (all == 0)
    return std::nullopt;
  return static_cast<double>(right) / static_cast<double>(all);
}

std::uint64_t ReviewStatistics::changedTotal() const noexcept
{
  return std::accumulate(changed_.begin(), changed_.end(), std::uint64_t{ 0 });
}

ConfusionMatrix ReviewStatistics::toConfusionMatrix() const
{
  ConfusionMatrix matrix(schema_);
  const std::uint8_t unlabelled = schema_.unlabelled().id;
  for (std::size_t t = 0; t <= classCount_; ++t)
    for (std::size_t p = 0; p <= classCount_; ++p)
    {
      const std::uint8_t truthId = t < classCount_ ? schema_.classes()[t].id : unlabelled;
      const std::uint8_t predictedId = p < classCount_ ? schema_.classes()[p].id : unlabelled;
      if (count(t, p))
        matrix.addCount(truthId, predictedId, count(t, p));
    }
  return matrix;
}

} // namespace trestle::gui
