#include "core/model/detail/SegmentOps.h"


#include <limits>

namespace trestle::model
{

torch::Tensor segmentArgmax(const torch::Tensor& x, const std::vector<std::int64_t>& offsets)
{
  const std::int64_t segments = static_cast<std::int64_t>(offsets.size()) - 1;
  const std::int64_t rows = x.size(0), channels = x.size(1);
  const torch::Tensor values = x.detach().to(torch::kCPU, torch::kFloat32).contiguous();
  torch::Tensor index = torch::empty({ segments, channels }, torch::kInt64);
  const float* v = values.data_ptr<float>();
  std::int64_t* out = index.data_ptr<std::int64_t>();
  // LibTorch's own pool (OpenMP), not TBB: mixing the two makes OpenMP's idle workers spin
  // against TBB's on the same cores.
  at::parallel_for(0, segments, 256,
    [&](std::int64_t begin, std::int64_t end)
    {
      std::vector<float> best(static_cast<std::size_t>(channels));
      for (std::int64_t s = begin; s < end; ++s)
      {
        std::int64_t* idx = out + s * channels;
        std::fill(best.begin(), best.end(), -std::numeric_limits<float>::infinity());
        std::fill(idx, idx + channels, rows);
        for (std::int64_t r = offsets[s]; r < offsets[s + 1]; ++r)
        {
          const float* row = v + r * channels;
          for (std::int64_t c = 0; c < channels; ++c)
            if (row[c] > best[c] || idx[c] == rows)
            {
              best[c] = row[c];
              idx[c] = r;
            }
        }
      }
    });
  return index.to(x.device());
}

torch::Tensor segmentMax(const torch::Tensor& x, const std::vector<std::int64_t>& offsets)
{
  const torch::Tensor index = segmentArgmax(x, offsets);
  // A zero row at the end stands for the maximum of an empty segment.
  const torch::Tensor padded = torch::cat({ x, torch::zeros({ 1, x.size(1) }, x.options()) });
  return padded.gather(0, index);
}

torch::Tensor segmentSoftmax(const torch::Tensor& scores, const torch::Tensor& source,
  const std::vector<std::int64_t>& offsets)
{
  // The maximum is a constant for the gradient (softmax is shift invariant).
  torch::Tensor maxima;
  {
    torch::NoGradGuard noGrad;
    maxima = segmentMax(scores.detach(), offsets);
  }
  const torch::Tensor shifted = (scores - maxima.index_select(0, source)).exp();
  const torch::Tensor sums =
    torch::zeros({ static_cast<std::int64_t>(offsets.size()) - 1, scores.size(1) }, scores.options())
      .index_add(0, source, shifted);
  return shifted / sums.index_select(0, source);
}

} // namespace trestle::model
