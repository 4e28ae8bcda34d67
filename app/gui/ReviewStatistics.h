#pragma once
// The figures of the review panel, kept up to date edit by edit: the confusion matrix of the
// prediction against the current labels, per-class IoU (Eq. 5 of the paper) and how many points
// of each class differ from the base labels. reset() counts once over the cloud; apply() then
// moves only the points of one LabelEdit between cells, O(points in the edit), so the panel keeps
// up while the user paints a 20 M-point cloud.
//
// Rows are truth (current labels), columns prediction, both in schema order; the last row and
// column (index classCount()) collect ids that are not classes of the schema (unlabelled).
// Points whose truth is not a class take no part in IoU, as in ConfusionMatrix.

#include "core/cloud/ClassSchema.h"
#include "core/labels/LabelHistory.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace trestle
{
class ConfusionMatrix;
}

namespace trestle::gui
{

class ReviewStatistics
{
public:
  explicit ReviewStatistics(const ClassSchema& schema);

  /// Counts every point. `prediction` may be null (then only the changed counts are kept).
  void reset(const std::uint8_t* labels,
             const std::uint8_t* prediction,
             const std::uint8_t* base,
             std::size_t size);
  /// Moves the points of one edit (after it was applied, undone or redone).
  void apply(LabelHistory::Event event,
             const LabelEdit& edit,
             const std::uint8_t* prediction,
             const std::uint8_t* base);

  std::size_t classCount() const noexcept { return classCount_; }
  bool hasPrediction() const noexcept { return hasPrediction_; }
  /// Points of truth row `truthIndex` predicted as column `predictedIndex` (see above).
  std::uint64_t count(std::size_t truthIndex, std::size_t predictedIndex) const noexcept
  {
    return counts_[truthIndex * (classCount_ + 1) + predictedIndex];
  }
  /// IoU of one class; nullopt when the class appears in neither truth nor prediction.
  std::optional<double> iou(std::size_t classIndex) const;
  /// Mean over the classes whose IoU is defined; nullopt when none is.
  std::optional<double> meanIou() const;
  /// Share of evaluated points whose prediction equals the label; nullopt with none evaluated.
  std::optional<double> accuracy() const;
  /// Points now of class row `index` (classCount() = unlabelled) that differ from the base labels.
  std::uint64_t changed(std::size_t index) const noexcept { return changed_[index]; }
  std::uint64_t changedTotal() const noexcept;
  /// The same counts as a ConfusionMatrix, for the report writers.
  ConfusionMatrix toConfusionMatrix() const;

private:
  std::size_t indexOf(std::uint8_t id) const noexcept { return indexOfId_[id]; }
  void move(std::uint32_t point,
            std::uint8_t from,
            std::uint8_t to,
            const std::uint8_t* prediction,
            const std::uint8_t* base);

  ClassSchema schema_;
  std::size_t classCount_;
  std::array<std::size_t, 256> indexOfId_{};
  std::vector<std::uint64_t> counts_;  ///< (classCount + 1)^2, row = truth
  std::vector<std::uint64_t> changed_; ///< classCount + 1
  bool hasPrediction_ = false;
};

} // namespace trestle::gui
