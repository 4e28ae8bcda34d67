#include "core/cloud/PointCloud.h"
#include "core/geometry/VoxelGrid.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace trestle;

namespace
{

PointCloud cloudOf(const std::vector<std::array<float, 3>>& points)
{
  PointCloud c;
  c.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int a = 0; a < 3; ++a)
      c.xyz()[3 * i + a] = points[i][a];
  return c;
}

} // namespace

TEST(VoxelGrid, GroupsPointsOfOneCellAndAveragesThem)
{
  PointCloud c = cloudOf({ { 0.01f, 0.01f, 0.01f }, { 0.03f, 0.01f, 0.01f }, { 1.01f, 0, 0 },
    { 0.02f, 0.04f, 0.02f } });
  c.ensureLabels();
  c.labels()[0] = 1;
  c.labels()[1] = 1;
  c.labels()[2] = 3;
  c.labels()[3] = kUnlabelled;
  const VoxelSet v = voxelize(c, 0.05);
  ASSERT_EQ(v.count, 2u);
  EXPECT_EQ(v.pointToVoxel[0], v.pointToVoxel[1]);
  EXPECT_EQ(v.pointToVoxel[0], v.pointToVoxel[3]);
  EXPECT_NE(v.pointToVoxel[0], v.pointToVoxel[2]);
  const std::uint32_t a = v.pointToVoxel[0];
  EXPECT_EQ(v.pointCount[a], 3u);
  EXPECT_NEAR(v.xyz[3 * a], 0.02f, 1e-6);
  EXPECT_NEAR(v.xyz[3 * a + 1], 0.02f, 1e-6);
  ASSERT_EQ(v.classCount, 4);
  EXPECT_EQ(v.labelHistogram[a * 5 + 1], 2u);
  EXPECT_EQ(v.labelHistogram[a * 5 + 4], 1u); // unlabelled bin
  EXPECT_EQ(v.labelHistogram[v.pointToVoxel[2] * 5 + 3], 1u);
}

TEST(VoxelGrid, NumbersVoxelsInMortonOrder)
{
  // Cells (0,0,0) (1,0,0) (0,1,0) (1,1,0) (0,0,1) in Morton order whatever the input order.
  PointCloud c = cloudOf({ { 0.5f, 0.5f, 1.5f }, { 1.5f, 1.5f, 0.5f }, { 0.5f, 1.5f, 0.5f },
    { 1.5f, 0.5f, 0.5f }, { 0.5f, 0.5f, 0.5f } });
  const VoxelSet v = voxelize(c, 1.0);
  ASSERT_EQ(v.count, 5u);
  EXPECT_EQ(v.pointToVoxel[4], 0u);
  EXPECT_EQ(v.pointToVoxel[3], 1u);
  EXPECT_EQ(v.pointToVoxel[2], 2u);
  EXPECT_EQ(v.pointToVoxel[1], 3u);
  EXPECT_EQ(v.pointToVoxel[0], 4u);
}

TEST(VoxelGrid, NormalisesIntensityAndSkipsNaN)
{
  PointCloud c = cloudOf({ { 0, 0, 0 }, { 0.01f, 0, 0 }, { 2, 0, 0 } });
  Column& col = c.addColumn("Intensity", ScalarType::Float32);
  col.as<float>()[0] = 10;
  col.as<float>()[1] = std::numeric_limits<float>::quiet_NaN();
  col.as<float>()[2] = 30;
  const VoxelSet v = voxelize(c, 0.05);
  EXPECT_FLOAT_EQ(v.intensity[v.pointToVoxel[0]], 0.f);
  EXPECT_FLOAT_EQ(v.intensity[v.pointToVoxel[2]], 1.f);
}

TEST(VoxelGrid, IntensityIsARankUnchangedByTheSensorsScale)
{
  // Ten voxels of intensities 0..9 and one saturated return: min-max would squeeze the ten into
  // [0, 0.0002]; as ranks they stay spread evenly, and rescaling the column (8-bit vs 16-bit)
  // changes nothing.
  std::vector<std::array<float, 3>> points;
  for (int i = 0; i < 11; ++i)
    points.push_back({ static_cast<float>(i), 0, 0 });
  PointCloud c = cloudOf(points);
  PointCloud scaled = cloudOf(points);
  float* a = c.addColumn("intensity", ScalarType::Float32).as<float>();
  float* b = scaled.addColumn("scalar_Intensity", ScalarType::Float32).as<float>();
  for (int i = 0; i < 10; ++i)
  {
    a[i] = static_cast<float>(i);
    b[i] = 257.0f * static_cast<float>(i) + 3.0f;
  }
  a[10] = 65535.0f;
  b[10] = 65535.0f * 300.0f;
  const VoxelSet v = voxelize(c, 0.5);
  const VoxelSet w = voxelize(scaled, 0.5);
  ASSERT_EQ(v.count, 11u);
  for (int i = 0; i < 11; ++i)
  {
    const float q = v.intensity[v.pointToVoxel[i]];
    EXPECT_NEAR(q, i / 10.0f, 1e-6) << i;
    EXPECT_FLOAT_EQ(w.intensity[w.pointToVoxel[i]], q) << i;
  }
}

TEST(VoxelGrid, ThinsToThePointNearestEachCellCentre)
{
  // Cell [0, 1)^3 holds three points, the second nearest its centre; cell x in [2, 3) one point.
  PointCloud c = cloudOf({ { 0.1f, 0.1f, 0.1f }, { 0.45f, 0.55f, 0.5f }, { 0.9f, 0.5f, 0.5f },
    { 2.2f, 0.1f, 0.1f } });
  c.ensureLabels();
  for (int i = 0; i < 4; ++i)
    c.labels()[i] = static_cast<std::uint8_t>(i);
  const std::vector<std::uint32_t> kept = thinToVoxel(c, 1.0);
  ASSERT_EQ(kept, (std::vector<std::uint32_t>{ 1, 3 }));
  const PointCloud thin = c.subset(kept);
  ASSERT_EQ(thin.size(), 2u);
  EXPECT_FLOAT_EQ(thin.xyz()[3], 2.2f);
  EXPECT_EQ(thin.labels()[0], 1);
  EXPECT_EQ(thin.labels()[1], 3);
  EXPECT_THROW(thinToVoxel(c, 0.0), Error);
}

TEST(VoxelGrid, RefusesUnusableInput)
{
  EXPECT_THROW(voxelize(PointCloud{}, 0.05), Error);
  PointCloud nan = cloudOf({ { 0, 0, 0 }, { std::nanf(""), 0, 0 } });
  EXPECT_THROW(voxelize(nan, 0.05), Error);
  PointCloud ok = cloudOf({ { 0, 0, 0 } });
  EXPECT_THROW(voxelize(ok, 0.0), Error);
  EXPECT_THROW(voxelize(ok, -1.0), Error);
  // 200 km at 5 cm needs 4 M cells per axis: refused with the smallest usable size.
  PointCloud wide = cloudOf({ { 0, 0, 0 }, { 200000.f, 0, 0 } });
  try
  {
    voxelize(wide, 0.05);
    FAIL() << "expected an error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("voxel size of at least"), std::string::npos) << e.what();
  }
}

TEST(VoxelGrid, HandlesACloudHundredKilometresWide)
{
  PointCloud wide = cloudOf({ { 0, 0, 0 }, { 0.01f, 0, 0 }, { 100000.f, 5, 0 } });
  const VoxelSet v = voxelize(wide, 0.05);
  EXPECT_EQ(v.count, 2u);
  EXPECT_NEAR(v.xyz[3 * v.pointToVoxel[2]], 100000.f, 0.01);
}

TEST(VoxelGrid, IdenticalPointsMakeOneVoxel)
{
  PointCloud c = cloudOf(std::vector<std::array<float, 3>>(1000, { 3, 4, 5 }));
  const VoxelSet v = voxelize(c, 0.05);
  EXPECT_EQ(v.count, 1u);
  EXPECT_EQ(v.pointCount[0], 1000u);
}
