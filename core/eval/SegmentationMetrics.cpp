#include "core/eval/SegmentationMetrics.h"

namespace trestle
{
namespace
{

std::optional<double> ratio(std::uint64_t numerator, std::uint64_t denominator)
{
  if (denominator == 0)
    return std::nullopt;
  return static_cast<double>(numerator) / static_cast<double>(denominator);
}

} // namespace

SegmentationMetrics SegmentationMetrics::fromMatrix(const ConfusionMatrix& matrix)
{
  SegmentationMetrics m;
  const std::size_t k = matrix.classCount();
  std::uint64_t correct = 0;
  double iouSum = 0;
  for (std::size_t c = 0; c < k; ++c)
  {
    const ClassInfo& info = matrix.schema().classes()[c];
    ClassMetrics cm;
    cm.id = info.id;
    cm.name = info.name;
    cm.truePositives = matrix.count(c, c);
    for (std::size_t o = 0; o < k; ++o)
    {
      cm.truthPoints += matrix.count(c, o);
      cm.predictedPoints += matrix.count(o, c);
    }
    cm.truthPoints += matrix.invalidPredictions(c);
    cm.falseNegatives = cm.truthPoints - cm.truePositives;
    cm.falsePositives = cm.predictedPoints - cm.truePositives;
    cm.iou = ratio(cm.truePositives, cm.truePositives + cm.falsePositives + cm.falseNegatives);
    cm.precision = ratio(cm.truePositives, cm.predictedPoints);
    cm.recall = ratio(cm.truePositives, cm.truthPoints);
    if (cm.iou)
    {
      iouSum += *cm.iou;
      ++m.classesInMean;
    }
    correct += cm.truePositives;
    m.invalidPredictions += matrix.invalidPredictions(c);
    m.classes.push_back(std::move(cm));
  }
  if (m.classesInMean)
    m.meanIou = iouSum / static_cast<double>(m.classesInMean);
  m.evaluatedPoints = matrix.evaluatedPoints();
  m.ignoredPoints = matrix.ignoredPoints();
  m.overallAccuracy = ratio(correct, m.evaluatedPoints);
  return m;
}

} // namespace trestle
