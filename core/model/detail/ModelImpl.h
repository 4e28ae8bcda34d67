#pragma once
// What a SuperpointTransformer holds, and the scene-to-tensor conversion shared by prediction
// and training. Internal to core/model: includes LibTorch.

#include "core/model/SceneFeatures.h"
#include "core/model/SuperpointTransformer.h"
#include "core/model/detail/SptNetwork.h"

namespace trestle
{

struct SuperpointTransformer::Impl
{
  ClassSchema schema;
  ModelConfig config;
  model::SptNetwork network{ nullptr };
  torch::Device device{ torch::kCPU };
  std::string partitionParameters = "{}";
  std::string trainingManifest = "{}";
  std::string validationMetrics = "{}";
};

namespace model
{

/// CPU unless LibTorch was built with CUDA and a device is present.
torch::Device preferredDevice();
/// Sets LibTorch's intra-op threads to the cores present (its default here is 1), once.
void useAllCores();

/// Uploads the level-1/2 inputs and graphs of an assembled scene.
SceneTensors toTensors(const SceneFeatures& scene, torch::Device device);

/// The point stage over the voxels `voxelIds` (grouped by superpoint or not), streamed in chunks
/// (no gradient), max-pooled per level-1 superpoint: [S1, pointDim].
torch::Tensor pooledPointFeatures(SptNetworkImpl& network, const Partition& partition,
  const SceneFeatures& scene, const std::uint32_t* voxelIds, std::size_t voxelCount,
  torch::Device device, Progress* progress);

} // namespace model
} // namespace trestle
