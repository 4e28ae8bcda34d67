// LAS writer -> reader round trips: every point format the writer produces, extra bytes, labels,
// coordinates to the millimetre, and the writer's refusals.
#include "LasTestUtil.h"
#include "core/cloud/ClassSchema.h"
#include "core/io/CloudIO.h"
#include "core/io/LasIO.h"
#include "core/util/Error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <vector>

namespace trestle
{
namespace
{

/// A cloud of labels.size() points at (3i, 3i + 1, 3i + 2) carrying these labels.
PointCloud labelledCloud(const std::vector<std::uint8_t>& labels)
{
  PointCloud cloud;
  cloud.resize(labels.size());
  for (std::size_t i = 0; i < 3 * labels.size(); ++i)
    cloud.xyz()[i] = static_cast<float>(i);
  cloud.ensureLabels();
  std::copy(labels.begin(), labels.end(), cloud.labels());
  return cloud;
}
struct StandardColumn
{
  const char* name;
  ScalarType type;
  double max; ///< values are drawn from [0, max] (or [-max, max] for signed types)
};

/// The standard columns the reader produces for a point format, with their value ranges.
std::vector<StandardColumn> standardColumns(int format)
{
  std::vector<StandardColumn> c{ { "intensity", ScalarType::UInt16, 65535 } };
  if (format <= 5)
  {
    c.insert(c.end(),
             { { "return_number", ScalarType::UInt8, 7 },
               { "number_of_returns", ScalarType::UInt8, 7 },
               { "scan_direction_flag", ScalarType::UInt8, 1 },
               { "edge_of_flight_line", ScalarType::UInt8, 1 },
               { "classification_flags", ScalarType::UInt8, 7 },
               { "scan_angle_rank", ScalarType::Int8, 90 },
               { "user_data", ScalarType::UInt8, 255 },
               { "point_source_id", ScalarType::UInt16, 65535 } });
    if (format == 1 || format == 3)
      c.push_back({ "gps_time", ScalarType::Float64, 1e6 });
  }
  else
  {
    c.insert(c.end(),
             { { "return_number", ScalarType::UInt8, 15 },
               { "number_of_returns", ScalarType::UInt8, 15 },
               { "classification_flags", ScalarType::UInt8, 15 },
               { "scanner_channel", ScalarType::UInt8, 3 },
               { "scan_direction_flag", ScalarType::UInt8, 1 },
               { "edge_of_flight_line", ScalarType::UInt8, 1 },
               { "user_data", ScalarType::UInt8, 255 },
               { "scan_angle", ScalarType::Int16, 30000 },
               { "point_source_id", ScalarType::UInt16, 65535 },
               { "gps_time", ScalarType::Float64, 1e6 } });
  }
  if (format == 2 || format == 3 || format == 7 || format == 8)
    c.insert(c.end(),
             { { "red", ScalarType::UInt16, 65535 },
               { "green", ScalarType::UInt16, 65535 },
               { "blue", ScalarType::UInt16, 65535 } });
  if (format == 8)
    c.push_back({ "nir", ScalarType::UInt16, 65535 });
  return c;
}

void fillRandom(Column& column, double max, std::mt19937& rng)
{
  const bool isSigned = column.type() == ScalarType::Int8 || column.type() == ScalarType::Int16 ||
                        column.type() == ScalarType::Int32 || isFloating(column.type());
  std::uniform_real_distribution<double> u(isSigned ? -max : 0.0, max);
  for (std::size_t i = 0; i < column.size(); ++i)
    column.set(i, isFloating(column.type()) ? u(rng) : std::round(u(rng)));
}

/// A cloud with every standard column of `format`, three extra columns and labels 0-3.
PointCloud makeCloud(int format, std::size_t n)
{
  std::mt19937 rng(1234u + static_cast<unsigned>(format));
  PointCloud cloud;
  cloud.resize(n);
  cloud.setOrigin({ 500000.0, 4000000.0, 100.0 });
  std::uniform_real_distribution<float> pos(-200.0f, 200.0f);
  for (std::size_t i = 0; i < 3 * n; ++i)
    cloud.xyz()[i] = std::round(pos(rng) * 1000.0f) / 1000.0f;
  for (const auto& s : standardColumns(format))
    fillRandom(cloud.addColumn(s.name, s.type), s.max, rng);
  fillRandom(cloud.addColumn("reflectance", ScalarType::Float32), 50, rng);
  fillRandom(cloud.addColumn("segment_id", ScalarType::Int32), 1e9, rng);
  fillRandom(cloud.addColumn("range_m", ScalarType::Float64), 1e4, rng);
  cloud.ensureLabels();
  for (std::size_t i = 0; i < n; ++i)
    cloud.labels()[i] = static_cast<std::uint8_t>(i % 4);
  return cloud;
}

class LasFormatRoundTrip : public ::testing::TestWithParam<int>
{
};

TEST_P(LasFormatRoundTrip, KeepsEveryColumnLabelsAndCoordinates)
{
  const int format = GetParam();
  test::TempDir dir;
  const auto file = dir / "cloud.las";
  const PointCloud original = makeCloud(format, 3000);
  writeCloud(original, file);
  const PointCloud back = readCloud(file);

  ASSERT_EQ(back.size(), original.size());
  EXPECT_EQ(back.metadata().at("las.point_format"), std::to_string(format));
  EXPECT_EQ(back.metadata().at("las.version"), format >= 6 ? "1.4" : "1.2");
  ASSERT_TRUE(back.hasLabels());
  EXPECT_EQ(back.labelOrigin().name, "classification");
  for (std::size_t i = 0; i < original.size(); ++i)
    ASSERT_EQ(back.labels()[i], original.labels()[i]) << "point " << i;
  for (std::size_t i = 0; i < original.size(); ++i)
  {
    const auto a = original.worldPosition(i), b = back.worldPosition(i);
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(a[k], b[k], 0.0006) << "point " << i << " axis " << k;
  }
  EXPECT_EQ(back.columns().size(), original.columns().size());
  for (const Column& c : original.columns())
  {
    const Column* d = back.findColumn(c.name());
    ASSERT_NE(d, nullptr) << c.name();
    EXPECT_EQ(d->type(), c.type()) << c.name();
    for (std::size_t i = 0; i < c.size(); ++i)
      ASSERT_EQ(d->get(i), c.get(i)) << c.name() << " point " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(PointFormats,
                         LasFormatRoundTrip,
                         ::testing::Values(0, 1, 2, 3, 6, 7, 8),
                         [](const ::testing::TestParamInfo<int>& p)
                         { return "Format" + std::to_string(p.param); });

TEST(LasRoundTrip, GeoreferencedPointSurvivesToTheMillimetre)
{
  test::TempDir dir;
  PointCloud cloud;
  cloud.resize(2);
  cloud.setOrigin({ 352000.0, 4132000.0, 0.0 });
  const double want[2][3] = { { 352134.123, 4132345.456, 45.789 }, { 352200.0, 4132400.0, 50.0 } };
  for (int i = 0; i < 2; ++i)
    for (int k = 0; k < 3; ++k)
      cloud.xyz()[3 * i + k] = static_cast<float>(want[i][k] - cloud.origin()[k]);
  writeCloud(cloud, dir / "p.las");
  const PointCloud back = readCloud(dir / "p.las");
  ASSERT_EQ(back.size(), 2u);
  const auto p = back.worldPosition(0);
  EXPECT_NEAR(p[0], 352134.123, 0.001);
  EXPECT_NEAR(p[1], 4132345.456, 0.001);
  EXPECT_NEAR(p[2], 45.789, 0.001);
}

TEST(LasRoundTrip, LasToLasKeepsScaleOffsetAndExactIntegers)
{
  test::TempDir dir;
  PointCloud cloud = makeCloud(1, 500);
  cloud.metadata()["las.scale_x"] = "0.01";
  cloud.metadata()["las.scale_y"] = "0.01";
  cloud.metadata()["las.scale_z"] = "0.001";
  cloud.metadata()["las.offset_x"] = "500000";
  cloud.metadata()["las.offset_y"] = "4000000";
  cloud.metadata()["las.offset_z"] = "0";
  writeCloud(cloud, dir / "a.las");
  const PointCloud once = readCloud(dir / "a.las");
  EXPECT_EQ(once.metadata().at("las.scale_x"), "0.01");
  EXPECT_EQ(once.metadata().at("las.offset_y"), "4000000");
  writeCloud(once, dir / "b.las");
  const auto a = test::rawLasWorld(dir / "a.las");
  const auto b = test::rawLasWorld(dir / "b.las");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(a[i][k], b[i][k]) << "point " << i;
}

TEST(LasRoundTrip, UnlabelledPointsChooseAFormatThatHoldsClass255)
{
  test::TempDir dir;
  const std::uint8_t labels[4] = { 0, 3, kUnlabelled, 2 };
  const PointCloud cloud = labelledCloud({ labels, labels + 4 });
  writeCloud(cloud, dir / "l.las");
  const PointCloud back = readCloud(dir / "l.las");
  EXPECT_EQ(back.metadata().at("las.point_format"), "6");
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(back.labels()[i], labels[i]);
}

TEST(LasRoundTrip, PredictionAndEightBitColoursAreKept)
{
  test::TempDir dir;
  PointCloud cloud;
  cloud.resize(3);
  for (int i = 0; i < 9; ++i)
    cloud.xyz()[i] = 0.5f * static_cast<float>(i);
  for (const char* name : { "red", "green", "blue" })
  {
    Column& c = cloud.addColumn(name, ScalarType::UInt8);
    c.set(0, 0);
    c.set(1, 128);
    c.set(2, 255);
  }
  cloud.ensurePrediction();
  cloud.prediction()[1] = 2;
  writeCloud(cloud, dir / "c.las");
  const PointCloud back = readCloud(dir / "c.las");
  EXPECT_EQ(back.metadata().at("las.point_format"), "2");
  const Column* red = back.findColumn("red");
  ASSERT_NE(red, nullptr);
  EXPECT_EQ(red->type(), ScalarType::UInt16);
  EXPECT_EQ(red->get(1), 128 * 257);
  EXPECT_EQ(red->get(2), 65535);
  ASSERT_TRUE(back.hasPrediction());
  EXPECT_EQ(back.prediction()[1], 2);
  EXPECT_EQ(back.prediction()[0], kUnlabelled);
}

TEST(LasRoundTrip, WriterRefusesCoordinatesBeyondInt32WithClearMessage)
{
  test::TempDir dir;
  PointCloud cloud;
  cloud.resize(2);
  cloud.setOrigin({ 0, 0, 0 });
  float p[6] = { 0, 0, 0, 3.0e6f, 0, 0 };
  std::copy(p, p + 6, cloud.xyz());
  cloud.metadata()["las.scale_x"] = "0.0001"; // 3000 km at 0.1 mm needs 3e10 steps
  cloud.metadata()["las.offset_x"] = "0";
  try
  {
    writeCloud(cloud, dir / "big.las");
    FAIL() << "expected an error";
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("do not fit"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("big.las"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "big.las"));
}

TEST(LasRoundTrip, ExtraBytesScaleFromMetadataIsWrittenBack)
{
  test::TempDir dir;
  PointCloud cloud;
  cloud.resize(2);
  std::fill(cloud.xyz(), cloud.xyz() + 6, 1.0f);
  Column& a = cloud.addColumn("amplitude", ScalarType::UInt16);
  a.set(0, 10);
  a.set(1, 20);
  cloud.metadata()["las.extra_bytes.amplitude.scale"] = "0.25";
  writeCloud(cloud, dir / "e.las");
  const PointCloud back = readCloud(dir / "e.las");
  ASSERT_NE(back.findColumn("amplitude"), nullptr);
  EXPECT_EQ(back.findColumn("amplitude")->get(1), 20);
  EXPECT_EQ(back.metadata().at("las.extra_bytes.amplitude.scale"), "0.25");
}

TEST(LasRoundTrip, SchemaLasCodesComeBackAsClassIds)
{
  // What the GUI's LAS export writes: bridge4's codes (1, 64, 17, 65; 0 = unlabelled).
  test::TempDir dir;
  const ClassSchema& schema = ClassSchema::bridge4();
  const std::uint8_t ids[5] = { 0, 1, 2, 3, kUnlabelled };
  std::vector<std::uint8_t> codes;
  for (std::uint8_t id : ids)
    codes.push_back(schema.lasCode(id));
  const PointCloud cloud = labelledCloud(codes);
  writeCloud(cloud, dir / "codes.las");
  const PointCloud back = readCloud(dir / "codes.las");
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(back.labels()[i], ids[i]) << "point " << i;
  EXPECT_EQ(back.metadata().at("las.class_codes"), schema.name());
  // The raw reader leaves the codes alone.
  const PointCloud raw = readLas(dir / "codes.las");
  EXPECT_EQ(raw.findColumn("classification")->get(2), 17.0);
}

TEST(LasRoundTrip, RawAsprsCodesAndClassIdsAreNotRemapped)
{
  test::TempDir dir;
  // Ground 2 and vegetation 5 are not bridge4 codes; {0, 1} alone could be ids or codes, and
  // stays as ids.
  for (const std::vector<std::uint8_t>& labels :
    { std::vector<std::uint8_t>{ 1, 2, 5, 17 }, std::vector<std::uint8_t>{ 0, 1, 1, 0 } })
  {
    writeCloud(labelledCloud(labels), dir / "raw.las");
    const PointCloud back = readCloud(dir / "raw.las");
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(back.labels()[i], labels[i]);
    EXPECT_EQ(back.metadata().count("las.class_codes"), 0u);
  }
}

} // namespace
} // namespace trestle
