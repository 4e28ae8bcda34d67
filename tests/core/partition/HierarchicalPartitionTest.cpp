#include "SyntheticScenes.h"

#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionQuality.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

using namespace trestle;

namespace
{

PartitionParameters testParameters()
{
  PartitionParameters p;
  p.voxelSize = 0.1;
  return p;
}

PointCloud cloudOf(const std::vector<std::array<float, 3>>& points)
{
  PointCloud c;
  c.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < 3; ++a)
      c.xyz()[3 * i + a] = points[i][a];
  return c;
}

void expectConsistentHierarchy(const Partition& p)
{
  std::uint32_t below = p.voxels.count;
  for (const PartitionLevel& l : p.levels)
  {
    ASSERT_EQ(l.parent.size(), below);
    ASSERT_GE(l.count, 1u);
    ASSERT_LE(l.count, below);
    std::vector<int> used(l.count, 0);
    for (std::uint32_t s : l.parent)
    {
      ASSERT_LT(s, l.count);
      used[s] = 1;
    }
    for (int u : used)
      ASSERT_EQ(u, 1) << "empty superpoint";
    for (std::size_t e = 0; e < l.graph.edgeCount(); ++e)
      ASSERT_LT(l.graph.source[e], l.graph.target[e]);
    ASSERT_EQ(l.graph.edgeFeatures.size(), l.graph.edgeCount() * kEdgeFeatureCount);
    std::uint64_t points = 0;
    for (std::uint32_t c : l.pointCount)
      points += c;
    ASSERT_EQ(points, p.cloudPointCount);
    below = l.count;
  }
}

/// Cancels on the n-th progress check.
class CancelAfter final : public Progress
{
public:
  explicit CancelAfter(int n)
    : left_(n)
  {
  }
  bool isCancelRequested() const override { return --left_ < 0; }

private:
  mutable std::atomic<int> left_;
};

} // namespace

TEST(HierarchicalPartition, NoLevelOneSuperpointSpansTwoPieces)
{
  const PointCloud cloud = scenes::piecesScene();
  const PartitionParameters params = testParameters();
  const Partition p = computePartition(cloud, params);
  expectConsistentHierarchy(p);
  // Where two pieces touch, a voxel's PCA neighbourhood (25 voxels, ~0.3 m here) holds both,
  // so its features are a blend and it may go either way. Every voxel outside that band must
  // share its superpoint only with voxels of its own piece (or of the band).
  const int bins = p.voxels.classCount + 1;
  const std::uint32_t n = p.voxels.count;
  std::vector<int> pieceOfVoxel(n, -1);
  for (std::uint32_t v = 0; v < n; ++v)
    for (int c = 0; c < bins; ++c)
      if (p.voxels.labelHistogram[std::size_t(v) * bins + c])
        pieceOfVoxel[v] = pieceOfVoxel[v] == -1 ? c : -2; // -2: mixed voxel
  const double band = 0.3;
  std::map<std::array<int, 3>, std::vector<std::uint32_t>> grid;
  auto cellOf = [&](std::uint32_t v)
  {
    return std::array<int, 3>{ int(std::floor(p.voxels.xyz[3 * v] / band)),
      int(std::floor(p.voxels.xyz[3 * v + 1] / band)), int(std::floor(p.voxels.xyz[3 * v + 2] / band)) };
  };
  for (std::uint32_t v = 0; v < n; ++v)
    grid[cellOf(v)].push_back(v);
  std::size_t interior = 0;
  std::vector<int> owner(p.levels[0].count, -1);
  for (std::uint32_t v = 0; v < n; ++v)
  {
    if (pieceOfVoxel[v] < 0)
      continue;
    bool nearOther = false;
    const auto c = cellOf(v);
    for (int dx = -1; dx <= 1 && !nearOther; ++dx)
      for (int dy = -1; dy <= 1 && !nearOther; ++dy)
        for (int dz = -1; dz <= 1 && !nearOther; ++dz)
        {
          auto it = grid.find({ c[0] + dx, c[1] + dy, c[2] + dz });
          if (it == grid.end())
            continue;
          for (std::uint32_t u : it->second)
          {
            if (pieceOfVoxel[u] == pieceOfVoxel[v])
              continue;
            double d2 = 0;
            for (int a = 0; a < 3; ++a)
              d2 += std::pow(double(p.voxels.xyz[3 * u + a]) - p.voxels.xyz[3 * v + a], 2);
            if (d2 < band * band)
            {
              nearOther = true;
              break;
            }
          }
        }
    if (nearOther)
      continue;
    ++interior;
    int& o = owner[p.levels[0].parent[v]];
    if (o < 0)
      o = pieceOfVoxel[v];
    ASSERT_EQ(o, pieceOfVoxel[v]) << "level-1 superpoint " << p.levels[0].parent[v]
                                  << " spans two pieces";
  }
  EXPECT_GT(interior, n * 9 / 10);
  EXPECT_GT(p.levels[0].count, 5u);
}

TEST(HierarchicalPartition, BridgeLevelOneIsPureAndCompact)
{
  // A 20 m span at 300 points / m2 and the default 5 cm voxels (~470 k voxels).
  const PointCloud cloud = scenes::bridgeScene(0, 300);
  const Partition p = computePartition(cloud, PartitionParameters{});
  expectConsistentHierarchy(p);
  const LevelQuality q = evaluateLevel(p, 1);
  ASSERT_TRUE(q.hasLabels);
  EXPECT_GE(q.purity, 0.99);
  EXPECT_GE(q.oracleMiou, 0.97);
  EXPECT_GE(double(p.voxels.count) / p.levels[0].count, 20.0);
  for (const PartitionLevel& l : p.levels)
  {
    ASSERT_GE(l.energyHistory.size(), 1u);
    for (std::size_t i = 1; i < l.energyHistory.size(); ++i)
      EXPECT_LE(l.energyHistory[i], l.energyHistory[i - 1] * (1 + 1e-12));
  }
  // The brush's lookups agree with each other.
  const std::vector<std::uint32_t> sp2 = pointSuperpoints(p, 2);
  for (std::size_t i = 0; i < cloud.size(); i += 997)
    ASSERT_EQ(superpointOfPoint(p, i, 2), sp2[i]);
}

TEST(HierarchicalPartition, DegenerateCloudsGiveOneSuperpointOrAClearError)
{
  // A single point, identical points, fewer points than k: one voxel or a handful, each level
  // a valid partition.
  for (const PointCloud& c : { cloudOf({ { 1, 2, 3 } }),
         cloudOf(std::vector<std::array<float, 3>>(500, { 7, 7, 7 })),
         cloudOf({ { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 } }) })
  {
    const Partition p = computePartition(c, testParameters());
    expectConsistentHierarchy(p);
    EXPECT_EQ(p.levels.back().count, 1u) << c.size() << " points";
    for (const PartitionLevel& l : p.levels)
      EXPECT_TRUE(std::isfinite(l.energy));
  }
  EXPECT_THROW(computePartition(PointCloud{}, testParameters()), Error);
  PartitionParameters bad = testParameters();
  bad.lambdas = {};
  EXPECT_THROW(computePartition(cloudOf({ { 0, 0, 0 } }), bad), Error);
}

TEST(HierarchicalPartition, CollinearCoplanarWideAndNaNIntensity)
{
  std::vector<std::array<float, 3>> line, plane, wide;
  for (int i = 0; i < 2000; ++i)
  {
    line.push_back({ 0.02f * i, 0, 0 });
    plane.push_back({ 0.05f * (i % 50), 0.05f * (i / 50), 1 });
  }
  for (int i = 0; i < 300; ++i)
  {
    wide.push_back({ 0.03f * (i % 20), 0.03f * (i / 20), 0 });
    wide.push_back({ 100000.f + 0.03f * (i % 20), 0.03f * (i / 20), 0 });
  }
  for (auto* pts : { &line, &plane, &wide })
  {
    PointCloud c = cloudOf(*pts);
    Column& intensity = c.addColumn("intensity", ScalarType::Float32);
    for (std::size_t i = 0; i < c.size(); ++i)
      intensity.as<float>()[i] = i % 3 ? float(i) : std::numeric_limits<float>::quiet_NaN();
    PartitionParameters params;
    params.voxelSize = 0.05;
    const Partition p = computePartition(c, params);
    expectConsistentHierarchy(p);
    for (float f : p.voxels.features)
      ASSERT_TRUE(std::isfinite(f));
    for (float f : p.voxels.intensity)
      ASSERT_TRUE(std::isfinite(f));
    if (pts == &wide)
    {
      // The two clusters 100 km apart never share a superpoint.
      const std::vector<std::uint32_t> sp = pointSuperpoints(p, int(p.levelCount()));
      EXPECT_NE(sp[0], sp[1]);
    }
  }
}

TEST(HierarchicalPartition, CancelStopsWithCancelled)
{
  const PointCloud cloud = scenes::piecesScene();
  for (int after : { 0, 3, 20 })
  {
    CancelAfter cancel(after);
    EXPECT_THROW(computePartition(cloud, testParameters(), &cancel), Cancelled);
  }
}
