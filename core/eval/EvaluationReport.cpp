#include "core/eval/EvaluationReport.h"

#include "core/util/Error.h"

namespace trestle
{

EvaluationReport::EvaluationReport(const ClassSchema& schema)
  : total_(schema)
  , totalMetrics_(SegmentationMetrics::fromMatrix(total_))
{
}

void EvaluationReport::addCloud(std::string name, std::string truthSource,
  std::string predictionSource, const std::uint8_t* truth, std::size_t truthCount,
  const std::uint8_t* prediction, std::size_t predictionCount)
{
  if (truthCount != predictionCount)
    throw Error("'" + name + "': the truth has " + std::to_string(truthCount) +
      " points but the prediction has " + std::to_string(predictionCount) +
      "; both must be the same cloud in the same point order");
  ConfusionMatrix matrix(total_.schema());
  matrix.add(truth, prediction, truthCount);
  total_.merge(matrix);
  totalMetrics_ = SegmentationMetrics::fromMatrix(total_);
  SegmentationMetrics metrics = SegmentationMetrics::fromMatrix(matrix);
  clouds_.push_back({ std::move(name), std::move(truthSource), std::move(predictionSource),
    std::move(matrix), std::move(metrics) });
}

} // namespace trestle
