#include "core/model/detail/SptNetwork.h"

#include "core/model/detail/SegmentOps.h"

#include <cmath>

namespace trestle::model
{

MlpImpl::MlpImpl(const std::vector<std::int64_t>& widths)
{
  for (std::size_t i = 0; i + 1 < widths.size(); ++i)
  {
    linears_.push_back(
      register_module("linear" + std::to_string(i), torch::nn::Linear(widths[i], widths[i + 1])));
    norms_.push_back(register_module("norm" + std::to_string(i),
      torch::nn::LayerNorm(torch::nn::LayerNormOptions({ widths[i + 1] }))));
  }
}

torch::Tensor MlpImpl::forward(torch::Tensor x)
{
  for (std::size_t i = 0; i < linears_.size(); ++i)
    x = torch::relu(norms_[i](linears_[i](x)));
  return x;
}

TransformerBlockImpl::TransformerBlockImpl(const ModelConfig& config)
  : dim_(config.dim)
  , heads_(config.heads)
{
  const std::int64_t d = config.dim;
  norm1_ = register_module("norm1", torch::nn::LayerNorm(torch::nn::LayerNormOptions({ d })));
  norm2_ = register_module("norm2", torch::nn::LayerNorm(torch::nn::LayerNormOptions({ d })));
  query_ = register_module("query", torch::nn::Linear(d, d));
  key_ = register_module("key", torch::nn::Linear(d, d));
  value_ = register_module("value", torch::nn::Linear(d, d));
  out_ = register_module("out", torch::nn::Linear(d, d));
  adjacencyIn_ =
    register_module("adjacency_in", torch::nn::Linear(kEdgeInputCount, config.adjacencyHidden));
  adjacencyOut_ =
    register_module("adjacency_out", torch::nn::Linear(config.adjacencyHidden, 3 * d));
  feedIn_ = register_module("feed_in", torch::nn::Linear(d, d * config.feedForwardMultiplier));
  feedOut_ = register_module("feed_out", torch::nn::Linear(d * config.feedForwardMultiplier, d));
}

torch::Tensor TransformerBlockImpl::forward(torch::Tensor x, const GraphTensors& graph)
{
  const std::int64_t edges = graph.source.size(0);
  const std::int64_t perHead = dim_ / heads_;
  const torch::Tensor h = norm1_(x);
  // MLP_adj: one relational vector per edge for each of query, key and value (Eq. 3).
  const auto relation = adjacencyOut_(torch::relu(adjacencyIn_(graph.features))).chunk(3, 1);
  const torch::Tensor q = query_(h).index_select(0, graph.source) + relation[0];
  const torch::Tensor k = key_(h).index_select(0, graph.target) + relation[1];
  const torch::Tensor v = value_(h).index_select(0, graph.target) + relation[2];
  // Eq. 2: Hadamard product summed per head, softmax over the neighbourhood of each source.
  const torch::Tensor scores =
    (q * k).view({ edges, heads_, perHead }).sum(2) / std::sqrt(static_cast<double>(perHead));
  const torch::Tensor weights = segmentSoftmax(scores, graph.source, graph.offsets);
  const torch::Tensor messages =
    (weights.unsqueeze(2) * v.view({ edges, heads_, perHead })).view({ edges, dim_ });
  const torch::Tensor attended =
    torch::zeros({ x.size(0), dim_ }, x.options()).index_add(0, graph.source, messages);
  x = x + out_(attended);
  return x + feedOut_(torch::relu(feedIn_(norm2_(x))));
}

SptNetworkImpl::SptNetworkImpl(const ModelConfig& config, int classCount)
{
  const std::int64_t d = config.dim;
  pointMlp_ = register_module(
    "point_mlp", Mlp(std::vector<std::int64_t>{ kVoxelInputCount, config.pointHidden, config.pointDim }));
  level1In_ = register_module(
    "level1_in", Mlp(std::vector<std::int64_t>{ config.pointDim + kSuperpointInputCount, d }));
  level2In_ =
    register_module("level2_in", Mlp(std::vector<std::int64_t>{ d + kSuperpointInputCount, d }));
  decoderIn_ = register_module("decoder_in", Mlp(std::vector<std::int64_t>{ 2 * d, d }));
  level1Blocks_ = register_module("level1_blocks", torch::nn::ModuleList());
  level2Blocks_ = register_module("level2_blocks", torch::nn::ModuleList());
  decoderBlocks_ = register_module("decoder_blocks", torch::nn::ModuleList());
  for (int i = 0; i < config.level1Blocks; ++i)
    level1Blocks_->push_back(TransformerBlock(config));
  for (int i = 0; i < config.level2Blocks; ++i)
    level2Blocks_->push_back(TransformerBlock(config));
  for (int i = 0; i < config.decoderBlocks; ++i)
    decoderBlocks_->push_back(TransformerBlock(config));
  level1Norm_ = register_module("level1_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({ d })));
  level2Norm_ = register_module("level2_norm", torch::nn::LayerNorm(torch::nn::LayerNormOptions({ d })));
  level1Head_ = register_module("level1_head", torch::nn::Linear(d, classCount));
  level2Head_ = register_module("level2_head", torch::nn::Linear(d, classCount));
}

torch::Tensor SptNetworkImpl::pointStage(torch::Tensor voxelInputs)
{
  return pointMlp_(voxelInputs);
}

NetworkOutput SptNetworkImpl::forward(torch::Tensor pooled, const SceneTensors& scene)
{
  torch::Tensor h1 = level1In_(torch::cat({ pooled, scene.level1Inputs }, 1));
  for (const auto& block : *level1Blocks_)
    h1 = block->as<TransformerBlockImpl>()->forward(h1, scene.graph1);
  const torch::Tensor pooled2 =
    segmentMax(h1.index_select(0, scene.level1ByParent), scene.level2Offsets);
  torch::Tensor h2 = level2In_(torch::cat({ pooled2, scene.level2Inputs }, 1));
  for (const auto& block : *level2Blocks_)
    h2 = block->as<TransformerBlockImpl>()->forward(h2, scene.graph2);
  NetworkOutput out;
  out.level2Logits = level2Head_(level2Norm_(h2));
  torch::Tensor d = decoderIn_(torch::cat({ h1, h2.index_select(0, scene.level1Parent) }, 1));
  for (const auto& block : *decoderBlocks_)
    d = block->as<TransformerBlockImpl>()->forward(d, scene.graph1);
  out.level1Logits = level1Head_(level1Norm_(d));
  return out;
}

} // namespace trestle::model
