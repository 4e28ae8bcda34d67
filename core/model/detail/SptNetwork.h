#pragma once
// The Superpoint Transformer network (Fig. 5): point MLP, Trans_enc^1, Trans_enc^2, Trans_dec^1
// with adjacency features in queries, keys and values (Eq. 2–3), class heads at levels 1 and 2.
// Internal to core/model: includes LibTorch.

#include "core/model/ModelConfig.h"

#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace trestle::model
{

/// One level's superpoint graph as tensors: directed edges sorted by source, with self edges.
struct GraphTensors
{
  torch::Tensor source; ///< int64 [E]
  torch::Tensor target; ///< int64 [E]
  torch::Tensor features; ///< float [E, kEdgeInputCount]
  std::vector<std::int64_t> offsets; ///< per source, size count + 1
};

/// Everything of a scene the network reads above the point stage.
struct SceneTensors
{
  torch::Tensor level1Inputs; ///< [S1, kSuperpointInputCount]
  torch::Tensor level2Inputs; ///< [S2, kSuperpointInputCount]
  GraphTensors graph1;
  GraphTensors graph2;
  torch::Tensor level1Parent; ///< int64 [S1]
  torch::Tensor level1ByParent; ///< int64 [S1]
  std::vector<std::int64_t> level2Offsets;
};

/// Linear -> LayerNorm -> ReLU per layer.
class MlpImpl : public torch::nn::Module
{
public:
  explicit MlpImpl(const std::vector<std::int64_t>& widths);
  torch::Tensor forward(torch::Tensor x);
  const std::vector<torch::nn::Linear>& linears() const noexcept { return linears_; }
  const std::vector<torch::nn::LayerNorm>& norms() const noexcept { return norms_; }

private:
  std::vector<torch::nn::Linear> linears_;
  std::vector<torch::nn::LayerNorm> norms_;
};
TORCH_MODULE(Mlp);

/// Pre-norm transformer block over a superpoint graph (Eq. 3): q_p + a_pq, k_q + a_pq,
/// v_q + a_pq, per-head dot-product scores, softmax over N(p), residual; then a feed-forward.
class TransformerBlockImpl : public torch::nn::Module
{
public:
  TransformerBlockImpl(const ModelConfig& config);
  /// Without gradients (inference) the edges go through in chunks of about `edgeChunk` aligned
  /// to sources: per-edge temporaries are E x dim floats, a gigabyte on a 20 M-point cloud.
  torch::Tensor forward(torch::Tensor x, const GraphTensors& graph);
  void setEdgeChunk(std::int64_t edges) noexcept { edgeChunk_ = edges; }

private:
  /// Attention output of the sources [s0, s1) (their edges are contiguous).
  torch::Tensor attend(const torch::Tensor& q, const torch::Tensor& k, const torch::Tensor& v,
    const GraphTensors& graph, std::int64_t s0, std::int64_t s1);

  std::int64_t edgeChunk_ = 4096;
  int dim_;
  int heads_;
  torch::nn::LayerNorm norm1_{ nullptr }, norm2_{ nullptr };
  torch::nn::Linear query_{ nullptr }, key_{ nullptr }, value_{ nullptr }, out_{ nullptr };
  torch::nn::Linear adjacencyIn_{ nullptr }, adjacencyOut_{ nullptr };
  torch::nn::Linear feedIn_{ nullptr }, feedOut_{ nullptr };
};
TORCH_MODULE(TransformerBlock);

struct NetworkOutput
{
  torch::Tensor level1Logits; ///< [S1, K]
  torch::Tensor level2Logits; ///< [S2, K]
};

class SptNetworkImpl : public torch::nn::Module
{
public:
  SptNetworkImpl(const ModelConfig& config, int classCount);
  /// Point MLP on voxel rows [V, kVoxelInputCount] -> [V, pointDim].
  torch::Tensor pointStage(torch::Tensor voxelInputs);
  const Mlp& pointMlp() const noexcept { return pointMlp_; }
  /// Everything above the point stage; `pooled` = point features max-pooled per level-1 superpoint.
  NetworkOutput forward(torch::Tensor pooled, const SceneTensors& scene);

private:
  Mlp pointMlp_{ nullptr };
  Mlp level1In_{ nullptr }, level2In_{ nullptr }, decoderIn_{ nullptr };
  torch::nn::ModuleList level1Blocks_, level2Blocks_, decoderBlocks_;
  torch::nn::LayerNorm level1Norm_{ nullptr }, level2Norm_{ nullptr };
  torch::nn::Linear level1Head_{ nullptr }, level2Head_{ nullptr };
};
TORCH_MODULE(SptNetwork);

} // namespace trestle::model
