#pragma once
// Segmenting one cloud with a model, as `trestle-cli infer` and `trestle-cli batch` both do:
// partition it with the recipe the model was trained with, run the network, spread the level-1
// classes and confidences onto the raw points.

#include "core/model/SuperpointTransformer.h"
#include "core/partition/Partition.h"

#include <string>

namespace trestle
{

class PointCloud;
class Progress;

/// The partition parameters stored in the model (the recipe its training partitions used).
PartitionParameters modelPartitionParameters(const SuperpointTransformer& model);

/// Empty when the model was trained on the default partition recipe (the one the brush and the
/// GUI use); otherwise a sentence saying that it predicts on its own, older recipe and how.
std::string modelRecipeWarning(const SuperpointTransformer& model);

struct CloudSegmentation
{
  Partition partition;
  SuperpointPrediction prediction; ///< per level-1 superpoint
};

/// Partitions `cloud` with modelPartitionParameters(model) (threads: `partitionThreads`, 0 = all
/// cores) and predicts. Throws Error / Cancelled.
CloudSegmentation segmentCloud(const PointCloud& cloud, const SuperpointTransformer& model,
  Progress* progress = nullptr, int partitionThreads = 0);

/// Gives `cloud` a prediction column and a float `confidence` column (replacing earlier ones)
/// from a prediction of `partition`. Throws Error when the partition is of another cloud.
void addPredictionColumns(PointCloud& cloud, const Partition& partition,
  const SuperpointPrediction& prediction);

} // namespace trestle
