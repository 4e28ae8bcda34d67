// PCD round trips through PCL in all three encodings, and clouds written by PCL itself.
#include "LasTestUtil.h"
#include "core/io/CloudIO.h"
#include "core/io/PcdIO.h"
#include "core/util/Error.h"

#include <fstream>
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

namespace trestle
{
namespace
{
PointCloud makeCloud(std::size_t n, std::array<double, 3> origin)
{
  PointCloud cloud;
  cloud.resize(n);
  cloud.setOrigin(origin);
  for (std::size_t i = 0; i < 3 * n; ++i)
    cloud.xyz()[i] = static_cast<float>(i % 977) * 0.37f - 100.0f;
  // Add every column first: a reference taken earlier dies when the column list grows.
  cloud.addColumn("intensity", ScalarType::Float32);
  cloud.addColumn("ring", ScalarType::UInt16);
  cloud.addColumn("timestamp", ScalarType::Float64);
  cloud.addColumn("segment", ScalarType::Int32);
  for (const char* c : { "red", "green", "blue" })
    cloud.addColumn(c, ScalarType::UInt8);
  Column& intensity = *cloud.findColumn("intensity");
  Column& ring = *cloud.findColumn("ring");
  Column& time = *cloud.findColumn("timestamp");
  Column& id = *cloud.findColumn("segment");
  for (std::size_t i = 0; i < n; ++i)
  {
    intensity.set(i, 0.125 * static_cast<double>(i));
    ring.set(i, static_cast<double>(i % 16));
    time.set(i, 1.6e9 + 1e-6 * static_cast<double>(i));
    id.set(i, -static_cast<double>(i));
    cloud.findColumn("red")->set(i, static_cast<double>(i % 256));
    cloud.findColumn("green")->set(i, static_cast<double>((i * 7) % 256));
    cloud.findColumn("blue")->set(i, static_cast<double>((i * 13) % 256));
  }
  cloud.ensureLabels();
  for (std::size_t i = 0; i < n; ++i)
    cloud.labels()[i] = i % 5 == 4 ? kUnlabelled : static_cast<std::uint8_t>(i % 4);
  cloud.setLabelOrigin({ "label", ScalarType::UInt32 });
  return cloud;
}

class PcdEncodingRoundTrip : public ::testing::TestWithParam<PcdEncoding>
{
};

TEST_P(PcdEncodingRoundTrip, KeepsEveryColumnLabelsAndCoordinates)
{
  test::TempDir dir;
  const auto file = dir / "cloud.pcd";
  const PointCloud original = makeCloud(2000, { 0, 0, 0 });
  WriteOptions options;
  options.pcd = GetParam();
  writeCloud(original, file, options);
  const PointCloud back = readCloud(file);
  ASSERT_EQ(back.size(), original.size());
  const char* names[] = { "binary", "binary_compressed", "ascii" };
  EXPECT_EQ(back.metadata().at("pcd.encoding"), names[static_cast<int>(GetParam())]);
  for (std::size_t i = 0; i < 3 * original.size(); ++i)
    ASSERT_EQ(back.xyz()[i], original.xyz()[i]) << i;
  ASSERT_TRUE(back.hasLabels());
  EXPECT_EQ(back.labelOrigin().name, "label");
  EXPECT_EQ(back.labelOrigin().type, ScalarType::UInt32);
  for (std::size_t i = 0; i < original.size(); ++i)
    ASSERT_EQ(back.labels()[i], original.labels()[i]) << i;
  ASSERT_EQ(back.columns().size(), original.columns().size());
  for (const Column& c : original.columns())
  {
    const Column* d = back.findColumn(c.name());
    ASSERT_NE(d, nullptr) << c.name();
    EXPECT_EQ(d->type(), c.type()) << c.name();
    for (std::size_t i = 0; i < c.size(); ++i)
      ASSERT_EQ(d->get(i), c.get(i)) << c.name() << " point " << i;
  }
}

std::string encodingTestName(const ::testing::TestParamInfo<PcdEncoding>& info)
{
  static const char* const kNames[] = { "Binary", "BinaryCompressed", "Ascii" };
  return kNames[static_cast<int>(info.param)];
}

INSTANTIATE_TEST_SUITE_P(Encodings,
                         PcdEncodingRoundTrip,
                         ::testing::Values(PcdEncoding::Binary,
                                           PcdEncoding::BinaryCompressed,
                                           PcdEncoding::Ascii),
                         encodingTestName);

class PcdMillimetre : public ::testing::TestWithParam<PcdEncoding>
{
};

TEST_P(PcdMillimetre, GeoreferencedPointSurvives)
{
  test::TempDir dir;
  PointCloud cloud;
  cloud.resize(2);
  cloud.setOrigin({ 352000.0, 4132000.0, 0.0 });
  const double want[3] = { 352134.123, 4132345.456, 45.789 };
  for (int k = 0; k < 3; ++k)
  {
    cloud.xyz()[k] = static_cast<float>(want[k] - cloud.origin()[k]);
    cloud.xyz()[3 + k] = 0.0f;
  }
  WriteOptions options;
  options.pcd = GetParam();
  writeCloud(cloud, dir / "p.pcd", options);
  const PointCloud back = readCloud(dir / "p.pcd");
  ASSERT_EQ(back.size(), 2u);
  const auto p = back.worldPosition(0);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p[k], want[k], 0.001) << k;
}

INSTANTIATE_TEST_SUITE_P(Encodings,
                         PcdMillimetre,
                         ::testing::Values(PcdEncoding::Binary,
                                           PcdEncoding::BinaryCompressed,
                                           PcdEncoding::Ascii),
                         encodingTestName);

TEST(PcdRead, PclPointXYZRGBPackedColourBecomesChannels)
{
  test::TempDir dir;
  pcl::PointCloud<pcl::PointXYZRGB> pc;
  pcl::PointXYZRGB p;
  p.x = 1.5f;
  p.y = -2.0f;
  p.z = 3.25f;
  p.r = 10;
  p.g = 200;
  p.b = 255;
  pc.push_back(p);
  p.x = 4.0f;
  p.r = 0;
  pc.push_back(p);
  pcl::io::savePCDFileBinary((dir / "rgb.pcd").string(), pc);
  const PointCloud cloud = readCloud(dir / "rgb.pcd");
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_EQ(cloud.xyz()[0], 1.5f);
  EXPECT_EQ(cloud.xyz()[3], 4.0f);
  ASSERT_NE(cloud.findColumn("red"), nullptr);
  EXPECT_EQ(cloud.findColumn("red")->type(), ScalarType::UInt8);
  EXPECT_EQ(cloud.findColumn("red")->get(0), 10);
  EXPECT_EQ(cloud.findColumn("green")->get(0), 200);
  EXPECT_EQ(cloud.findColumn("blue")->get(0), 255);
  EXPECT_EQ(cloud.findColumn("red")->get(1), 0);
  EXPECT_EQ(cloud.findColumn("rgb"), nullptr);
}

TEST(PcdRead, FieldWithCountBecomesNumberedColumns)
{
  test::TempDir dir;
  std::ofstream(dir / "count.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z hist\nSIZE 4 4 4 2\n"
                                      "TYPE F F F U\nCOUNT 1 1 1 3\nWIDTH 2\nHEIGHT 1\n"
                                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
                                      "1 2 3 7 8 9\n4 5 6 10 11 12\n";
  const PointCloud cloud = readCloud(dir / "count.pcd");
  ASSERT_EQ(cloud.size(), 2u);
  for (int k = 0; k < 3; ++k)
  {
    const Column* c = cloud.findColumn("hist_" + std::to_string(k));
    ASSERT_NE(c, nullptr) << k;
    EXPECT_EQ(c->type(), ScalarType::UInt16);
    EXPECT_EQ(c->get(0), 7 + k);
    EXPECT_EQ(c->get(1), 10 + k);
  }
}

TEST(PcdRead, SixteenBitColoursStayUnpackedColumns)
{
  test::TempDir dir;
  PointCloud cloud;
  cloud.resize(1);
  std::fill(cloud.xyz(), cloud.xyz() + 3, 1.0f);
  for (const char* c : { "red", "green", "blue" })
    cloud.addColumn(c, ScalarType::UInt16).set(0, 40000);
  writeCloud(cloud, dir / "c16.pcd");
  const PointCloud back = readCloud(dir / "c16.pcd");
  ASSERT_NE(back.findColumn("green"), nullptr);
  EXPECT_EQ(back.findColumn("green")->type(), ScalarType::UInt16);
  EXPECT_EQ(back.findColumn("green")->get(0), 40000);
}

} // namespace
} // namespace trestle
