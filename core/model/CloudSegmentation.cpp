#include "core/model/CloudSegmentation.h"

#include "core/cloud/PointCloud.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

namespace trestle
{

PartitionParameters modelPartitionParameters(const SuperpointTransformer& model)
{
  return partitionParametersFromJson(model.partitionParametersJson());
}

std::string modelRecipeWarning(const SuperpointTransformer& model)
{
  const std::string differences =
    partitionRecipeDifferences(modelPartitionParameters(model), PartitionParameters{});
  if (differences.empty())
    return {};
  return "the model was trained on an older partition recipe and predicts on superpoints cut "
         "its own way (" + differences + "); retrain it to share the default partition";
}

CloudSegmentation segmentCloud(const PointCloud& cloud, const SuperpointTransformer& model,
  Progress* progress, int partitionThreads)
{
  if (cloud.empty())
    throw Error("the cloud holds no points");
  PartitionParameters parameters = modelPartitionParameters(model);
  parameters.threads = partitionThreads;
  ProgressSpan partitionPart(progress, 0.0, 0.8), predictPart(progress, 0.8, 1.0);
  if (progress)
    progress->setStage("Partitioning");
  CloudSegmentation out;
  out.partition = computePartition(cloud, parameters, &partitionPart);
  if (progress)
    progress->setStage("Predicting");
  out.prediction = model.predict(out.partition, &predictPart);
  return out;
}

void addPredictionColumns(PointCloud& cloud, const Partition& partition,
  const SuperpointPrediction& prediction)
{
  if (partition.voxels.pointToVoxel.size() != cloud.size())
    throw Error("the partition covers " + std::to_string(partition.voxels.pointToVoxel.size()) +
      " points but the cloud has " + std::to_string(cloud.size()) + "; it belongs to another cloud");
  cloud.ensurePrediction();
  if (cloud.findColumn("confidence"))
    cloud.takeColumn("confidence");
  float* confidence = cloud.addColumn("confidence", ScalarType::Float32).as<float>();
  applyPrediction(partition, prediction, cloud.prediction(), confidence);
}

} // namespace trestle
