#pragma once
// The figures of Eq. 5 and Tables 4–8 derived from one ConfusionMatrix: per-class IoU, precision,
// recall and point counts, mIoU and overall accuracy.
//
// Conventions (the paper leaves them open; these are the usual ones):
// - IoU_c = TP / (TP + FP + FN). It is undefined when TP + FP + FN = 0, i.e. the class is absent
//   from the truth and never predicted; an undefined IoU is reported as such ("n/a", JSON null)
//   and left out of mIoU, which is the mean over the classes whose IoU is defined. A class absent
//   from the truth but predicted has IoU 0 and counts.
// - Precision_c = TP / (TP + FP), undefined when the class is never predicted; recall_c =
//   TP / (TP + FN), undefined when the class is absent from the truth.
// - Points whose truth is not a schema class are ignored: not in TP, FP, FN or accuracy.
//   A prediction outside the schema on a labelled point is an FN of its truth class (FP of none).
// - Overall accuracy = sum TP / evaluated points; undefined when no point was evaluated.

#include "core/eval/ConfusionMatrix.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace trestle
{

struct ClassMetrics
{
  std::uint8_t id = 0;
  std::string name;
  std::uint64_t truePositives = 0;
  std::uint64_t falsePositives = 0;
  std::uint64_t falseNegatives = 0;
  std::uint64_t truthPoints = 0; ///< points whose truth is this class
  std::uint64_t predictedPoints = 0; ///< evaluated points predicted as this class
  std::optional<double> iou;
  std::optional<double> precision;
  std::optional<double> recall;
};

struct SegmentationMetrics
{
  std::vector<ClassMetrics> classes; ///< schema order
  std::optional<double> meanIou; ///< over classes with a defined IoU
  std::size_t classesInMean = 0;
  std::optional<double> overallAccuracy;
  std::uint64_t evaluatedPoints = 0;
  std::uint64_t ignoredPoints = 0;
  std::uint64_t invalidPredictions = 0; ///< labelled points predicted outside the schema

  static SegmentationMetrics fromMatrix(const ConfusionMatrix& matrix);
};

} // namespace trestle
