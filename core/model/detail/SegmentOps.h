#pragma once
// Reductions over contiguous row segments (rows grouped by superpoint), written by hand because
// scatter_reduce's backward is slow over millions of rows (ARCHITECTURE.md). Internal to
// core/model: includes LibTorch.

#include <torch/torch.h>

#include <cstdint>
#include <vector>

namespace trestle::model
{

/// Per segment and channel, the row of the maximum (first one on ties); rows of x are grouped so
/// that segment s is rows [offsets[s], offsets[s+1]). Empty segments get index x.size(0).
torch::Tensor segmentArgmax(const torch::Tensor& x, const std::vector<std::int64_t>& offsets);

/// Max-pools rows into segments ([S, C]); differentiable (the gradient goes to the maximum's
/// row, as with max pooling). Empty segments are 0.
torch::Tensor segmentMax(const torch::Tensor& x, const std::vector<std::int64_t>& offsets);

/// Softmax of scores [E, H] over the edges of each source (edges sorted by source, offsets as
/// above, `source` the edge's source index as int64 [E]).
torch::Tensor segmentSoftmax(const torch::Tensor& scores, const torch::Tensor& source,
  const std::vector<std::int64_t>& offsets);

} // namespace trestle::model
