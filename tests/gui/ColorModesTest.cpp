// The colour modes of issue 6 §3 that PointColorizer computes on the CPU: prediction errors,
// confidence, superpoints of a level, and the partition's per-voxel features (or point columns
// of the same name).

#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"
#include "widgets/ColorModeText.h"
#include "widgets/PointColorizer.h"

#include <gtest/gtest.h>
#include <set>
#include <vector>

namespace trestle::widgets
{
namespace
{

std::array<std::uint8_t, 3> rgbOf(const std::vector<std::uint8_t>& rgba, std::size_t i)
{
  return { rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2] };
}

/// 8 points, 4 voxels (two points each), level 1 = {v0, v1} {v2, v3}, level 2 = one superpoint.
struct Fixture
{
  PointCloud cloud;
  Partition partition;
  Fixture()
  {
    cloud.resize(8);
    for (std::size_t i = 0; i < 8; ++i)
      cloud.xyz()[3 * i] = static_cast<float>(i);
    partition.cloudPointCount = 8;
    partition.voxels.count = 4;
    partition.voxels.pointToVoxel = { 0, 0, 1, 1, 2, 2, 3, 3 };
    partition.voxels.features.assign(4 * kVoxelFeatureCount, 0.0f);
    // Linearity 0, 1/3, 2/3, 1 over the voxels; elevation 0, 10, 20, 30 m.
    for (int v = 0; v < 4; ++v)
    {
      partition.voxels.features[v * kVoxelFeatureCount + int(VoxelFeature::Linearity)] = v / 3.0f;
      partition.voxels.features[v * kVoxelFeatureCount + int(VoxelFeature::Elevation)] = 10.0f * v;
    }
    PartitionLevel l1, l2;
    l1.count = 2;
    l1.parent = { 0, 0, 1, 1 };
    l2.count = 1;
    l2.parent = { 0, 0 };
    partition.levels = { l1, l2 };
  }
};

TEST(ColorModes, ErrorMarksLabelledPointsWhosePredictionDiffers)
{
  Fixture f;
  const std::uint8_t labels[] = { 0, 1, 2, 3, kUnlabelled, 0, 1, 2 };
  const std::uint8_t predicted[] = { 0, 2, 2, 0, 1, 0, 1, 3 };
  std::copy(labels, labels + 8, f.cloud.allocateLabels());
  std::copy(predicted, predicted + 8, f.cloud.allocatePrediction());
  PointColorizer colorizer(f.cloud, ClassSchema::bridge4());
  ASSERT_TRUE(colorizer.isAvailable(ColorMode::Error));
  colorizer.setMode(ColorMode::Error);
  std::vector<std::uint8_t> rgba(4 * 8);
  colorizer.colorizeAll(rgba.data());
  const auto correct = rgbOf(rgba, 0);
  const auto wrong = rgbOf(rgba, 1);
  EXPECT_NE(correct, wrong);
  EXPECT_GT(wrong[0], wrong[1] + 100) << "errors are red";
  const bool expectedWrong[] = { false, true, false, true, false, false, false, true };
  for (std::size_t i = 0; i < 8; ++i)
    EXPECT_EQ(rgbOf(rgba, i), expectedWrong[i] ? wrong : correct) << "point " << i;
}

TEST(ColorModes, ErrorNeedsLabelsAndPrediction)
{
  Fixture f;
  f.cloud.ensureLabels();
  PointColorizer colorizer(f.cloud, ClassSchema::bridge4());
  EXPECT_FALSE(colorizer.isAvailable(ColorMode::Error));
  EXPECT_FALSE(colorizer.isAvailable(ColorMode::Confidence));
  EXPECT_FALSE(colorizer.isAvailable(ColorMode::Superpoints));
  EXPECT_FALSE(colorizer.isAvailable(ColorMode::Linearity));
}

TEST(ColorModes, ConfidenceRunsFromRedToGreen)
{
  Fixture f;
  auto* confidence = f.cloud.addColumn("confidence", ScalarType::Float32).as<float>();
  for (int i = 0; i < 8; ++i)
    confidence[i] = i / 7.0f;
  PointColorizer colorizer(f.cloud, ClassSchema::bridge4());
  ASSERT_TRUE(colorizer.isAvailable(ColorMode::Confidence));
  colorizer.setMode(ColorMode::Confidence);
  std::vector<std::uint8_t> rgba(4 * 8);
  colorizer.colorizeAll(rgba.data());
  EXPECT_GT(rgbOf(rgba, 0)[0], rgbOf(rgba, 0)[1] + 100) << "unsure is red";
  EXPECT_GT(rgbOf(rgba, 7)[1], rgbOf(rgba, 7)[0] + 100) << "sure is green";
  for (int i = 1; i < 8; ++i)
    EXPECT_GE(int(rgbOf(rgba, i)[1]) - int(rgbOf(rgba, i)[0]),
              int(rgbOf(rgba, i - 1)[1]) - int(rgbOf(rgba, i - 1)[0]));
}

TEST(ColorModes, SuperpointsShareAColourAndNeighboursDiffer)
{
  Fixture f;
  SuperpointIndex index(f.partition);
  PointColorizer colorizer(f.cloud, ClassSchema::bridge4());
  colorizer.setPartition(&f.partition, &index);
  ASSERT_TRUE(colorizer.isAvailable(ColorMode::Superpoints));
  colorizer.setMode(ColorMode::Superpoints);
  colorizer.setSuperpointLevel(1);
  std::vector<std::uint8_t> rgba(4 * 8);
  colorizer.colorizeAll(rgba.data());
  for (int i = 1; i < 4; ++i)
    EXPECT_EQ(rgbOf(rgba, i), rgbOf(rgba, 0));
  for (int i = 5; i < 8; ++i)
    EXPECT_EQ(rgbOf(rgba, i), rgbOf(rgba, 4));
  EXPECT_NE(rgbOf(rgba, 0), rgbOf(rgba, 4));
  colorizer.setSuperpointLevel(2);
  colorizer.colorizeAll(rgba.data());
  EXPECT_EQ(rgbOf(rgba, 0), rgbOf(rgba, 7)) << "one superpoint at level 2";

  // Consecutive ids (adjacent superpoints often are) get clearly different colours.
  std::set<std::array<std::uint8_t, 3>> distinct;
  for (std::uint32_t id = 0; id < 64; ++id)
  {
    const auto a = PointColorizer::superpointColor(id), b = PointColorizer::superpointColor(id + 1);
    distinct.insert(a);
    EXPECT_GT(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]), 20)
      << "ids " << id << " and " << id + 1;
  }
  EXPECT_GT(distinct.size(), 60u);
}

TEST(ColorModes, FeaturesComeFromThePartitionsVoxels)
{
  Fixture f;
  PointColorizer colorizer(f.cloud, ClassSchema::bridge4());
  colorizer.setPartition(&f.partition, nullptr);
  ASSERT_TRUE(colorizer.isAvailable(ColorMode::Linearity));
  ASSERT_TRUE(colorizer.isAvailable(ColorMode::HeightAboveGround));
  colorizer.setMode(ColorMode::Linearity);
  std::vector<std::uint8_t> rgba(4 * 8);
  colorizer.colorizeAll(rgba.data());
  EXPECT_EQ(rgbOf(rgba, 0), rgbOf(rgba, 1)) << "points of a voxel share its feature";
  EXPECT_NE(rgbOf(rgba, 1), rgbOf(rgba, 2));
  const auto low = rgbOf(rgba, 0), high = rgbOf(rgba, 7);
  EXPECT_GT(high[0] + high[1], low[0] + low[1]) << "the ramp brightens towards 1";
  // A point column of the feature's name wins over the partition's voxels.
  auto* column = f.cloud.addColumn("linearity", ScalarType::Float32).as<float>();
  std::fill(column, column + 8, 1.0f);
  PointColorizer withColumn(f.cloud, ClassSchema::bridge4());
  withColumn.setPartition(&f.partition, nullptr);
  withColumn.setMode(ColorMode::Linearity);
  withColumn.colorizeAll(rgba.data());
  EXPECT_EQ(rgbOf(rgba, 0), high);
}

TEST(ColorModes, EveryModeHasATranslatableTitleAndKey)
{
  std::set<std::string> keys;
  for (ColorMode mode : kAllColorModes)
  {
    EXPECT_FALSE(ColorModeText::title(mode).isEmpty());
    EXPECT_FALSE(ColorModeText::toolTip(mode).isEmpty());
    keys.insert(colorModeKey(mode));
    EXPECT_EQ(parseColorMode(colorModeKey(mode)), mode);
  }
  EXPECT_EQ(keys.size(), std::size(kAllColorModes));
}

} // namespace
} // namespace trestle::widgets
