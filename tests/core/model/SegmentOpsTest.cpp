#include "core/model/detail/SegmentOps.h"

#include <gtest/gtest.h>

namespace trestle::model
{
namespace
{

TEST(SegmentOps, SegmentMaxEqualsPerSegmentMaximumAndRoutesTheGradient)
{
  torch::manual_seed(1);
  const torch::Tensor x = torch::randn({ 9, 3 }).requires_grad_(true);
  const std::vector<std::int64_t> offsets{ 0, 4, 4, 9 }; // the middle segment is empty
  const torch::Tensor y = segmentMax(x, offsets);
  ASSERT_EQ(y.size(0), 3);
  EXPECT_TRUE(torch::equal(y[0], std::get<0>(x.slice(0, 0, 4).max(0))));
  EXPECT_TRUE(torch::equal(y[1], torch::zeros({ 3 })));
  EXPECT_TRUE(torch::equal(y[2], std::get<0>(x.slice(0, 4, 9).max(0))));
  y.sum().backward();
  // Each channel of each non-empty segment sends exactly one unit of gradient to its arg max.
  EXPECT_DOUBLE_EQ(x.grad().sum().item<double>(), 6.0);
  const torch::Tensor arg = std::get<1>(x.slice(0, 4, 9).max(0)) + 4;
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(x.grad()[arg[c].item<std::int64_t>()][c].item<float>(), 1.0f);
}

TEST(SegmentOps, SegmentSoftmaxSumsToOnePerSource)
{
  torch::manual_seed(2);
  const torch::Tensor scores = torch::randn({ 7, 2 }) * 30; // large: needs the max shift
  const torch::Tensor source = torch::tensor({ 0, 0, 0, 1, 2, 2, 2 }, torch::kInt64);
  const torch::Tensor w = segmentSoftmax(scores, source, { 0, 3, 4, 7 });
  EXPECT_FALSE(w.isnan().any().item<bool>());
  const torch::Tensor sums = torch::zeros({ 3, 2 }).index_add(0, source, w);
  EXPECT_TRUE(torch::allclose(sums, torch::ones({ 3, 2 })));
  const torch::Tensor ref = torch::softmax(scores.slice(0, 0, 3), 0);
  EXPECT_TRUE(torch::allclose(w.slice(0, 0, 3), ref));
}

} // namespace
} // namespace trestle::model
