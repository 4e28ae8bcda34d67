#include "SimTestScenes.h"

#include "core/io/CloudIO.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/RayCaster.h"
#include "core/sim/SurfaceSampler.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

using namespace trestle;
using namespace trestle::sim;
using namespace trestle::sim::test;

TEST(RayCaster, HitsAKnownPlaneAtTheRightDistance)
{
  LabelledMesh m;
  addSquare(m, -50, -50, 50, 50, 0, 0);
  const RayCaster caster(m);
  const float o[3] = { 1, 2, 10 };
  const float d[3] = { 0.6f, 0, -0.8f };
  const RayHit h = caster.cast(o, d, 100);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.distance, 12.5, 1e-4);
  EXPECT_NEAR(std::fabs(h.normal[2]), 1.0, 1e-6);
  const float up[3] = { 0, 0, 1 };
  EXPECT_FALSE(caster.cast(o, up, 100).hit);
  EXPECT_FALSE(caster.cast(o, d, 12.0f).hit) << "no hit past the maximum distance";
}

TEST(LidarSimulator, RangeToAPlaneIsRightWithinTheNoise)
{
  // Hover 10 m above a plane; the horizontal VLP-16 sees it with its downward beams only.
  LabelledMesh m;
  addSquare(m, -200, -200, 200, 200, 0, 0);
  const RayCaster caster(m);
  LidarOptions o = stillSensor();
  o.seed = 3;
  const FlightPath path({ { 0, 0, 10 }, { 0.05, 0, 10 } }, 0.05); // 1 s nearly in place
  const LidarResult r = simulateLidarAlong(caster, path, o);
  ASSERT_GT(r.cloud.size(), 1000u);
  const auto* ring = r.cloud.findColumn("ring")->as<std::uint8_t>();
  const auto* time = r.cloud.findColumn("gps_time")->as<double>();
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.cloud.size(); ++i)
  {
    const float* p = r.cloud.xyz() + 3 * i;
    const double elevation = (-15.0 + 2.0 * ring[i]) * M_PI / 180.0;
    ASSERT_LT(elevation, 0) << "only downward beams can reach the plane";
    const double expected = 10.0 / std::sin(-elevation);
    const double sx = 0.05 * time[i]; // the sensor creeps along x at 5 cm/s
    const double measured =
      std::sqrt((p[0] - sx) * (p[0] - sx) + double(p[1]) * p[1] + (p[2] - 10.0) * (p[2] - 10.0));
    sum += measured - expected;
    sum2 += (measured - expected) * (measured - expected);
    ++n;
  }
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(sigma, 0.008, 0.0015) << "the VLP-16's Gaussian range noise";
  // Beams past 100 m or too grazing give nothing: the -1° beam would meet the plane at 573 m.
  for (std::size_t i = 0; i < r.cloud.size(); ++i)
    EXPECT_LE(ring[i], 6);
}

TEST(LidarSimulator, AFaceHiddenBehindAnotherGetsNoPointsButSamplingFindsIt)
{
  LabelledMesh m;
  addSquare(m, -100, -100, 100, 100, 0, 0);     // ground
  addSquare(m, -1, -1, 1, 1, 0.5f, 3);          // hidden face (class 3)...
  addSquare(m, -3, -3, 3, 3, 1.0f, 0);          // ...under a wider plate
  const RayCaster caster(m);
  LidarOptions o = stillSensor();
  o.motion.mountPitchDeg = 90; // spin axis horizontal: the scan plane sweeps the ground
  const FlightPath path({ { -20, 0, 8 }, { 20, 0, 8 } }, 2.5);
  const LidarResult r = simulateLidarAlong(caster, path, o);
  ASSERT_GT(r.cloud.size(), 10000u);
  std::size_t hidden = 0, plate = 0;
  for (std::size_t i = 0; i < r.cloud.size(); ++i)
  {
    hidden += r.cloud.labels()[i] == 3;
    const float* p = r.cloud.xyz() + 3 * i;
    plate += std::fabs(p[2] - 1.0f) < 0.05f && std::fabs(p[0]) < 3 && std::fabs(p[1]) < 3;
  }
  EXPECT_EQ(hidden, 0u);
  EXPECT_GT(plate, 100u) << "the occluder itself is seen";

  SamplingOptions so;
  so.density = 50;
  const PointCloud s = sampleMesh(m, so);
  std::size_t sampledHidden = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    sampledHidden += s.labels()[i] == 3;
  const double expected = 4.0 * 50; // its area times the density
  EXPECT_NEAR(double(sampledHidden), expected, 4 * std::sqrt(expected) + 1);
}

TEST(LidarSimulator, PointDensityFallsWithDistanceFromTheFlightPath)
{
  LabelledMesh m;
  addSquare(m, -150, -150, 150, 150, 0, 0);
  const RayCaster caster(m);
  LidarOptions o = stillSensor();
  o.motion.mountPitchDeg = 90;
  const FlightPath path({ { -30, 0, 6 }, { 30, 0, 6 } }, 2.5);
  const LidarResult r = simulateLidarAlong(caster, path, o);
  // Points per m² in lateral bands, over the middle 40 m of the path.
  const double edges[] = { 0, 4, 8, 16, 32 };
  double density[4] = {};
  for (std::size_t i = 0; i < r.cloud.size(); ++i)
  {
    const float* p = r.cloud.xyz() + 3 * i;
    if (std::fabs(p[0]) > 20)
      continue;
    const double d = std::fabs(p[1]);
    for (int b = 0; b < 4; ++b)
      if (d >= edges[b] && d < edges[b + 1])
        density[b] += 1.0 / (40.0 * 2 * (edges[b + 1] - edges[b]));
  }
  for (int b = 0; b + 1 < 4; ++b)
    EXPECT_GT(density[b], 1.5 * density[b + 1]) << "band " << b;
}

TEST(LidarSimulator, SameSeedGivesIdenticalBytesAndAnotherSeedDoesNot)
{
  const BridgeScene scene = generateBridgeScene(5);
  LidarOptions o;
  o.seed = 11;
  o.maxFlightSeconds = 2;
  const auto dir = std::filesystem::temp_directory_path() / "trestle-sim-determinism";
  std::filesystem::create_directories(dir);
  auto bytes = [](const std::filesystem::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  writeCloud(simulateUavLidar(scene.mesh, o).cloud, dir / "a.ply");
  writeCloud(simulateUavLidar(generateBridgeScene(5).mesh, o).cloud, dir / "b.ply");
  o.seed = 12;
  writeCloud(simulateUavLidar(scene.mesh, o).cloud, dir / "c.ply");
  const std::string a = bytes(dir / "a.ply"), b = bytes(dir / "b.ply"), c = bytes(dir / "c.ply");
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  std::filesystem::remove_all(dir);
}

TEST(LidarSimulator, RegisteredCloudCarriesClassIntensityTimeAndRing)
{
  const BridgeScene scene = generateBridgeScene(2);
  LidarOptions o;
  o.maxFlightSeconds = 1;
  const LidarResult r = simulateUavLidar(scene.mesh, o);
  ASSERT_GT(r.cloud.size(), 0u);
  ASSERT_TRUE(r.cloud.hasLabels());
  const Column* t = r.cloud.findColumn("gps_time");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->type(), ScalarType::Float64);
  const auto [t0, t1] = t->range();
  EXPECT_GE(t0, 0.0);
  EXPECT_LE(t1, 1.0 + 1e-9);
  ASSERT_NE(r.cloud.findColumn("ring"), nullptr);
  const auto [r0, r1] = r.cloud.findColumn("ring")->range();
  EXPECT_GE(r0, 0);
  EXPECT_LE(r1, 15);
  const auto [i0, i1] = r.cloud.findColumn("intensity")->range();
  EXPECT_GT(i1, i0);
  EXPECT_EQ(r.trajectory.size(), 10u);
}

TEST(FlightPath, APathThroughTheBridgeIsMovedWithAWarning)
{
  const BridgeScene scene = generateBridgeScene(4);
  const RayCaster caster(scene.mesh);
  const double z = scene.parameters.clearance + 0.5 * scene.parameters.girderDepth; // inside the girders
  FlightPath path({ { 0, -scene.parameters.width, z }, { 0, scene.parameters.width, z } }, 2.5);
  const auto warnings = path.checkAndRepair(caster, 0.8);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("moved"), std::string::npos) << warnings[0];
  const auto& w = path.waypoints();
  const float o[3] = { float(w[0][0]), float(w[0][1]), float(w[0][2]) };
  const float d[3] = { float(w[1][0] - w[0][0]), float(w[1][1] - w[0][1]), float(w[1][2] - w[0][2]) };
  EXPECT_FALSE(caster.cast(o, d, 1.0f).hit) << "the moved segment is free";
}

TEST(FlightPath, ThePlannedPathDoesNotNeedRepairAndFollowsThePaper)
{
  for (std::uint64_t seed : { 1, 2, 3, 4, 5, 6, 7, 8 })
  {
    const BridgeScene scene = generateBridgeScene(seed);
    const RayCaster caster(scene.mesh);
    const BridgeLayout layout = estimateBridgeLayout(scene.mesh);
    EXPECT_EQ(layout.substructure.size(), std::size_t(scene.parameters.spans + 1)) << "seed " << seed;
    FlightPlanOptions po;
    FlightPath path = planFlightPath(layout, caster, po);
    EXPECT_TRUE(path.checkAndRepair(caster, 0.8).empty()) << "seed " << seed;
    const double minutes = path.duration() / 60;
    EXPECT_GT(minutes, 1.5);
    EXPECT_LT(minutes, 12);
    // Side passes 3.5 m from the superstructure.
    EXPECT_NEAR(path.waypoints().front()[1], layout.acrossMin - 3.5, 1e-9);
  }
}

TEST(LidarSimulator, ASceneWithoutABridgeOrFacesIsAClearError)
{
  LabelledMesh ground;
  addSquare(ground, -10, -10, 10, 10, 0, 0);
  EXPECT_THROW(simulateUavLidar(ground, LidarOptions{}), Error);
  EXPECT_THROW(RayCaster(LabelledMesh{}), Error);
  EXPECT_THROW(FlightPath({}, 2.5), Error);
  EXPECT_THROW(FlightPath({ { 0, 0, 0 } }, 0), Error);
}
