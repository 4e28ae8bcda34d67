#include "SimTestScenes.h"

#include "core/sim/BridgeGenerator.h"
#include "core/sim/SurfaceSampler.h"
#include "core/sim/VoxelFilter.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace trestle;
using namespace trestle::sim;
using namespace trestle::sim::test;

TEST(SurfaceSampler, PointsPerClassFollowArea)
{
  LabelledMesh m;
  addSquare(m, 0, 0, 10, 10, 0, 0);  // 100 m²
  addSquare(m, 0, 0, 2, 5, 3, 2);    // 10 m²
  addSquare(m, 0, 0, 1, 1, 5, 3);    // 1 m²
  SamplingOptions o;
  o.density = 200;
  const PointCloud c = sampleMesh(m, o);
  double count[4] = {};
  for (std::size_t i = 0; i < c.size(); ++i)
    count[c.labels()[i]] += 1;
  EXPECT_NEAR(count[0], 20000, 4 * std::sqrt(20000.0));
  EXPECT_NEAR(count[2], 2000, 4 * std::sqrt(2000.0));
  EXPECT_NEAR(count[3], 200, 4 * std::sqrt(200.0));
  // Every point lies on its face.
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    const float* p = c.xyz() + 3 * i;
    const float z = c.labels()[i] == 0 ? 0.f : c.labels()[i] == 2 ? 3.f : 5.f;
    ASSERT_NEAR(p[2], z, 1e-5);
    ASSERT_GE(p[0], -1e-4);
    ASSERT_LE(p[0], 10 + 1e-4);
  }
}

TEST(SurfaceSampler, ByCountGivesAboutThatManyUniformPoints)
{
  LabelledMesh m;
  addSquare(m, 0, 0, 10, 10, 0, 0);
  SamplingOptions o;
  o.count = 100000;
  const PointCloud c = sampleMesh(m, o);
  EXPECT_NEAR(double(c.size()), 100000, 1500);
  // Uniform: each of 4 quadrants gets a quarter.
  std::size_t q = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    q += c.xyz()[3 * i] < 5 && c.xyz()[3 * i + 1] < 5;
  EXPECT_NEAR(double(q) / double(c.size()), 0.25, 0.01);
}

TEST(SurfaceSampler, DeterministicBySeed)
{
  const LabelledMesh m = generateBridgeScene(3).mesh;
  SamplingOptions o;
  o.density = 5;
  o.seed = 9;
  const PointCloud a = sampleMesh(m, o), b = sampleMesh(m, o);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.xyz(), b.xyz(), a.size() * 12), 0);
  o.seed = 10;
  const PointCloud c = sampleMesh(m, o);
  EXPECT_TRUE(c.size() != a.size() || std::memcmp(a.xyz(), c.xyz(), a.size() * 12) != 0);
}

TEST(SurfaceSampler, BadInputIsAClearError)
{
  EXPECT_THROW(sampleMesh(LabelledMesh{}, {}), Error);
  LabelledMesh flat;
  const auto a = flat.addVertex(0, 0, 0), b = flat.addVertex(1, 0, 0), c = flat.addVertex(2, 0, 0);
  flat.addTriangle(a, b, c, 0);
  EXPECT_THROW(sampleMesh(flat, {}), Error) << "zero total area";
  LabelledMesh m;
  addSquare(m, 0, 0, 1, 1, 0, 0);
  SamplingOptions o;
  o.density = -1;
  EXPECT_THROW(sampleMesh(m, o), Error);
  o.density = 1e12;
  EXPECT_THROW(sampleMesh(m, o), Error) << "far too many points";
}

TEST(VoxelFilter, KeepsTheFirstPointPerVoxelAndEveryColumn)
{
  PointCloud c;
  c.resize(4);
  const float xyz[] = { 0.01f, 0.01f, 0.01f, 0.02f, 0.02f, 0.02f, 1.5f, 0, 0, 0.03f, 0.03f, 0.03f };
  std::memcpy(c.xyz(), xyz, sizeof xyz);
  c.ensureLabels();
  for (int i = 0; i < 4; ++i)
    c.labels()[i] = std::uint8_t(i);
  auto* t = c.addColumn("gps_time", ScalarType::Float64).as<double>();
  for (int i = 0; i < 4; ++i)
    t[i] = 10.0 + i;
  const PointCloud v = voxelDownsample(c, 0.1);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v.labels()[0], 0);
  EXPECT_EQ(v.labels()[1], 2);
  EXPECT_EQ(v.findColumn("gps_time")->as<double>()[1], 12.0);
  EXPECT_THROW(voxelDownsample(c, 0), Error);
}
