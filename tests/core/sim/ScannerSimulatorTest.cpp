// The sensors beyond the VLP-16: each one's pattern, plan and intensity scale on a generated
// bridge and on hand-made scenes, determinism, and bad parameters.
#include "SimTestScenes.h"

#include "core/sim/BridgeGenerator.h"
#include "core/sim/ScannerSimulator.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <cmath>
#include <cstring>

using namespace trestle;
using namespace trestle::sim;

namespace
{
std::array<double, 4> classShares(const PointCloud& c)
{
  std::array<double, 4> s{};
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.labels()[i] < 4)
      s[c.labels()[i]] += 1.0 / static_cast<double>(c.size());
  return s;
}

ScanOptions quick(const std::string& sensor)
{
  ScanOptions o;
  o.sensor = sensor;
  o.seed = 3;
  o.maxSeconds = 8;
  o.angularStepDeg = 0.25;
  return o;
}
} // namespace

TEST(ScannerSimulator, EverySensorScansTheBridgeWithItsOwnIntensityScale)
{
  const BridgeScene scene = generateBridgeScene(4);
  for (const auto& spec : sensorCatalogue())
  {
    SCOPED_TRACE(spec.name);
    const LidarResult r = simulateScan(scene.mesh, quick(spec.name));
    ASSERT_GT(r.cloud.size(), 20000u);
    ASSERT_TRUE(r.cloud.hasLabels());
    const auto share = classShares(r.cloud);
    EXPECT_GT(share[0], 0.05) << "background";
    EXPECT_GT(share[2], 0.01) << "superstructure";
    const Column* intensity = r.cloud.findColumn("intensity");
    ASSERT_NE(intensity, nullptr);
    const double top = intensity->range().second;
    if (spec.kind == SensorKind::Airborne)
      EXPECT_GT(top, 1000.0) << "16-bit amplitude";
    else if (spec.kind == SensorKind::Terrestrial)
      EXPECT_LE(top, 1.0) << "reflectance in [0, 1]";
    else
      EXPECT_LE(top, 255.0);
    EXPECT_NE(r.cloud.findColumn("gps_time"), nullptr);
    EXPECT_EQ(r.cloud.metadata().at("synthetic.sensor"), spec.name);
    EXPECT_FALSE(r.trajectory.empty());
  }
}

TEST(ScannerSimulator, AirborneStripsSeeTheDeckFromAboveAtTheAskedDensity)
{
  // Open ground: the point density is the one asked for, within the pattern's unevenness.
  LabelledMesh flat;
  test::addSquare(flat, -300, -300, 300, 300, 0, 0);
  test::addSquare(flat, -50, -6, 50, 6, 8, 2); // a deck on no piers, enough for the layout
  for (const double density : { 5.0, 30.0 })
  {
    ScanOptions o = quick("als");
    o.maxSeconds.reset();
    o.density = density;
    const LidarResult r = simulateScan(flat, o);
    std::size_t inside = 0;
    for (std::size_t i = 0; i < r.cloud.size(); ++i)
    {
      const auto p = r.cloud.worldPosition(i);
      if (std::fabs(p[0]) < 40 && p[1] > 20 && p[1] < 60)
        ++inside;
    }
    // Two strips overlap over the bridge: about twice the density of one.
    const double measured = static_cast<double>(inside) / (80.0 * 40.0);
    EXPECT_GT(measured, 1.4 * density) << density;
    EXPECT_LT(measured, 2.6 * density) << density;
  }
  // On the bridge: nothing under the deck is seen from above.
  const BridgeScene scene = generateBridgeScene(2);
  const LidarResult r = simulateScan(scene.mesh, quick("als"));
  const auto share = classShares(r.cloud);
  EXPECT_LT(share[1], 0.02) << "almost no substructure from the air";
  EXPECT_GT(share[2], 0.02);
}

TEST(ScannerSimulator, TerrestrialDensityFallsWithDistanceAndSeesTheSubstructure)
{
  const BridgeScene scene = generateBridgeScene(5);
  const LidarResult r = simulateScan(scene.mesh, quick("tls"));
  const auto share = classShares(r.cloud);
  const auto fromAir = classShares(simulateScan(scene.mesh, quick("als")).cloud);
  EXPECT_GT(share[1], 0.01) << "piers seen from the ground";
  EXPECT_GT(share[1], 5 * fromAir[1]);
  // Stations one after another, each in the trajectory.
  ASSERT_GE(r.trajectory.size(), 4u);
  const auto [t0, t1] = r.cloud.findColumn("gps_time")->range();
  EXPECT_GT(t1 - t0, 600.0 * double(r.trajectory.size() - 1));
  // The first station's points: on the ground, the farther from it the sparser.
  const auto& st = r.trajectory.front();
  const double end = r.trajectory[1].time;
  std::array<double, 3> perSquareMetre{};
  const double edges[4] = { 4, 8, 16, 32 };
  for (std::size_t i = 0; i < r.cloud.size(); ++i)
  {
    if (r.cloud.findColumn("gps_time")->as<double>()[i] >= end)
      continue;
    const auto p = r.cloud.worldPosition(i);
    if (std::fabs(p[2] - (st.z - 1.6)) > 0.5)
      continue;
    const double d = std::hypot(p[0] - st.x, p[1] - st.y);
    for (int b = 0; b < 3; ++b)
      if (d >= edges[b] && d < edges[b + 1])
        perSquareMetre[b] += 1.0 / (3.14159265 * (edges[b + 1] * edges[b + 1] - edges[b] * edges[b]));
  }
  EXPECT_GT(perSquareMetre[0], 2 * perSquareMetre[1]);
  EXPECT_GT(perSquareMetre[1], 2 * perSquareMetre[2]);
}

TEST(ScannerSimulator, ObliqueRosetteSeesMoreSubstructureThanNadir)
{
  const BridgeScene scene = generateBridgeScene(6);
  ScanOptions o = quick("livox");
  o.maxSeconds.reset();
  const auto nadir = classShares(simulateScan(scene.mesh, o).cloud);
  o.sensor = "livox-oblique";
  const auto oblique = classShares(simulateScan(scene.mesh, o).cloud);
  EXPECT_GT(oblique[1], nadir[1]);
}

TEST(ScannerSimulator, SameSeedSameBytesAndNoIntensityOnRequest)
{
  const BridgeScene scene = generateBridgeScene(3);
  for (const char* sensor : { "livox", "als", "tls", "hdl32" })
  {
    SCOPED_TRACE(sensor);
    ScanOptions o = quick(sensor);
    o.maxSeconds = 2;
    const PointCloud a = simulateScan(scene.mesh, o).cloud;
    const PointCloud b = simulateScan(scene.mesh, o).cloud;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.xyz(), b.xyz(), 3 * a.size() * sizeof(float)), 0);
    o.intensity = false;
    EXPECT_EQ(simulateScan(scene.mesh, o).cloud.findColumn("intensity"), nullptr);
  }
}

TEST(ScannerSimulator, UnknownSensorsAndOutOfRangeValuesAreClearErrors)
{
  const BridgeScene scene = generateBridgeScene(1);
  auto message = [&](ScanOptions o) {
    try
    {
      simulateScan(scene.mesh, o);
    }
    catch (const Error& e)
    {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  ScanOptions o;
  o.sensor = "velodyne";
  std::string m = message(o);
  EXPECT_NE(m.find("velodyne"), std::string::npos) << m;
  EXPECT_NE(m.find("livox-oblique"), std::string::npos) << m;
  o = quick("als");
  o.density = 1000;
  m = message(o);
  EXPECT_NE(m.find("0.5 to 200"), std::string::npos) << m;
  o = quick("tls");
  o.angularStepDeg = 5;
  m = message(o);
  EXPECT_NE(m.find("0.01 to 1"), std::string::npos) << m;
}

TEST(ScannerSimulator, DatasetDrawsCoverEverySensorAndStayInTheirRanges)
{
  std::map<std::string, int> seen;
  int withoutIntensity = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed)
  {
    const ScanOptions o = drawScanOptions(seed);
    ++seen[o.sensor];
    withoutIntensity += !o.intensity;
    const SensorKind kind = findSensor(o.sensor)->kind;
    if (kind == SensorKind::Airborne)
    {
      EXPECT_GE(o.density, 5.0);
      EXPECT_LE(o.density, 50.0);
      EXPECT_GE(o.altitude, 400.0);
    }
    if (kind == SensorKind::Terrestrial)
    {
      EXPECT_GE(o.angularStepDeg, 0.03);
      EXPECT_LE(o.angularStepDeg, 0.15);
    }
    EXPECT_EQ(drawScanOptions(seed).sensor, o.sensor) << "the same seed draws the same";
    EXPECT_EQ(drawScanOptions(seed, "tls").sensor, "tls");
  }
  for (const auto& spec : sensorCatalogue())
    EXPECT_GE(seen[spec.name], 3) << spec.name << " in 40 draws";
  EXPECT_GT(withoutIntensity, 2);
  EXPECT_LT(withoutIntensity, 20);
  EXPECT_THROW(drawScanOptions(1, "lidar"), Error);
}
