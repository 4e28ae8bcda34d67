#include "widgets/PointColorizer.h"

#include <gtest/gtest.h>

#include <vector>

namespace trestle::widgets
{
namespace
{

PointCloud makeCloud(std::size_t n)
{
  PointCloud cloud;
  cloud.resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    cloud.xyz()[3 * i] = static_cast<float>(i);
    cloud.xyz()[3 * i + 1] = 0;
    cloud.xyz()[3 * i + 2] = static_cast<float>(i); // elevation rises with the index
  }
  return cloud;
}

std::array<std::uint8_t, 4> colorOf(const std::vector<std::uint8_t>& rgba, std::size_t i)
{
  return { rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3] };
}

TEST(PointColorizer, ClassColoursComeFromTheSchemaAndUnlabelledIsGrey)
{
  PointCloud cloud = makeCloud(5);
  cloud.ensureLabels();
  const std::uint8_t labels[] = { 0, 1, 2, 3, kUnlabelled };
  std::copy(labels, labels + 5, cloud.labels());
  const ClassSchema& schema = ClassSchema::bridge4();
  PointColorizer colorizer(cloud, schema);
  EXPECT_EQ(colorizer.defaultMode(), ColorMode::Class);
  std::vector<std::uint8_t> rgba(4 * 5, 7);
  colorizer.colorizeAll(rgba.data());
  for (int id = 0; id < 4; ++id)
  {
    const auto expected = schema.color(static_cast<std::uint8_t>(id));
    const auto got = colorOf(rgba, id);
    EXPECT_EQ(got[0], expected[0]);
    EXPECT_EQ(got[1], expected[1]);
    EXPECT_EQ(got[2], expected[2]);
    EXPECT_EQ(got[3], 255);
  }
  const auto grey = colorOf(rgba, 4);
  EXPECT_EQ(grey[0], grey[1]);
  EXPECT_EQ(grey[1], grey[2]);
  EXPECT_GT(grey[0], 100) << "unlabelled stays visible on the dark background";
}

TEST(PointColorizer, HiddenClassesGetZeroAlphaInEveryMode)
{
  PointCloud cloud = makeCloud(4);
  cloud.ensureLabels();
  const std::uint8_t labels[] = { 0, 1, 1, 2 };
  std::copy(labels, labels + 4, cloud.labels());
  PointColorizer colorizer(cloud, ClassSchema::bridge4());
  std::bitset<256> hidden;
  hidden.set(1);
  colorizer.setHiddenClasses(hidden);
  for (ColorMode mode : { ColorMode::Class, ColorMode::Elevation })
  {
    colorizer.setMode(mode);
    std::vector<std::uint8_t> rgba(16, 9);
    colorizer.colorizeAll(rgba.data());
    EXPECT_EQ(rgba[3], 255);
    EXPECT_EQ(rgba[7], 0);
    EXPECT_EQ(rgba[11], 0);
    EXPECT_EQ(rgba[15], 255);
  }
}

TEST(PointColorizer, SixteenBitRgbIsScaledAndEightBitKept)
{
  PointCloud cloud = makeCloud(2);
  for (const char* name : { "red", "green", "blue" })
  {
    auto* c = cloud.addColumn(name, ScalarType::UInt16).as<std::uint16_t>();
    c[0] = 65535;
    c[1] = 32896; // 128 * 257
  }
  PointColorizer wide(cloud, ClassSchema::bridge4());
  EXPECT_EQ(wide.defaultMode(), ColorMode::Rgb);
  std::vector<std::uint8_t> rgba(8);
  wide.colorizeAll(rgba.data());
  EXPECT_EQ(rgba[0], 255);
  EXPECT_EQ(rgba[4], 128);

  PointCloud narrow = makeCloud(1);
  for (const char* name : { "red", "green", "blue" })
    narrow.addColumn(name, ScalarType::UInt8).as<std::uint8_t>()[0] = 200;
  PointColorizer eight(narrow, ClassSchema::bridge4());
  std::vector<std::uint8_t> one(4);
  eight.colorizeAll(one.data());
  EXPECT_EQ(one[0], 200);
}

TEST(PointColorizer, ElevationRampRunsFromLowToHighAndIgnoresOutliers)
{
  PointCloud cloud = makeCloud(10'000);
  cloud.xyz()[3 * 9999 + 2] = 1e6f; // one spike must not flatten the ramp
  PointColorizer colorizer(cloud, ClassSchema::bridge4());
  EXPECT_EQ(colorizer.defaultMode(), ColorMode::Elevation);
  EXPECT_LT(colorizer.elevationRange().second, 10'001);
  std::vector<std::uint8_t> rgba(4 * 10'000);
  colorizer.colorizeAll(rgba.data());
  const auto low = colorOf(rgba, 100);
  const auto mid = colorOf(rgba, 5000);
  const auto high = colorOf(rgba, 9900);
  const int lowSum = low[0] + low[1] + low[2];
  const int midSum = mid[0] + mid[1] + mid[2];
  const int highSum = high[0] + high[1] + high[2];
  EXPECT_LT(lowSum, midSum);
  EXPECT_LT(midSum, highSum) << "brightness grows with elevation on the ramp";
}

TEST(PointColorizer, RecolouringListedPointsTouchesOnlyThem)
{
  PointCloud cloud = makeCloud(6);
  cloud.ensureLabels();
  std::fill(cloud.labels(), cloud.labels() + 6, 0);
  const ClassSchema& schema = ClassSchema::bridge4();
  PointColorizer colorizer(cloud, schema);
  colorizer.setMode(ColorMode::Class);
  std::vector<std::uint8_t> rgba(24);
  colorizer.colorizeAll(rgba.data());
  const auto before = rgba;
  cloud.labels()[1] = 3;
  cloud.labels()[4] = 3;
  cloud.labels()[5] = 3; // changed but not listed: keeps its old colour until recoloured
  const std::uint32_t touched[] = { 4, 1 };
  colorizer.colorizePoints(rgba.data(), touched, 2);
  const auto parapet = schema.color(3);
  for (std::size_t i : { 1u, 4u })
    EXPECT_EQ(rgba[4 * i], parapet[0]);
  for (std::size_t i : { 0u, 2u, 3u, 5u })
    EXPECT_EQ(colorOf(rgba, i), colorOf(before, i));
}

TEST(PointColorizer, IntensityNeedsAnIntensityColumn)
{
  PointCloud cloud = makeCloud(100);
  PointColorizer without(cloud, ClassSchema::bridge4());
  EXPECT_FALSE(without.isAvailable(ColorMode::Intensity));
  EXPECT_FALSE(without.isAvailable(ColorMode::Class));
  auto* intensity = cloud.addColumn("Intensity", ScalarType::Float32).as<float>();
  for (int i = 0; i < 100; ++i)
    intensity[i] = static_cast<float>(i);
  PointColorizer with(cloud, ClassSchema::bridge4());
  EXPECT_TRUE(with.isAvailable(ColorMode::Intensity));
  EXPECT_EQ(with.defaultMode(), ColorMode::Intensity);
  with.setMode(ColorMode::Intensity);
  std::vector<std::uint8_t> rgba(400);
  with.colorizeAll(rgba.data());
  EXPECT_LT(rgba[4 * 2], rgba[4 * 97]);
  EXPECT_EQ(rgba[4 * 50], rgba[4 * 50 + 1]) << "intensity is a grey ramp";
}

} // namespace
} // namespace trestle::widgets
