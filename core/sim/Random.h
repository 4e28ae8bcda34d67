#pragma once
// A seeded random source whose output is the same on every compiler and standard library:
// std::mt19937_64 is specified bit for bit, but std's distributions are not, so the uniform and
// Gaussian draws are written here. Scenes and clouds must be identical bytes for the same seed.

#include <cmath>
#include <cstdint>
#include <random>
#include <utility>

namespace trestle::sim
{

/// SplitMix64 finaliser: decorrelates seeds so that seed, seed+1 ... give independent streams.
inline std::uint64_t mixSeed(std::uint64_t x) noexcept
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Seed of the stream for item `index` of a parallel loop: each block draws from its own stream,
/// so results do not depend on how TBB splits the work.
inline std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t index) noexcept
{
  return mixSeed(seed ^ mixSeed(index + 0x632be59bd9b4e019ull));
}

/// Small, fast generator for per-point draws (xoshiro256+ quality is not needed; SplitMix64 is
/// statistically fine for sampling and 1 ns per draw).
class FastRandom
{
public:
  explicit FastRandom(std::uint64_t seed) noexcept : state_(seed) {}
  std::uint64_t next() noexcept
  {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  float uniformFloat() noexcept { return static_cast<float>(next() >> 40) * 0x1.0p-24f; }
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  /// Standard normal by Box-Muller (one of the pair is discarded: simpler, and deterministic).
  double normal() noexcept
  {
    const double u1 = 1.0 - uniform(); // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

private:
  std::uint64_t state_;
};

/// Scene-level random choices on std::mt19937_64 (bit-exact by the standard) with explicit
/// distributions.
class SceneRandom
{
public:
  explicit SceneRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Integer in [lo, hi], both included.
  int integer(int lo, int hi)
  {
    const auto span = static_cast<std::uint64_t>(hi - lo + 1);
    return lo + static_cast<int>(engine_() % span); // bias < 2^-50 for small spans
  }
  bool chance(double p) { return uniform() < p; }
  double normal()
  {
    const double u1 = 1.0 - uniform();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  std::uint64_t bits() { return engine_(); }

private:
  std::mt19937_64 engine_;
};

/// One of n choices for `seed`, stratified over consecutive seeds: seeds k*n ... k*n + n-1 take
/// every choice once, in an order shuffled per block (by `salt`). A dataset of consecutive seeds
/// then holds each choice within one of its share, where independent draws could miss one.
inline int stratifiedChoice(std::uint64_t seed, int n, std::uint64_t salt)
{
  const auto count = static_cast<std::uint64_t>(n);
  SceneRandom r(mixSeed((seed / count) ^ salt));
  int order[64];
  for (int i = 0; i < n; ++i)
    order[i] = i;
  for (int i = n - 1; i > 0; --i) // Fisher-Yates
    std::swap(order[i], order[r.integer(0, i)]);
  return order[seed % count];
}

} // namespace trestle::sim
