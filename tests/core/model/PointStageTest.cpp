// The inference point stage (hand-fused, chunked, core/model/SuperpointTransformer.cpp) must
// compute what the training path computes with the LibTorch modules.

#include "SyntheticPartition.h"

#include "core/model/detail/ModelImpl.h"
#include "core/model/detail/SegmentOps.h"

#include <gtest/gtest.h>

namespace trestle
{
namespace
{

TEST(PointStage, ChunkedInferenceEqualsTheModulesUpToRounding)
{
  const test::SyntheticScene scene = test::makeToyBridge(9, 0.2); // > one 16 k chunk of voxels
  ASSERT_GT(scene.partition.voxels.count, 16384u);
  SuperpointTransformer model(ClassSchema::bridge4(), ModelConfig{}, 21);
  auto& network = *model.impl().network;
  const SceneFeatures features = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const torch::Tensor fused =
    model::pooledPointFeatures(network, scene.partition, features, features.voxelOrder.data(),
      features.voxelOrder.size(), torch::kCPU, nullptr);
  std::vector<float> rows(features.voxelOrder.size() * kVoxelInputCount);
  assembleVoxelInputs(scene.partition, features, features.voxelOrder.data(),
    features.voxelOrder.size(), rows.data());
  torch::NoGradGuard noGrad;
  const torch::Tensor inputs = torch::from_blob(rows.data(),
    { static_cast<std::int64_t>(features.voxelOrder.size()), kVoxelInputCount });
  const torch::Tensor reference =
    model::segmentMax(network.pointStage(inputs), features.voxelOffsets);
  ASSERT_EQ(fused.sizes(), reference.sizes());
  EXPECT_TRUE(torch::allclose(fused, reference, 1e-4, 1e-5))
    << (fused - reference).abs().max().item<float>();
  EXPECT_GT(reference.abs().sum().item<float>(), 0.0f);
}

} // namespace
} // namespace trestle

namespace trestle
{
namespace
{

TEST(TransformerBlock, EdgeChunkedInferenceEqualsTheWholeGraph)
{
  const test::SyntheticScene scene = test::makeToyBridge(4);
  const SceneFeatures features = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const model::SceneTensors tensors = model::toTensors(features, torch::kCPU);
  torch::manual_seed(8);
  ModelConfig config;
  model::TransformerBlock block(config);
  const torch::Tensor x = torch::randn({ static_cast<std::int64_t>(features.level1.count), 64 });
  torch::NoGradGuard noGrad;
  const torch::Tensor whole = block->forward(x, tensors.graph1);
  block->setEdgeChunk(50); // many chunks, each a run of whole neighbourhoods
  const torch::Tensor chunked = block->forward(x, tensors.graph1);
  ASSERT_GT(tensors.graph1.offsets.back(), 500);
  EXPECT_TRUE(torch::allclose(whole, chunked, 1e-5, 1e-6))
    << (whole - chunked).abs().max().item<float>();
}

} // namespace
} // namespace trestle
