#include "core/model/PartitionEvaluation.h"

#include "core/model/SuperpointTransformer.h"
#include "core/partition/Partition.h"
#include "core/util/Error.h"

namespace trestle
{

ConfusionMatrix evaluateOnPartition(const Partition& partition,
  const SuperpointPrediction& prediction, const ClassSchema& schema)
{
  const VoxelSet& voxels = partition.voxels;
  if (voxels.labelHistogram.empty())
    throw Error("cannot evaluate: the partition has no labels");
  if (partition.levels.empty() || prediction.classId.size() != partition.levels[0].count)
    throw Error("cannot evaluate: the prediction belongs to another partition");
  const std::size_t stride = static_cast<std::size_t>(voxels.classCount) + 1;
  // Histogram bin b is class id b; the last bin holds unlabelled / unknown points.
  ConfusionMatrix matrix(schema);
  const auto& parent = partition.levels[0].parent;
  for (std::uint32_t v = 0; v < voxels.count; ++v)
  {
    const std::uint8_t predicted = prediction.classId[parent[v]];
    const std::uint32_t* h = &voxels.labelHistogram[v * stride];
    for (std::size_t b = 0; b + 1 < stride; ++b)
      if (h[b])
        matrix.addCount(static_cast<std::uint8_t>(b), predicted, h[b]);
    if (h[stride - 1])
      matrix.addCount(255, predicted, h[stride - 1]);
  }
  return matrix;
}

} // namespace trestle
