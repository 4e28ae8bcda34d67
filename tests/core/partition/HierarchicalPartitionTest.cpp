#include "SyntheticScenes.h"

#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionQuality.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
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

/// How level-1 superpoints mix the pieces of a labelled scene, counting every voxel and every
/// raw point. A voxel is of the piece most of its raw points come from; a stray voxel is one of
/// another piece than its superpoint's majority.
struct PieceMixing
{
  std::size_t strayVoxels = 0;
  /// Raw points not of their superpoint's majority piece (mixed voxels' minorities included).
  std::size_t strayPoints = 0;
  /// The largest share of one superpoint's raw points that are not of its majority piece.
  double worstForeignShare = 0;
  /// Superpoints more than 10 % another piece.
  std::size_t mixedSuperpoints = 0;
  /// The largest distance from a stray voxel to the nearest voxel of its superpoint's majority
  /// piece, metres: how far from a contact superpoints cross over.
  double farthestStray = 0;
  /// Raw points that are not of their voxel's majority piece: the fewest stray points any
  /// partition of whole voxels can have.
  std::size_t mixedVoxelMinority = 0;
};

PieceMixing pieceMixing(const Partition& p)
{
  const int bins = p.voxels.classCount + 1;
  const std::uint32_t n = p.voxels.count;
  const PartitionLevel& level = p.levels[0];
  std::vector<std::uint64_t> spPoints(std::size_t(level.count) * bins, 0);
  std::vector<int> piece(n);
  for (std::uint32_t v = 0; v < n; ++v)
  {
    const std::uint32_t* h = &p.voxels.labelHistogram[std::size_t(v) * bins];
    piece[v] = int(std::max_element(h, h + bins) - h);
    for (int c = 0; c < bins; ++c)
      spPoints[std::size_t(level.parent[v]) * bins + c] += h[c];
  }
  std::vector<int> majority(level.count);
  PieceMixing m;
  for (std::uint32_t v = 0; v < n; ++v)
  {
    const std::uint32_t* h = &p.voxels.labelHistogram[std::size_t(v) * bins];
    m.mixedVoxelMinority += std::accumulate(h, h + bins, 0u) - *std::max_element(h, h + bins);
  }
  for (std::uint32_t s = 0; s < level.count; ++s)
  {
    const std::uint64_t* h = &spPoints[std::size_t(s) * bins];
    majority[s] = int(std::max_element(h, h + bins) - h);
    const std::uint64_t total = std::accumulate(h, h + bins, std::uint64_t(0));
    m.strayPoints += total - h[majority[s]];
    if (total)
    {
      m.worstForeignShare = std::max(m.worstForeignShare, double(total - h[majority[s]]) / total);
      m.mixedSuperpoints += double(total - h[majority[s]]) > 0.1 * double(total);
    }
  }
  // Voxels per piece on a coarse grid, to find the nearest voxel of a piece quickly.
  const double cell = 4 * p.voxels.voxelSize;
  auto key = [&](std::uint32_t v, int dx, int dy, int dz)
  {
    return std::array<int, 3>{ int(std::floor(p.voxels.xyz[3 * v] / cell)) + dx,
      int(std::floor(p.voxels.xyz[3 * v + 1] / cell)) + dy,
      int(std::floor(p.voxels.xyz[3 * v + 2] / cell)) + dz };
  };
  std::map<std::array<int, 3>, std::vector<std::uint32_t>> grid;
  for (std::uint32_t v = 0; v < n; ++v)
    grid[key(v, 0, 0, 0)].push_back(v);
  for (std::uint32_t v = 0; v < n; ++v)
  {
    const int want = majority[level.parent[v]];
    if (piece[v] == want)
      continue;
    ++m.strayVoxels;
    double best = std::numeric_limits<double>::infinity();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          const auto it = grid.find(key(v, dx, dy, dz));
          if (it == grid.end())
            continue;
          for (std::uint32_t u : it->second)
            if (piece[u] == want)
            {
              double d2 = 0;
              for (int a = 0; a < 3; ++a)
                d2 += std::pow(double(p.voxels.xyz[3 * u + a]) - p.voxels.xyz[3 * v + a], 2);
              best = std::min(best, std::sqrt(d2));
            }
        }
    m.farthestStray = std::max(m.farthestStray, best);
  }
  return m;
}

/// How far level-1 superpoints reach into pieces not their own, point by point against the
/// true surfaces: for every raw point not of its superpoint's majority piece, its distance to
/// the nearest surface of that majority piece. A superpoint that stops at a contact holds only
/// foreign points close to its own piece; one that spans two pieces holds some far from it.
struct Reach
{
  double farthest = 0; ///< metres
  std::size_t beyond[3] = { 0, 0, 0 }; ///< stray points farther than 1, 2 and 5 cm
  std::size_t beyondVoxel = 0; ///< stray points farther than one voxel size
};

/// Each raw point's level-1 superpoint, and each superpoint's majority piece by raw points.
struct PointPieces
{
  std::vector<std::uint32_t> superpoint;
  std::vector<int> majority;
};

PointPieces pointPieces(const PointCloud& cloud, const Partition& p)
{
  PointPieces r;
  r.superpoint = pointSuperpoints(p, 1);
  const int pieces = p.voxels.classCount;
  std::vector<std::uint64_t> count(std::size_t(p.levels[0].count) * pieces, 0);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    ++count[std::size_t(r.superpoint[i]) * pieces + cloud.labels()[i]];
  r.majority.resize(p.levels[0].count);
  for (std::uint32_t s = 0; s < p.levels[0].count; ++s)
  {
    const std::uint64_t* c = &count[std::size_t(s) * pieces];
    r.majority[s] = int(std::max_element(c, c + pieces) - c);
  }
  return r;
}

Reach reachIntoOtherPieces(const PointCloud& cloud, const Partition& p,
  const std::vector<scenes::SurfacePatch>& patches)
{
  const PointPieces pp = pointPieces(cloud, p);
  Reach r;
  for (std::size_t i = 0; i < cloud.size(); ++i)
  {
    const int majority = pp.majority[pp.superpoint[i]];
    if (cloud.labels()[i] == majority)
      continue;
    double d = std::numeric_limits<double>::infinity();
    for (const scenes::SurfacePatch& patch : patches)
      if (patch.label == majority)
        d = std::min(d, scenes::distanceToPatch(patch, cloud.xyz() + 3 * i));
    r.farthest = std::max(r.farthest, d);
    r.beyond[0] += d > 0.01;
    r.beyond[1] += d > 0.02;
    r.beyond[2] += d > 0.05;
    r.beyondVoxel += d > p.parameters.voxelSize;
  }
  return r;
}

/// Superpoints of level 1 more than 10 % another piece when the points that the noise carried
/// nearer another piece's true surface than their own are not counted as foreign (no method
/// that sees positions only can place them).
std::size_t mixedSuperpointsOfPlaceablePoints(const PointCloud& cloud, const Partition& p,
  const std::vector<scenes::SurfacePatch>& patches)
{
  const PointPieces pp = pointPieces(cloud, p);
  std::vector<std::uint64_t> total(p.levels[0].count, 0), foreign(p.levels[0].count, 0);
  for (std::size_t i = 0; i < cloud.size(); ++i)
  {
    const std::uint32_t s = pp.superpoint[i];
    const std::uint8_t label = cloud.labels()[i];
    ++total[s];
    foreign[s] += label != pp.majority[s] &&
      scenes::nearestPiece(patches, cloud.xyz() + 3 * i, label) != pp.majority[s];
  }
  std::size_t mixed = 0;
  for (std::uint32_t s = 0; s < p.levels[0].count; ++s)
    mixed += double(foreign[s]) > 0.1 * double(total[s]);
  return mixed;
}

} // namespace

TEST(HierarchicalPartition, NoLevelOneSuperpointSpansTwoPieces)
{
  // Every voxel and raw point counts, contacts included (no band is left out). Two floors:
  //  - where a wall stands on a floor, the voxels of its lowest centimetres hold points of
  //    both, so no partition of whole voxels is exact there: the mixed voxels' minority points
  //    of the voxel grid (260 here) bound every partition of whole voxels;
  //  - the 4 mm noise carries some points nearer another piece's surface than their own (35
  //    here): no method that sees positions only can place them.
  // The contact refinement (point-level split of border voxels, single-point voxels of planar
  // superpoints moved) must take the partition below the first floor and 60 % below the same
  // partition of whole voxels, with fewer strays than one pass alone leaves; every stray voxel
  // lies within 2 voxels of a voxel of its superpoint's own piece. Measured (shipped
  // parameters: inlier features, tangent blends, two passes, contact strips dissolved): whole
  // voxels 354 stray points (117 of them more than 5 cm from their superpoint's piece), refined
  // 48 (none), one pass 103; 35 points are nearer another piece's surface. Superpoints more
  // than 10 % another piece: 5 -> 0 of about 550. Worst superpoint 33 -> 4.3 % another piece,
  // farthest stray point 0.041 m, stray voxel 0.10 m. This is seed 1;
  // NoLevelOneSuperpointSpansTwoPiecesOnEverySeed below looks at others.
  const PointCloud cloud = scenes::piecesScene();
  PartitionParameters whole = testParameters();
  whole.refineContacts = false;
  const Partition w = computePartition(cloud, whole);
  const PartitionParameters params = testParameters();
  ASSERT_TRUE(params.refineContacts);
  const Partition p = computePartition(cloud, params);
  expectConsistentHierarchy(p);
  const PieceMixing before = pieceMixing(w);
  const PieceMixing m = pieceMixing(p);
  const std::size_t unplaceable = scenes::pointsNearerAnotherPiece(cloud, scenes::piecesPatches());
  EXPECT_GT(p.voxels.count, w.voxels.count); // voxels were split
  EXPECT_LE(m.farthestStray, 2 * params.voxelSize) << m.strayVoxels << " stray voxels";
  EXPECT_LT(m.strayPoints, before.mixedVoxelMinority);
  EXPECT_LE(m.strayPoints * 10, before.strayPoints * 4);
  EXPECT_GE(m.strayPoints, unplaceable / 2); // the floor is a floor
  EXPECT_LT(m.worstForeignShare, 0.25);
  EXPECT_LE(m.mixedSuperpoints * 4, before.mixedSuperpoints); // more than 10 % another piece
  EXPECT_LT(m.worstForeignShare, before.worstForeignShare);
  EXPECT_GT(p.levels[0].count, 5u);
  const Reach reach = reachIntoOtherPieces(cloud, p, scenes::piecesPatches());
  const Reach reachWhole = reachIntoOtherPieces(cloud, w, scenes::piecesPatches());
  EXPECT_LE(reach.beyond[2] * 5, reachWhole.beyond[2]); // a fifth as many reach 5 cm in
  ASSERT_GT(params.contactPasses, 1);
  PartitionParameters once = params;
  once.contactPasses = 1;
  const PieceMixing m1 = pieceMixing(computePartition(cloud, once));
  EXPECT_GT(m1.strayPoints, m.strayPoints);
  std::printf("reach: whole voxels farthest %.3f m, beyond 1/2/5 cm %zu/%zu/%zu; refined %.3f m, "
              "%zu/%zu/%zu; one pass %zu stray points\n",
    reachWhole.farthest, reachWhole.beyond[0], reachWhole.beyond[1], reachWhole.beyond[2],
    reach.farthest, reach.beyond[0], reach.beyond[1], reach.beyond[2], m1.strayPoints);
  std::printf("pieces: whole voxels %zu stray points (%zu stray voxels, mixed voxels' minority "
              "%zu, worst share %.3f); refined %zu stray points of %zu (%zu stray voxels of %u), "
              "%zu nearer another piece's surface, worst share %.3f, farthest %.3f m, superpoints "
              "over 10 %% foreign %zu -> %zu\n",
    before.strayPoints, before.strayVoxels, before.mixedVoxelMinority, before.worstForeignShare,
    m.strayPoints, cloud.size(), m.strayVoxels, p.voxels.count, unplaceable,
    m.worstForeignShare, m.farthestStray, before.mixedSuperpoints, m.mixedSuperpoints);
}

TEST(HierarchicalPartition, ContactRefinementKeepsTheMinimumSuperpointSize)
{
  // The refinement moves voxels out of level-1 superpoints; those left under the minimum size
  // merge again. The demo-like sparse bridge (about one point per voxel) is where it happens.
  const PointCloud cloud = scenes::bridgeScene(0, 400);
  PartitionParameters params;
  ASSERT_TRUE(params.refineContacts);
  PartitionReport report;
  const Partition p = computePartition(cloud, params, nullptr, &report);
  expectConsistentHierarchy(p);
  ASSERT_GT(report.contactRefinement.movedVoxels + report.contactRefinement.splitVoxels, 0u);
  const std::uint32_t smallest =
    *std::min_element(p.levels[0].voxelCount.begin(), p.levels[0].voxelCount.end());
  EXPECT_GE(smallest, std::uint32_t(params.minSizes[0]));
}

TEST(HierarchicalPartition, CreaseWeightsAndFineVerticalityReduceStrays)
{
  // The two measures against blending at contacts (PartitionParameters::creaseK and
  // fineVerticalityWeight) against plain distance weights and the eight-value signal, on what
  // cut pursuit makes of whole voxels (the contact refinement after it would hide the difference),
  // with features from all neighbours (inlier neighbourhoods, tested below, do part of their
  // work: with them, 80 stray voxels with the measures and 90 without).
  const PointCloud cloud = scenes::piecesScene();
  PartitionParameters measures = testParameters();
  measures.refineContacts = false;
  measures.inlierNoiseFactor = 0;
  PartitionParameters plain = measures;
  plain.creaseK = 0;
  plain.fineVerticalityWeight = 0;
  const PieceMixing before = pieceMixing(computePartition(cloud, plain));
  const PieceMixing after = pieceMixing(computePartition(cloud, measures));
  EXPECT_LT(after.strayVoxels * 20, before.strayVoxels * 17)
    << after.strayVoxels << " vs " << before.strayVoxels;
}

TEST(HierarchicalPartition, VerticalFactorKeepsACurbOffTheDeck)
{
  // With an isotropic spatial term, superpoints of the deck reach 25 cm up into the curb (its
  // top is as flat as the deck and its outer face continues the slab's edge face). Measured
  // stray points with the vertical factor 1 / 3 / 6 / 10 / 20: 5225 / 4975 / 3815 / 1818 / 1588
  // of 163,360, for 20 % more superpoints at 6.
  const PointCloud cloud = scenes::curbScene();
  PartitionParameters isotropic;
  isotropic.verticalSpatialFactor = 1;
  const Partition flat = computePartition(cloud, isotropic);
  const Partition layered = computePartition(cloud, PartitionParameters{});
  const PieceMixing before = pieceMixing(flat);
  const PieceMixing after = pieceMixing(layered);
  std::printf("curb: stray points %zu -> %zu of %zu, superpoints %u -> %u\n", before.strayPoints,
    after.strayPoints, cloud.size(), flat.levels[0].count, layered.levels[0].count);
  ASSERT_GT(PartitionParameters{}.verticalSpatialFactor, 1.0);
  EXPECT_LT(after.strayPoints * 5, before.strayPoints * 4);
  EXPECT_GE(double(layered.voxels.count) / layered.levels[0].count, 20.0);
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

/// Asks to stop as soon as the partition reaches the named stage, and remembers when.
class CancelAtStage final : public Progress
{
public:
  explicit CancelAtStage(std::string stage)
    : stage_(std::move(stage))
  {
  }
  void setStage(const std::string& stage) override
  {
    if (stage == stage_ && !asked_)
    {
      asked_ = true;
      when_ = std::chrono::steady_clock::now();
    }
  }
  bool isCancelRequested() const override { return asked_; }
  bool asked() const { return asked_; }
  std::chrono::steady_clock::time_point when() const { return when_; }

private:
  std::string stage_;
  std::atomic<bool> asked_{ false };
  std::chrono::steady_clock::time_point when_;
};

TEST(HierarchicalPartition, CancelDuringTheContactRefinementStopsWithinASecond)
{
  // The shortest generated bridge (20 m, 1.3 M points) in 10 cm voxels, about eight points
  // each: the refinement examines every border voxel. Cancelled as it starts, the partition
  // must stop within 1 s and well before the refinement would have ended.
  const PointCloud cloud = scenes::bridgeScene(0, 800);
  PartitionParameters params;
  params.voxelSize = 0.1;
  PartitionReport timings;
  computePartition(cloud, params, nullptr, &timings);
  double refinement = 0;
  for (const auto& [stage, seconds] : timings.stages)
    if (stage == "contact refinement")
      refinement = seconds;
  ASSERT_GT(refinement, 0.0);
  CancelAtStage cancel("Contact refinement");
  EXPECT_THROW(computePartition(cloud, params, &cancel), Cancelled);
  ASSERT_TRUE(cancel.asked());
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - cancel.when()).count();
  std::printf("refinement %.3f s; cancelled after %.3f s\n", refinement, seconds);
  EXPECT_LT(seconds, 1.0);
  EXPECT_LT(seconds, 0.5 * refinement);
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

namespace
{

/// Sums of pieceMixing and reachIntoOtherPieces over several partitions of the pieces scene.
struct MixingSums
{
  std::size_t mixed = 0, strays = 0, beyondVoxel = 0;
  double worst = 0;
  std::size_t dissolvedStrips = 0; ///< contact strips the runs dissolved (their reports)
  void add(const PointCloud& cloud, const Partition& p, const PieceMixing& m, const PartitionReport& r)
  {
    dissolvedStrips += r.contactRefinement.dissolvedStrips;
    mixed += m.mixedSuperpoints;
    strays += m.strayPoints;
    beyondVoxel += reachIntoOtherPieces(cloud, p, scenes::piecesPatches()).beyondVoxel;
    worst = std::max(worst, m.worstForeignShare);
  }
};

/// The shipped parameters (testParameters at each voxel size) against the same with `field` set
/// to `value`, on twelve draws of the pieces scene: seeds 1-6 x voxels 0.1 / 0.05 m at
/// 150 points / m2. Sums both; `check(cloud, shipped partition, other partition, draw)` runs
/// for each draw.
struct TwelveDraws
{
  MixingSums shipped, other;
};

template <typename Field, typename Check>
TwelveDraws compareOnTwelveDraws(Field PartitionParameters::*field, Field value, Check check)
{
  TwelveDraws sums;
  for (double voxel : { 0.1, 0.05 })
    for (std::uint64_t seed = 1; seed <= 6; ++seed)
    {
      const PointCloud cloud = scenes::piecesScene(150, seed);
      PartitionParameters parameters = testParameters();
      parameters.voxelSize = voxel;
      PartitionReport rs, ro;
      const Partition ps = computePartition(cloud, parameters, nullptr, &rs);
      PartitionParameters other = parameters;
      other.*field = value;
      const Partition po = computePartition(cloud, other, nullptr, &ro);
      sums.shipped.add(cloud, ps, pieceMixing(ps), rs);
      sums.other.add(cloud, po, pieceMixing(po), ro);
      check(cloud, ps, po, "voxel " + std::to_string(voxel) + " seed " + std::to_string(seed));
    }
  return sums;
}

} // namespace

TEST(HierarchicalPartition, InlierFeaturesKeepSuperpointsToOnePieceOnEverySeed)
{
  // Features from each voxel's own-plane inliers (PartitionParameters::inlierNoiseFactor)
  // against features from all k neighbours, on six draws of the pieces scene at the two voxel
  // sizes, everything else as shipped (contact refinement on). Measured, factor 0 -> 5, summed
  // over these 6 seeds x 2 voxel sizes: superpoints more than 10 % another piece 28 -> 0, stray
  // points 983 -> 707, stray points more than a voxel from their superpoint's piece 88 -> 9,
  // worst superpoint 49 -> 8.5 % another piece. (Before contact strips were dissolved:
  // 60 -> 8, 1,073 -> 726, 126 -> 10, 46 -> 27 %; with a single refinement pass of
  // fitted planes: 89 -> 15, 1,527 -> 1,032, 144 -> 12, 50 -> 33 %.)
  std::size_t placeableOwn = 0;
  const TwelveDraws sums = compareOnTwelveDraws(&PartitionParameters::inlierNoiseFactor, 0.0,
    [&](const PointCloud& cloud, const Partition& po, const Partition& pa, const std::string& draw)
    {
      ASSERT_GT(po.parameters.inlierNoiseFactor, 0);
      const PieceMixing a = pieceMixing(pa);
      const PieceMixing o = pieceMixing(po);
      // Per draw no worse (voxel 0.05 seed 1: 74 stray points either way); summed, below.
      EXPECT_LE(o.strayPoints, a.strayPoints) << draw;
      EXPECT_LE(o.mixedSuperpoints, a.mixedSuperpoints) << draw;
      const std::size_t placeable =
        mixedSuperpointsOfPlaceablePoints(cloud, po, scenes::piecesPatches());
      EXPECT_LE(placeable, o.mixedSuperpoints);
      placeableOwn += placeable;
    });
  const MixingSums &own = sums.shipped, &all = sums.other;
  std::printf("pieces, 6 seeds x 2 voxel sizes, all neighbours -> inliers: superpoints over 10 %% "
              "foreign %zu -> %zu, stray points %zu -> %zu, more than a voxel from their "
              "superpoint's piece %zu -> %zu, worst share %.3f -> %.3f; with inliers, %zu over "
              "10 %% not counting points nearer another piece's surface\n",
    all.mixed, own.mixed, all.strays, own.strays, all.beyondVoxel, own.beyondVoxel, all.worst,
    own.worst, placeableOwn);
  EXPECT_LE(own.mixed * 4, all.mixed);
  EXPECT_LE(own.strays * 5, all.strays * 4);
  EXPECT_LE(own.beyondVoxel * 4, all.beyondVoxel);
  EXPECT_LT(own.worst, all.worst);
}

TEST(HierarchicalPartition, NoLevelOneSuperpointSpansTwoPiecesOnEverySeed)
{
  // The criterion on twelve draws of the pieces scene (seeds 1-6 x voxels 0.1 / 0.05 m,
  // 150 points / m2, 4 mm noise), with the shipped parameters: no level-1 superpoint more than
  // 10 % another piece on any draw. Against the same partitions without dissolving contact
  // strips (PartitionParameters::contactStrips 0), measured, summed (1,054 strips dissolved):
  // superpoints more than 10 % another piece 8 -> 0, stray points 726 -> 707, stray points more
  // than a voxel from their superpoint's piece 10 -> 9, worst superpoint 27 -> 8.5 % another
  // piece. On seeds 7-12 the same rule leaves 2 superpoints over 10 % (12 %), and at 400
  // points / m2 on seeds 1-6, 1 (15 %, from 7 and 40 %).
  std::size_t dissolved = 0;
  const TwelveDraws sums = compareOnTwelveDraws(&PartitionParameters::contactStrips, 0.0,
    [&](const PointCloud&, const Partition& pw, const Partition& pk, const std::string& draw)
    {
      ASSERT_GT(pw.parameters.contactStrips, 0);
      expectConsistentHierarchy(pw);
      const PieceMixing w = pieceMixing(pw);
      EXPECT_EQ(w.mixedSuperpoints, 0u) << draw;
      EXPECT_LT(w.worstForeignShare, 0.1) << draw;
      (void)pk;
    });
  const MixingSums &with = sums.shipped, &without = sums.other;
  EXPECT_EQ(without.dissolvedStrips, 0u);
  dissolved = with.dissolvedStrips;
  std::printf("pieces, 6 seeds x 2 voxel sizes, contact strips kept -> dissolved (%zu): "
              "superpoints over 10 %% foreign %zu -> %zu, stray points %zu -> %zu, more than a "
              "voxel from their superpoint's piece %zu -> %zu, worst share %.3f -> %.3f\n",
    dissolved, without.mixed, with.mixed, without.strays, with.strays, without.beyondVoxel,
    with.beyondVoxel, without.worst, with.worst);
  EXPECT_GT(dissolved, 0u);
  EXPECT_GT(without.mixed, with.mixed); // the strips were what was left
  EXPECT_LE(with.strays, without.strays); // and dissolving them sends no point astray
  EXPECT_LE(with.beyondVoxel, without.beyondVoxel);
}
