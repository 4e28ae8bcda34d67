#include "core/partition/BinaryGraphCut.h"
#include "core/partition/CutPursuit.h"

#include <gtest/gtest.h>

#include <random>

using namespace trestle;

namespace
{

/// A path graph 0 - 1 - ... - n-1 with unit edge weights.
AdjacencyGraph pathGraph(std::uint32_t n)
{
  AdjacencyGraph g;
  g.vertexCount = n;
  g.offsets.assign(n + 1, 0);
  for (std::uint32_t v = 0; v + 1 < n; ++v)
  {
    g.targets.push_back(v + 1);
    g.weights.push_back(1.f);
    g.offsets[v + 1] = g.targets.size();
  }
  g.offsets[n] = g.targets.size();
  return g;
}

/// A w x h grid graph, 4-connected.
AdjacencyGraph gridGraph(std::uint32_t w, std::uint32_t h)
{
  AdjacencyGraph g;
  g.vertexCount = w * h;
  g.offsets.assign(w * h + 1, 0);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x)
    {
      const std::uint32_t v = y * w + x;
      if (x + 1 < w)
      {
        g.targets.push_back(v + 1);
        g.weights.push_back(1.f);
      }
      if (y + 1 < h)
      {
        g.targets.push_back(v + w);
        g.weights.push_back(1.f);
      }
      g.offsets[v + 1] = g.targets.size();
    }
  return g;
}

} // namespace

TEST(BinaryGraphCut, PairCostDecidesBetweenUnaryPreferences)
{
  BinaryGraphCut cut;
  std::vector<std::uint8_t> label;
  cut.reset(2);
  cut.addUnary(0, 1.0); // node 0 prefers label 0
  cut.addUnary(1, -1.0); // node 1 prefers label 1
  cut.addPair(0, 1, 0.5);
  cut.solve(label);
  EXPECT_EQ(label, (std::vector<std::uint8_t>{ 0, 1 }));
  cut.reset(3);
  cut.addUnary(0, 1.0);
  cut.addUnary(1, -0.4);
  cut.addUnary(2, 1.0);
  cut.addPair(0, 1, 0.5);
  cut.addPair(1, 2, 0.5);
  cut.solve(label);
  EXPECT_EQ(label, (std::vector<std::uint8_t>{ 0, 0, 0 })); // cutting both pairs costs 1 > 0.4
}

TEST(CutPursuit, FindsTheStepsOfAPiecewiseConstantSignal)
{
  const std::uint32_t n = 3000;
  AdjacencyGraph g = pathGraph(n);
  std::vector<float> values(n);
  std::mt19937 rng(4);
  std::normal_distribution<float> noise(0, 0.05f);
  for (std::uint32_t v = 0; v < n; ++v)
    values[v] = (v < 1000 ? 0.f : v < 2200 ? 1.f : -0.5f) + noise(rng);
  CutPursuitProblem p{ n, 1, values.data(), nullptr, &g };
  CutPursuitParameters params;
  params.lambda = 1.0;
  params.initialBlockSize = 0;
  const CutPursuitResult r = solveCutPursuit(p, params);
  ASSERT_EQ(r.componentCount, 3u);
  EXPECT_EQ(r.component[0], r.component[999]);
  EXPECT_NE(r.component[999], r.component[1000]);
  EXPECT_EQ(r.component[1000], r.component[2199]);
  EXPECT_NE(r.component[2199], r.component[2200]);
  EXPECT_NEAR(r.energy, cutPursuitEnergy(p, r.component.data(), r.componentCount, 1.0), 1e-6 * r.energy);
}

TEST(CutPursuit, EnergyNeverIncreasesAcrossIterations)
{
  // A noisy 2-D image of rectangles, vector valued, cut in small pieces so several parallel
  // graph cuts and merges happen per iteration.
  const std::uint32_t w = 120, h = 90, n = w * h;
  AdjacencyGraph g = gridGraph(w, h);
  std::vector<float> values(3 * n);
  std::mt19937 rng(9);
  std::normal_distribution<float> noise(0, 0.3f);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x)
    {
      const std::uint32_t v = y * w + x;
      const int region = (x / 30) + 4 * (y / 45);
      for (int k = 0; k < 3; ++k)
        values[3 * v + k] = float((region * (k + 3)) % 5) + noise(rng);
    }
  for (std::uint32_t block : { 0u, 500u })
  {
    CutPursuitProblem p{ n, 3, values.data(), nullptr, &g };
    CutPursuitParameters params;
    params.lambda = 0.5;
    params.pieceSize = 700;
    params.initialBlockSize = block;
    const CutPursuitResult r = solveCutPursuit(p, params);
    ASSERT_GE(r.energyHistory.size(), 3u);
    for (std::size_t i = 1; i < r.energyHistory.size(); ++i)
      EXPECT_LE(r.energyHistory[i], r.energyHistory[i - 1] * (1 + 1e-12)) << "iteration " << i;
    EXPECT_LT(r.energyHistory.back(), r.energyHistory.front());
    EXPECT_NEAR(r.energy, cutPursuitEnergy(p, r.component.data(), r.componentCount, 0.5), 1e-6 * r.energy);
    EXPECT_GE(r.componentCount, 8u);
  }
}

TEST(CutPursuit, MergesComponentsBelowTheMinimumSize)
{
  const std::uint32_t n = 400;
  AdjacencyGraph g = pathGraph(n);
  std::vector<float> values(n, 0.f);
  for (std::uint32_t v = 200; v < 203; ++v)
    values[v] = 50.f; // a 3-vertex spike
  CutPursuitProblem p{ n, 1, values.data(), nullptr, &g };
  CutPursuitParameters params;
  params.lambda = 0.1;
  CutPursuitResult r = solveCutPursuit(p, params);
  ASSERT_GE(r.componentCount, 2u);
  ASSERT_EQ(r.componentCount, 3u); // left, spike, right: components are connected
  mergeSmallComponents(p, params.lambda, 10, r);
  ASSERT_EQ(r.componentCount, 2u);
  EXPECT_TRUE(r.component[201] == r.component[199] || r.component[201] == r.component[203]);
  EXPECT_NEAR(r.energy, cutPursuitEnergy(p, r.component.data(), 2, 0.1), 1e-9 * r.energy);
}

TEST(CutPursuit, ReducedGraphSumsWeightsBetweenComponents)
{
  AdjacencyGraph g = gridGraph(4, 2);
  const std::uint32_t comp[8] = { 0, 0, 1, 1, 0, 0, 1, 1 };
  const AdjacencyGraph r = reduceGraph(g, comp, 2);
  ASSERT_EQ(r.edgeCount(), 1u);
  EXPECT_EQ(r.targets[0], 1u);
  EXPECT_FLOAT_EQ(r.weights[0], 2.f);
}
