#pragma once
// Point counts of (truth class, predicted class) pairs over one or more clouds: the single
// computation every IoU figure and report is derived from (Eq. 5 of the paper).
//
// Rows and columns are the classes of a ClassSchema, in schema order. Truth ids that are not a
// class of the schema (255 = unlabelled, or any id the schema lacks) are never a class: those
// points are counted as ignored, per id, and take no part in any figure. A prediction outside the
// schema on a point whose truth is a class is an error of that point (a false negative of its
// truth class); it is counted in a separate per-row column so a report can show it.

#include "core/cloud/ClassSchema.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle
{

class ConfusionMatrix
{
public:
  explicit ConfusionMatrix(const ClassSchema& schema);

  /// Counts n points; truth[i] and prediction[i] are class ids. Runs in parallel.
  void add(const std::uint8_t* truth, const std::uint8_t* prediction, std::size_t n);
  /// Counts `n` points of truth id `truth` predicted as id `prediction` (same rules as add()).
  void addCount(std::uint8_t truth, std::uint8_t prediction, std::uint64_t n) noexcept;
  /// Adds another matrix's counts; throws Error when it was made for another schema.
  void merge(const ConfusionMatrix& other);

  const ClassSchema& schema() const noexcept { return schema_; }
  std::size_t classCount() const noexcept { return classCount_; }
  /// Points whose truth is class row and whose prediction is class column (schema indices).
  std::uint64_t count(std::size_t truthIndex, std::size_t predictedIndex) const noexcept
  {
    return counts_[truthIndex * classCount_ + predictedIndex];
  }
  /// Points of truth class row predicted as an id outside the schema.
  std::uint64_t invalidPredictions(std::size_t truthIndex) const noexcept
  {
    return invalidPrediction_[truthIndex];
  }
  /// Points whose truth id is not a class of the schema, per id (index = id).
  const std::array<std::uint64_t, 256>& ignoredByTruthId() const noexcept { return ignored_; }
  std::uint64_t ignoredPoints() const noexcept;
  /// Points with a truth class (the ones every figure is computed over).
  std::uint64_t evaluatedPoints() const noexcept;
  /// Every point ever added, evaluated or ignored.
  std::uint64_t totalPoints() const noexcept { return evaluatedPoints() + ignoredPoints(); }

  /// Schema index of a class id, or -1 when the id is not a class of the schema.
  int indexOf(std::uint8_t id) const noexcept { return indexOfId_[id]; }

private:
  ClassSchema schema_;
  std::size_t classCount_ = 0;
  std::array<int, 256> indexOfId_{};
  std::vector<std::uint64_t> counts_; ///< classCount_ x classCount_, row = truth
  std::vector<std::uint64_t> invalidPrediction_; ///< per truth class
  std::array<std::uint64_t, 256> ignored_{};
};

} // namespace trestle
