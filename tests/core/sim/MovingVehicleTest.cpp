// Moving vehicles: their faces drive along the lane during a simulated flight, leaving the
// streaks SLAM maps show, while parked ones stay where the mesh has them.

#include "SimTestScenes.h"

#include "core/mesh/MeshIO.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/MeshBuilder.h"
#include "core/sim/MovingVehicle.h"
#include "core/sim/RayCaster.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace trestle;
using namespace trestle::sim;
using namespace trestle::sim::test;

namespace
{
/// A car-sized box [x0,x1]x[y0,y1]x[0,1.5]; returns its first face.
std::uint32_t addCar(LabelledMesh& m, double x0, double y0, double x1, double y1)
{
  const auto first = static_cast<std::uint32_t>(m.faceCount());
  MeshBuilder b(m);
  b.setClass(kBackground, SurfaceMaterial::VehiclePaint);
  b.box({ x0, y0, 0.0 }, { x1, y1, 1.5 });
  return first;
}
} // namespace

TEST(MovingVehicle, OffsetDrivesAlongTheLaneAndWrapsAtItsEnd)
{
  MovingVehicle v;
  v.velocity = 10;
  v.start = 20;
  v.laneMin = -50;
  v.laneMax = 50;
  EXPECT_NEAR(v.offset(0)[0], 0, 1e-12);
  EXPECT_NEAR(v.offset(2)[0], 20, 1e-12);
  EXPECT_NEAR(v.offset(2)[1], 0, 1e-12);
  // At t = 4 the centre would be at 60: it re-enters at the lane's start, at -40.
  EXPECT_NEAR(v.offset(4)[0], -60, 1e-9);
  v.alongY = true;
  v.velocity = -10;
  EXPECT_NEAR(v.offset(8)[1], 20, 1e-9); // 20 - 80 = -60 wraps to 40
  EXPECT_NEAR(v.offset(8)[0], 0, 1e-12);
}

TEST(MovingVehicle, CommentRoundTripsAndBadEntriesAreSkipped)
{
  LabelledMesh m;
  addSquare(m, -10, -10, 10, 10, 0, kBackground);
  MovingVehicle v;
  v.firstFace = 0;
  v.faceCount = 2;
  v.alongY = true;
  v.velocity = -12.5;
  v.start = 3;
  v.laneMin = -40;
  v.laneMax = 40;
  MovingVehicle outside = v;
  outside.firstFace = 1; // faces 1..2: past the mesh's two faces
  m.comments.emplace_back(kMovingVehiclesComment, encodeMovingVehicles({ v, outside }) + "; junk");
  const auto back = movingVehiclesOf(m);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].alongY);
  EXPECT_DOUBLE_EQ(back[0].velocity, -12.5);
  EXPECT_DOUBLE_EQ(back[0].laneMax, 40);
}

TEST(MovingVehicle, LeavesAStreakAlongItsLaneWhileAParkedOneStaysInItsFootprint)
{
  LabelledMesh m;
  addSquare(m, -150, -30, 150, 30, 0, kBackground, SurfaceMaterial::Asphalt);
  addCar(m, -12, 4, -8, 6); // parked at x -12..-8, y 4..6
  MovingVehicle mover;
  mover.firstFace = addCar(m, 8, -6, 12, -4); // starts at x 8..12, drives +x at 15 m/s
  mover.faceCount = static_cast<std::uint32_t>(m.faceCount()) - mover.firstFace;
  mover.velocity = 15;
  mover.start = 10;
  mover.laneMin = -140;
  mover.laneMax = 140;
  m.comments.emplace_back(kMovingVehiclesComment, encodeMovingVehicles({ mover }));
  const RayCaster caster(m);
  ASSERT_EQ(caster.movingVehicles().size(), 1u);

  LidarOptions o = stillSensor();
  o.seed = 7;
  const FlightPath path({ { -5, 0, 2.5 }, { 5, 0, 2.5 } }, 2.0); // 5 s, low: the cars are in view
  const LidarResult r = simulateLidarAlong(caster, path, o);
  const auto* time = r.cloud.findColumn("gps_time")->as<double>();
  double parkedMinX = 1e9, parkedMaxX = -1e9, movingMinX = 1e9, movingMaxX = -1e9;
  double firstSeen = 1e9, lastSeen = -1e9;
  std::size_t parked = 0, moving = 0, offTrack = 0, notBackground = 0;
  for (std::size_t i = 0; i < r.cloud.size(); ++i)
  {
    const float* p = r.cloud.xyz() + 3 * i;
    if (p[2] < 0.2)
      continue; // the road
    if (p[1] > 3.5 && p[1] < 6.5)
    {
      ++parked;
      parkedMinX = std::min(parkedMinX, double(p[0]));
      parkedMaxX = std::max(parkedMaxX, double(p[0]));
    }
    else if (p[1] < -3.5 && p[1] > -6.5)
    {
      ++moving;
      movingMinX = std::min(movingMinX, double(p[0]));
      movingMaxX = std::max(movingMaxX, double(p[0]));
      firstSeen = std::min(firstSeen, time[i]);
      lastSeen = std::max(lastSeen, time[i]);
      // Each point lies on the car where it was when the beam fired.
      const double centre = 10 + 15 * time[i];
      if (std::fabs(p[0] - centre) > 2.1)
        ++offTrack;
      if (r.cloud.labels()[i] != kBackground)
        ++notBackground;
    }
  }
  ASSERT_GT(parked, 100u);
  ASSERT_GT(moving, 100u);
  EXPECT_GE(parkedMinX, -12.1);
  EXPECT_LE(parkedMaxX, -7.9);
  EXPECT_EQ(offTrack, 0u);
  EXPECT_EQ(notBackground, 0u);
  const double streak = movingMaxX - movingMinX;
  const double expected = 15 * (lastSeen - firstSeen);
  EXPECT_GT(lastSeen - firstSeen, 3.0) << "the car stays in range most of the flight";
  EXPECT_GT(streak, 10 * 4.0) << "the streak is much longer than the car";
  EXPECT_NEAR(streak, expected, 4.5) << "speed x time seen, give or take the car's length";
}

TEST(MovingVehicle, GeneratedScenesDriveSomeVehiclesOnBackgroundFaces)
{
  std::size_t movers = 0, parked = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed)
  {
    const BridgeScene s = generateBridgeScene(seed);
    const auto vehicles = movingVehiclesOf(s.mesh);
    movers += vehicles.size();
    parked += std::size_t(s.parameters.vehicles) - vehicles.size();
    for (const MovingVehicle& v : vehicles)
    {
      EXPECT_GE(std::fabs(v.velocity), 8.0);
      EXPECT_LE(std::fabs(v.velocity), 20.0);
      EXPECT_GE(v.start, v.laneMin);
      EXPECT_LE(v.start, v.laneMax);
      for (std::uint32_t f = v.firstFace; f < v.firstFace + v.faceCount; ++f)
        ASSERT_EQ(s.mesh.faceClass()[f], kBackground) << "seed " << seed;
    }
    const BridgeScene again = generateBridgeScene(seed);
    EXPECT_EQ(encodeMovingVehicles(movingVehiclesOf(again.mesh)), encodeMovingVehicles(vehicles));
  }
  EXPECT_GT(movers, 10u);
  EXPECT_GT(parked, 10u);
}

TEST(MovingVehicle, UavPointsOnAMovingVehicleAreBackgroundAndFollowIt)
{
  const BridgeScene scene = generateBridgeScene(10);
  const auto vehicles = movingVehiclesOf(scene.mesh);
  ASSERT_FALSE(vehicles.empty());
  LidarOptions o;
  o.seed = 1;
  o.maxFlightSeconds = 40;
  o.registration.enabled = false; // points then sit exactly on the surfaces, but for the noise
  const LidarResult r = simulateUavLidar(scene.mesh, o);
  const auto* time = r.cloud.findColumn("gps_time")->as<double>();
  // Bounds of each mover at t = 0, from its faces.
  std::vector<std::array<float, 6>> boxes;
  for (const MovingVehicle& v : vehicles)
  {
    std::array<float, 6> b{ 1e9f, 1e9f, 1e9f, -1e9f, -1e9f, -1e9f };
    for (std::uint32_t f = v.firstFace; f < v.firstFace + v.faceCount; ++f)
      for (int k = 0; k < 3; ++k)
      {
        const auto p = scene.mesh.vertex(scene.mesh.triangles()[3 * f + std::uint32_t(k)]);
        for (int c = 0; c < 3; ++c)
        {
          b[std::size_t(c)] = std::min(b[std::size_t(c)], p[std::size_t(c)]);
          b[std::size_t(c) + 3] = std::max(b[std::size_t(c) + 3], p[std::size_t(c)]);
        }
      }
    boxes.push_back(b);
  }
  std::size_t onMovers = 0, notBackground = 0;
  for (std::size_t i = 0; i < r.cloud.size(); ++i)
  {
    const float* p = r.cloud.xyz() + 3 * i;
    for (std::size_t k = 0; k < vehicles.size(); ++k)
    {
      const auto off = vehicles[k].offset(time[i]);
      const auto& b = boxes[k];
      const float margin = 0.05f;
      // Above the vehicle's bottom 0.4 m so that road points under it do not count.
      if (p[0] - off[0] > b[0] - margin && p[0] - off[0] < b[3] + margin &&
        p[1] - off[1] > b[1] - margin && p[1] - off[1] < b[4] + margin && p[2] > b[2] + 0.4f &&
        p[2] < b[5] + margin)
      {
        ++onMovers;
        if (r.cloud.labels()[i] != kBackground)
          ++notBackground;
      }
    }
  }
  EXPECT_GT(onMovers, 200u);
  EXPECT_EQ(notBackground, 0u);
}

TEST(MovingVehicle, ListSurvivesTheObjExportThatTrestleCliSceneWrites)
{
  // `trestle-cli scene --out scene.obj` then `simulate scene.obj` must still drive them.
  const BridgeScene s = generateBridgeScene(3);
  const auto vehicles = movingVehiclesOf(s.mesh);
  ASSERT_FALSE(vehicles.empty());
  const auto dir = std::filesystem::temp_directory_path() /
    ("trestle-moving-obj-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  std::filesystem::create_directories(dir);
  writeMesh(s.mesh, dir / "scene.obj");
  const LabelledMesh back = readMesh(dir / "scene.obj");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(back.faceCount(), s.mesh.faceCount());
  EXPECT_EQ(encodeMovingVehicles(movingVehiclesOf(back)), encodeMovingVehicles(vehicles));
  for (const MovingVehicle& v : movingVehiclesOf(back))
    for (std::uint32_t f = v.firstFace; f < v.firstFace + v.faceCount; ++f)
      ASSERT_EQ(back.faceClass()[f], kBackground);
}
