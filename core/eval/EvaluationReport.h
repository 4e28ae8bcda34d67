#pragma once
// The evaluation of one or more (truth, prediction) cloud pairs: a confusion matrix per cloud and
// their sum, the "all clouds" figures that Tables 4–8 of the paper report. Aggregation pools the
// points (sums the matrices) rather than averaging per-cloud IoUs, so a large cloud weighs more.

#include "core/eval/ConfusionMatrix.h"
#include "core/eval/SegmentationMetrics.h"

#include <string>
#include <vector>

namespace trestle
{

struct CloudEvaluation
{
  std::string name; ///< shown in reports (usually the truth file's stem)
  std::string truthSource; ///< file (or description) the truth came from
  std::string predictionSource;
  ConfusionMatrix matrix;
  SegmentationMetrics metrics;
};

class EvaluationReport
{
public:
  explicit EvaluationReport(const ClassSchema& schema);

  /// Evaluates one cloud pair; throws Error when the two arrays differ in length.
  void addCloud(std::string name, std::string truthSource, std::string predictionSource,
    const std::uint8_t* truth, std::size_t truthCount, const std::uint8_t* prediction,
    std::size_t predictionCount);

  const ClassSchema& schema() const noexcept { return total_.schema(); }
  const std::vector<CloudEvaluation>& clouds() const noexcept { return clouds_; }
  const ConfusionMatrix& totalMatrix() const noexcept { return total_; }
  const SegmentationMetrics& totalMetrics() const noexcept { return totalMetrics_; }

private:
  std::vector<CloudEvaluation> clouds_;
  ConfusionMatrix total_;
  SegmentationMetrics totalMetrics_;
};

} // namespace trestle
