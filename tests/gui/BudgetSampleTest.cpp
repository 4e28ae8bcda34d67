#include "widgets/BudgetSample.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace trestle::widgets
{
namespace
{

TEST(BudgetSample, SmallCloudIsDrawnWhole)
{
  const auto sample = sampleForBudget(1000, 5000);
  ASSERT_EQ(sample.size(), 1000u);
  for (std::uint32_t i = 0; i < 1000; ++i)
    EXPECT_EQ(sample[i], i);
}

TEST(BudgetSample, HoldsBudgetDistinctSortedIndicesOnePerWindow)
{
  const std::size_t n = 1'000'003;
  const std::size_t budget = 70'001;
  const auto sample = sampleForBudget(n, budget);
  ASSERT_EQ(sample.size(), budget);
  EXPECT_TRUE(std::is_sorted(sample.begin(), sample.end()));
  EXPECT_EQ(std::adjacent_find(sample.begin(), sample.end()), sample.end()) << "no duplicates";
  for (std::size_t k = 0; k < budget; ++k)
  {
    ASSERT_GE(sample[k], k * n / budget);
    ASSERT_LT(sample[k], (k + 1) * n / budget);
  }
}

TEST(BudgetSample, IsRandomWithinWindowsAndRepeatable)
{
  const auto a = sampleForBudget(100'000, 1000, 1);
  const auto b = sampleForBudget(100'000, 1000, 1);
  const auto c = sampleForBudget(100'000, 1000, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  // Not always the first point of each window (a plain stride would alias with scan lines).
  std::size_t atWindowStart = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    atWindowStart += a[k] == k * 100;
  EXPECT_LT(atWindowStart, 50u);
}

} // namespace
} // namespace trestle::widgets
