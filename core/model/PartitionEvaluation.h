#pragma once
// The confusion matrix of a prediction on a labelled partition, from the voxels' raw-point label
// histograms: exactly the per-point matrix (every raw point takes its level-1 superpoint's class)
// without reading the cloud again. Used for validation during training.

#include "core/eval/ConfusionMatrix.h"

namespace trestle
{

struct Partition;
struct SuperpointPrediction;

/// Throws Error when the partition has no labels or the prediction is for another partition.
ConfusionMatrix evaluateOnPartition(const Partition& partition,
  const SuperpointPrediction& prediction, const ClassSchema& schema);

} // namespace trestle
