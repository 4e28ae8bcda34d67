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

torch::Tensor TransformerBlockImpl::attend(const torch::Tensor& q, const torch::Tensor& k,
  const torch::Tensor& v, const GraphTensors& graph, std::int64_t s0, std::int64_t s1)
{
  const std::int64_t e0 = graph.offsets[s0], e1 = graph.offsets[s1];
  const std::int64_t edges = e1 - e0;
  const std::int64_t perHead = dim_ / heads_;
  const bool whole = s0 == 0 && s1 == static_cast<std::int64_t>(graph.offsets.size()) - 1;
  const torch::Tensor source = whole ? graph.source : graph.source.slice(0, e0, e1) - s0;
  const torch::Tensor target = whole ? graph.target : graph.target.slice(0, e0, e1);
  const torch::Tensor features = whole ? graph.features : graph.features.slice(0, e0, e1);
  std::vector<std::int64_t> offsets;
  if (!whole)
  {
    offsets.assign(graph.offsets.begin() + s0, graph.offsets.begin() + s1 + 1);
    for (std::int64_t& o : offsets)
      o -= e0;
  }
  // MLP_adj: one relational vector per edge for each of query, key and value (Eq. 3).
  const auto relation = adjacencyOut_(torch::relu(adjacencyIn_(features))).chunk(3, 1);
  const torch::Tensor qe = q.slice(0, s0, s1).index_select(0, source) + relation[0];
  const torch::Tensor ke = k.index_select(0, target) + relation[1];
  const torch::Tensor ve = v.index_select(0, target) + relation[2];
  // Eq. 2: Hadamard product summed per head, softmax over the neighbourhood of each source.
  const torch::Tensor scores =
    (qe * ke).view({ edges, heads_, perHead }).sum(2) / std::sqrt(static_cast<double>(perHead));
  const torch::Tensor weights =
    segmentSoftmax(scores, source, whole ? graph.offsets : offsets);
  const torch::Tensor messages =
    (weights.unsqueeze(2) * ve.view({ edges, heads_, perHead })).view({ edges, dim_ });
  return torch::zeros({ s1 - s0, dim_ }, q.options()).index_add(0, source, messages);
}

torch::Tensor TransformerBlockImpl::forward(torch::Tensor x, const GraphTensors& graph)
{
  const torch::Tensor h = norm1_(x);
  const torch::Tensor q = query_(h), k = key_(h), v = value_(h);
  const std::int64_t sources = x.size(0);
  torch::Tensor attended;
  if (torch::GradMode::is_enabled() || graph.offsets.back() <= edgeChunk_)
    attended = attend(q, k, v, graph, 0, sources);
  else
  {
    std::vector<torch::Tensor> parts;
    for (std::int64_t s0 = 0; s0 < sources;)
    {
      std::int64_t s1 = s0 + 1;
      while (s1 < sources && graph.offsets[s1 + 1] - graph.offsets[s0] <= edgeChunk_)
        ++s1;
      parts.push_back(attend(q, k, v, graph, s0, s1));
      s0 = s1;
    }
    attended = torch::cat(parts);
  }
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
