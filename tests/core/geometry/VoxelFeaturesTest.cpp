#include "core/cloud/PointCloud.h"
#include "core/geometry/GroundModel.h"
#include "core/geometry/VoxelFeatures.h"
#include "core/geometry/VoxelGrid.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <cstdio>
#include <set>

using namespace trestle;

namespace
{

/// n points sampled on the parallelogram origin + s a + t b, plus a little noise.
PointCloud sampled(std::size_t n, std::array<float, 3> o, std::array<float, 3> a,
  std::array<float, 3> b, unsigned seed = 1)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  std::normal_distribution<float> noise(0, 0.001f);
  PointCloud c;
  c.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const float s = u(rng), t = u(rng);
    for (int k = 0; k < 3; ++k)
      c.xyz()[3 * i + k] = o[k] + s * a[k] + t * b[k] + noise(rng);
  }
  return c;
}

/// A 4 x 4 m floor (z = 0, x from -2 to 2) and a 2 m wall standing on it along x = 0.
PointCloud floorAndWall()
{
  PointCloud floor = sampled(40000, { -2, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 }, 1);
  PointCloud wall = sampled(20000, { 0, 0, 0 }, { 0, 4, 0 }, { 0, 0, 2 }, 2);
  PointCloud both;
  both.resize(floor.size() + wall.size());
  std::copy(floor.xyz(), floor.xyz() + 3 * floor.size(), both.xyz());
  std::copy(wall.xyz(), wall.xyz() + 3 * wall.size(), both.xyz() + 3 * floor.size());
  return both;
}

float meanFeature(const VoxelSet& v, VoxelFeature f)
{
  double s = 0;
  for (std::uint32_t i = 0; i < v.count; ++i)
    s += v.features[std::size_t(i) * kVoxelFeatureCount + int(f)];
  return float(s / v.count);
}

} // namespace

TEST(VoxelFeatures, FloorIsPlanarAndNotVertical)
{
  PointCloud c = sampled(20000, { 0, 0, 0 }, { 4, 0, 0 }, { 0, 4, 0 });
  VoxelSet v = voxelize(c, 0.05);
  computeVoxelFeatures(v, {}, nullptr);
  EXPECT_GT(meanFeature(v, VoxelFeature::Planarity), 0.7f);
  EXPECT_LT(meanFeature(v, VoxelFeature::Verticality), 0.1f);
  EXPECT_GT(meanFeature(v, VoxelFeature::NormalZ), 0.95f);
}

TEST(VoxelFeatures, WallAndPoleAreVertical)
{
  PointCloud wall = sampled(20000, { 0, 0, 0 }, { 4, 0, 0 }, { 0, 0, 4 });
  VoxelSet v = voxelize(wall, 0.05);
  computeVoxelFeatures(v, {}, nullptr);
  EXPECT_GT(meanFeature(v, VoxelFeature::Verticality), 0.9f);
  EXPECT_GT(meanFeature(v, VoxelFeature::Planarity), 0.7f);

  PointCloud pole = sampled(5000, { 0, 0, 0 }, { 0, 0, 6 }, { 0.01f, 0, 0 });
  VoxelSet p = voxelize(pole, 0.05);
  computeVoxelFeatures(p, {}, nullptr);
  EXPECT_GT(meanFeature(p, VoxelFeature::Linearity), 0.8f);
  EXPECT_GT(meanFeature(p, VoxelFeature::Verticality), 0.9f);
}

TEST(VoxelFeatures, AdjacencyIsSymmetricOnceConnectedAndWeighted)
{
  PointCloud c = sampled(30000, { 0, 0, 0 }, { 3, 0, 0 }, { 0, 3, 1 });
  VoxelSet v = voxelize(c, 0.05);
  AdjacencyGraph g;
  computeVoxelFeatures(v, {}, &g);
  ASSERT_EQ(g.vertexCount, v.count);
  ASSERT_EQ(g.offsets.size(), v.count + 1u);
  std::vector<int> degree(v.count, 0);
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  for (std::uint32_t u = 0; u < v.count; ++u)
    for (auto k = g.offsets[u]; k < g.offsets[u + 1]; ++k)
    {
      const std::uint32_t t = g.targets[k];
      ASSERT_GT(t, u);
      ASSERT_TRUE(seen.insert({ u, t }).second) << "edge stored twice";
      ASSERT_GT(g.weights[k], 0.f);
      ASSERT_LE(g.weights[k], 1.f);
      ++degree[u];
      ++degree[t];
    }
  for (int d : degree)
    ASSERT_GE(d, 10); // its own 10 neighbours at least
  EXPECT_GT(g.meanDistance, 0.03);
  EXPECT_LT(g.meanDistance, 0.15);
}

TEST(VoxelFeatures, FewerVoxelsThanNeighboursAndIdenticalPoints)
{
  PointCloud few = sampled(4, { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 });
  VoxelSet v = voxelize(few, 0.05);
  AdjacencyGraph g;
  computeVoxelFeatures(v, {}, &g);
  EXPECT_EQ(g.edgeCount(), 6u); // complete graph on 4 voxels
  for (float f : v.features)
    EXPECT_TRUE(std::isfinite(f));

  PointCloud one = sampled(1, { 1, 2, 3 }, { 0, 0, 0 }, { 0, 0, 0 });
  VoxelSet o = voxelize(one, 0.05);
  computeVoxelFeatures(o, {}, &g);
  EXPECT_EQ(g.edgeCount(), 0u);
  EXPECT_EQ(o.features[int(VoxelFeature::NormalZ)], 1.f);
}

TEST(GroundModel, FollowsRollingTerrainUnderADeck)
{
  // Terrain z = 2 sin(x / 15) over 120 x 40 m and a 12 m wide deck 8 m above it that hides
  // the ground under it (no ground points there). A 12 m opening follows the swell; the
  // default 25 m opening (wide enough for airborne decks, next test) flattens its crests: that
  // is a known limit (README), measured here so that a better ground model shows up.
  std::vector<float> xyz;
  for (float x = 0; x < 120; x += 0.5f)
    for (float y = -20; y < 20; y += 0.5f)
    {
      if (std::abs(y) < 6)
        xyz.insert(xyz.end(), { x, y, 8 + 2 * std::sin(x / 15) });
      else
        xyz.insert(xyz.end(), { x, y, 2 * std::sin(x / 15) });
    }
  auto worstError = [&](double openingRadius)
  {
    GroundParameters parameters;
    parameters.openingRadius = openingRadius;
    GroundModel ground(xyz.data(), xyz.size() / 3, parameters);
    double worst = 0;
    for (float x = 5; x < 115; x += 1.3f)
      for (float y : { -15.f, 0.f, 4.f, 15.f })
        worst = std::max(worst, double(std::abs(ground.heightAt(x, y) - 2 * std::sin(x / 15))));
    return worst;
  };
  EXPECT_LT(worstError(12.0), 0.7) << "a single plane would be off by up to 2 m here";
  EXPECT_LT(worstError(kDefaultGroundOpeningRadius), 2.05) << "no worse than flattening the swell";
}

TEST(GroundModel, KeepsAWideAirborneDeckAboveTheGround)
{
  // An airborne view: flat ground at 0 with a 30 m wide, 200 m long deck 6 m up and no return
  // under it. A 12 m opening takes the deck's middle for ground; the default must not.
  std::vector<float> xyz;
  for (float x = 0; x < 200; x += 0.5f)
    for (float y = -60; y < 60; y += 0.5f)
      xyz.insert(xyz.end(), { x, y, std::abs(y) < 15 && x > 20 && x < 180 ? 6.f : 0.f });
  GroundModel ground(xyz.data(), xyz.size() / 3, {});
  for (float x : { 40.f, 100.f, 160.f })
    EXPECT_LT(std::abs(ground.heightAt(x, 0)), 0.5) << x;
  GroundParameters narrow;
  narrow.openingRadius = 12.0;
  GroundModel narrowGround(xyz.data(), xyz.size() / 3, narrow);
  EXPECT_GT(narrowGround.heightAt(100, 0), 5.0) << "the case the default opening is for";
}

TEST(VoxelFeatures, CreaseFactorWeakensEdgesBetweenPerpendicularSurfaces)
{
  // A floor and a wall standing on it along x = 0: edges between a floor voxel and a wall voxel
  // get the crease factor, edges within either surface keep ~1 / (1 + d / mean d).
  const VoxelSet base = voxelize(floorAndWall(), 0.05);
  auto meanWeights = [&](int creaseK)
  {
    VoxelSet v = base;
    VoxelFeatureParameters p;
    p.creaseK = creaseK;
    p.creaseFloor = 0.1;
    AdjacencyGraph g;
    std::vector<float> fine;
    computeVoxelFeatures(v, p, &g, nullptr, &fine);
    // Across: one end on the floor (z < 0.015, x < -0.04), the other on the wall
    // (x > -0.015, z > 0.04); within: both ends on the floor far from the wall.
    double across = 0, within = 0;
    std::size_t nAcross = 0, nWithin = 0;
    for (std::uint32_t a = 0; a < g.vertexCount; ++a)
      for (std::uint64_t k = g.offsets[a]; k < g.offsets[a + 1]; ++k)
      {
        const std::uint32_t b = g.targets[k];
        auto onFloor = [&](std::uint32_t u)
        { return v.xyz[3 * u + 2] < 0.015f && v.xyz[3 * u] < -0.04f; };
        auto onWall = [&](std::uint32_t u)
        { return v.xyz[3 * u] > -0.015f && v.xyz[3 * u + 2] > 0.04f; };
        if ((onFloor(a) && onWall(b)) || (onWall(a) && onFloor(b)))
        {
          across += g.weights[k];
          ++nAcross;
        }
        else if (onFloor(a) && onFloor(b) && v.xyz[3 * a] < -1 && v.xyz[3 * b] < -1)
        {
          within += g.weights[k];
          ++nWithin;
        }
      }
    EXPECT_GT(nAcross, 0u);
    EXPECT_GT(nWithin, 100u);
    // The fine verticality tells the two surfaces apart even next to the contact.
    double floorVert = 0, wallVert = 0;
    std::size_t nf = 0, nw = 0;
    for (std::uint32_t u = 0; u < v.count; ++u)
      if (v.xyz[3 * u + 2] < 0.01f && v.xyz[3 * u] < -0.1f && v.xyz[3 * u] > -0.3f)
        floorVert += fine[u], ++nf;
      else if (v.xyz[3 * u] > -0.01f && v.xyz[3 * u + 2] > 0.1f && v.xyz[3 * u + 2] < 0.3f)
        wallVert += fine[u], ++nw;
    return std::array<double, 4>{ across / std::max<std::size_t>(nAcross, 1),
      within / std::max<std::size_t>(nWithin, 1), floorVert / std::max<std::size_t>(nf, 1),
      wallVert / std::max<std::size_t>(nw, 1) };
  };
  const auto plain = meanWeights(0);
  const auto crease = meanWeights(8);
  EXPECT_NEAR(crease[1], plain[1], 0.05 * plain[1]); // within a surface: unchanged
  EXPECT_LT(crease[0], 0.5 * plain[0]); // across the crease: much weaker
  EXPECT_LT(crease[2], 0.2); // floor next to the wall: horizontal
  EXPECT_GT(crease[3], 0.8); // wall's foot: vertical
  EXPECT_EQ(plain[2], 0.0); // creaseK < 2: no fine normals at all
}

TEST(VoxelFeatures, InlierNeighbourhoodsGiveAWallsFootTheWallsNormal)
{
  // A wall standing on a floor along x = 0 (1 mm noise, 5 cm voxels). Within two voxels of the
  // contact the 25 nearest voxels hold both surfaces, and their PCA normal leans between them;
  // the normal of the inliers of each voxel's own plane does not.
  const VoxelSet base = voxelize(floorAndWall(), 0.05);
  // Noise as the features see it: the voxel centroids' thickness, under the 1 mm of the points.
  const double noise = estimateSurfaceNoise(base, 25);
  EXPECT_GT(noise, 0.0001);
  EXPECT_LT(noise, 0.0015);
  auto leaning = [&](double factor)
  {
    VoxelSet v = base;
    VoxelFeatureParameters p;
    p.inlierNoiseFactor = factor;
    computeVoxelFeatures(v, p, nullptr);
    // The mean angle (degrees) between a voxel's normal and its surface's, over the wall
    // voxels 5-10 cm above the floor and the floor voxels 5-10 cm from the wall (the voxels
    // nearer hold points of both).
    double wall = 0, floor = 0;
    std::size_t walls = 0, floors = 0;
    for (std::uint32_t u = 0; u < v.count; ++u)
    {
      const float x = v.xyz[3 * u], y = v.xyz[3 * u + 1], z = v.xyz[3 * u + 2];
      if (y < 0.5f || y > 3.5f)
        continue;
      const float* f = &v.features[std::size_t(u) * kVoxelFeatureCount];
      const double nx = std::abs(f[int(VoxelFeature::NormalX)]);
      const double nz = std::abs(f[int(VoxelFeature::NormalZ)]);
      const double degrees = 180 / M_PI;
      if (x > -0.01f && z > 0.05f && z < 0.1f)
        wall += std::acos(std::min(nx, 1.0)) * degrees, ++walls;
      if (z < 0.01f && x < -0.05f && x > -0.1f)
        floor += std::acos(std::min(nz, 1.0)) * degrees, ++floors;
    }
    EXPECT_GT(walls, 50u);
    EXPECT_GT(floors, 50u);
    return std::array<double, 2>{ wall / double(walls), floor / double(floors) };
  };
  const auto all = leaning(0);
  const auto own = leaning(5);
  std::printf("normals off their surface by: all neighbours wall %.1f floor %.1f degrees; "
              "inliers %.1f / %.1f\n", all[0], all[1], own[0], own[1]);
  // Measured: all neighbours 4.4 (wall) and 14.7 (floor) degrees, inliers 2.7 and 2.4.
  EXPECT_GT(all[1], 10.0); // blended at the contact
  EXPECT_LT(own[1] * 3, all[1]); // each voxel on its own surface
  EXPECT_LT(own[0], all[0]);
  EXPECT_LT(own[0], 3.5);
  EXPECT_LT(own[1], 3.5);
  VoxelSet v = base;
  VoxelFeatureParameters bad;
  bad.inlierNoiseFactor = -1;
  EXPECT_THROW(computeVoxelFeatures(v, bad, nullptr), Error);
}
