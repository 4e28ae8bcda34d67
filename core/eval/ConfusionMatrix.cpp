#include "core/eval/ConfusionMatrix.h"

#include "core/util/Error.h"

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <numeric>

namespace trestle
{

ConfusionMatrix::ConfusionMatrix(const ClassSchema& schema)
  : schema_(schema)
  , classCount_(schema.size())
{
  indexOfId_.fill(-1);
  for (std::size_t i = 0; i < classCount_; ++i)
    indexOfId_[schema.classes()[i].id] = static_cast<int>(i);
  counts_.assign(classCount_ * classCount_, 0);
  invalidPrediction_.assign(classCount_, 0);
}

void ConfusionMatrix::add(const std::uint8_t* truth, const std::uint8_t* prediction, std::size_t n)
{
  // Counting on a 256 x 256 id table keeps the inner loop branch-free; the table is folded into
  // classes once per block. Blocks are large so the fold is negligible next to the counting.
  using IdTable = std::vector<std::uint64_t>;
  tbb::combinable<IdTable> tables([] { return IdTable(256 * 256, 0); });
  constexpr std::size_t kGrain = 1 << 18;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      IdTable& table = tables.local();
      for (std::size_t i = r.begin(); i < r.end(); ++i)
        ++table[static_cast<std::size_t>(truth[i]) * 256 + prediction[i]];
    });
  tables.combine_each(
    [&](const IdTable& table)
    {
      for (int t = 0; t < 256; ++t)
      {
        const std::uint64_t* row = table.data() + t * 256;
        const int ti = indexOfId_[t];
        for (int p = 0; p < 256; ++p)
        {
          if (!row[p])
            continue;
          if (ti < 0)
            ignored_[t] += row[p];
          else if (indexOfId_[p] < 0)
            invalidPrediction_[ti] += row[p];
          else
            counts_[ti * classCount_ + indexOfId_[p]] += row[p];
        }
      }
    });
}

void ConfusionMatrix::addCount(std::uint8_t truth, std::uint8_t prediction,
  std::uint64_t n) noexcept
{
  const int ti = indexOfId_[truth];
  if (ti < 0)
    ignored_[truth] += n;
  else if (indexOfId_[prediction] < 0)
    invalidPrediction_[ti] += n;
  else
    counts_[ti * classCount_ + indexOfId_[prediction]] += n;
}

void ConfusionMatrix::merge(const ConfusionMatrix& other)
{
  if (other.schema_.fingerprint() != schema_.fingerprint())
    throw Error("cannot add a confusion matrix of schema '" + other.schema_.name() +
      "' to one of schema '" + schema_.name() + "'");
  for (std::size_t i = 0; i < counts_.size(); ++i)
    counts_[i] += other.counts_[i];
  for (std::size_t i = 0; i < classCount_; ++i)
    invalidPrediction_[i] += other.invalidPrediction_[i];
  for (std::size_t i = 0; i < ignored_.size(); ++i)
    ignored_[i] += other.ignored_[i];
}

std::uint64_t ConfusionMatrix::ignoredPoints() const noexcept
{
  return std::accumulate(ignored_.begin(), ignored_.end(), std::uint64_t{ 0 });
}

std::uint64_t ConfusionMatrix::evaluatedPoints() const noexcept
{
  return std::accumulate(counts_.begin(), counts_.end(), std::uint64_t{ 0 }) +
    std::accumulate(invalidPrediction_.begin(), invalidPrediction_.end(), std::uint64_t{ 0 });
}

} // namespace trestle
