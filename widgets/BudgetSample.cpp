#include "widgets/BudgetSample.h"

#include "core/util/Parallel.h"

namespace trestle::widgets
{
namespace
{
/// SplitMix64: a counter-based generator, so each window's draw depends only on (seed, window)
/// and the sample is the same however the parallel loop is split.
inline std::uint64_t splitMix64(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
} // namespace

std::vector<std::uint32_t> sampleForBudget(std::size_t n, std::size_t budget, std::uint64_t seed)
{
  if (budget >= n)
  {
    std::vector<std::uint32_t> all(n);
    for (std::size_t i = 0; i < n; ++i)
      all[i] = static_cast<std::uint32_t>(i);
    return all;
  }
  std::vector<std::uint32_t> sample(budget);
  // Window k is [k n / budget, (k + 1) n / budget): non-empty because budget < n.
  parallelForBlocks(budget, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
    {
      const std::size_t first = k * n / budget;
      const std::size_t last = (k + 1) * n / budget;
      sample[k] = static_cast<std::uint32_t>(first + splitMix64(seed + k) % (last - first));
    }
  });
  return sample;
}

} // namespace trestle::widgets
