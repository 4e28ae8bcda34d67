#pragma once
// Confidence that means what it says: temperature scaling (Guo et al. 2017) fitted on labelled
// held-out clouds. The network's level-1 logits are divided by one temperature T before the
// softmax; T minimises the negative log-likelihood of the held-out points' labels. The class
// each superpoint gets does not change, only how sure the model says it is, so "next most
// uncertain" and the confidence colour point at the mistakes.

#include "core/cloud/ClassSchema.h"
#include "core/eval/Reliability.h"

#include <vector>

namespace trestle
{

struct Partition;
struct SuperpointPrediction;

/// Per level-1 superpoint of labelled clouds: the predicted probabilities and the labelled raw
/// points of each class (schema order).
struct CalibrationData
{
  int classCount = 0;
  std::vector<float> probabilities; ///< superpoints * classCount
  std::vector<float> labelled; ///< superpoints * classCount
  std::size_t superpoints() const noexcept
  {
    return classCount ? probabilities.size() / static_cast<std::size_t>(classCount) : 0;
  }
};

/// Appends a prediction on a labelled partition. Throws Error when the partition has no labels
/// or the prediction is of another partition.
void addCalibrationData(const Partition& partition, const SuperpointPrediction& prediction,
  const ClassSchema& schema, CalibrationData& data);

/// The points' reliability when the probabilities are re-tempered by `temperature`.
Reliability reliabilityAt(const CalibrationData& data, double temperature, int bins = 15);
/// Mean negative log-likelihood per labelled point at `temperature`.
double negativeLogLikelihood(const CalibrationData& data, double temperature);

struct TemperatureFit
{
  double temperature = 1; ///< multiplies the temperature the probabilities were made with
  double eceBefore = 0, eceAfter = 0; ///< expected calibration error, 15 bins
  double nllBefore = 0, nllAfter = 0;
};

/// The temperature in [0.05, 20] of least negative log-likelihood (golden-section search on
/// log T). Throws Error when the data hold no labelled point.
TemperatureFit fitTemperature(const CalibrationData& data);

} // namespace trestle
