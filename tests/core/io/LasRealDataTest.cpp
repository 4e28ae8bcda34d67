// The LAS and LAZ reader on real files: PDAL's test data (../shared/data/real/pdal) and LAZ files
// with their decoded LAS beside them (../shared/data/real/laz, airborne-bridges).
#include "CloudCompare.h"
#include "LasTestUtil.h"
#include "core/io/CloudFormat.h"
#include "core/io/CloudIO.h"
#include "core/io/LasIO.h"
#include "core/util/Error.h"

#include <algorithm>
#include <cstring>
#include <gtest/gtest.h>
#include <set>
#include <tuple>

namespace trestle
{
namespace
{
const std::filesystem::path kShared = TRESTLE_SHARED_DATA;

#define REQUIRE_SHARED(relative)                                                                   \
  if (!std::filesystem::exists(kShared / (relative)))                                              \
  GTEST_SKIP() << "shared test data not found: " << (kShared / (relative))

TEST(LasRealData, AutzenLas12Format3AndLas14Format7GiveTheSameCoordinates)
{
  REQUIRE_SHARED("pdal/autzen_trim_7.las");
  const PointCloud a = readCloud(kShared / "pdal/autzen_trim.las");
  const PointCloud b = readCloud(kShared / "pdal/autzen_trim_7.las");
  EXPECT_EQ(a.metadata().at("las.version"), "1.2");
  EXPECT_EQ(a.metadata().at("las.point_format"), "3");
  EXPECT_EQ(b.metadata().at("las.version"), "1.4");
  EXPECT_EQ(b.metadata().at("las.point_format"), "7");
  ASSERT_EQ(a.size(), 110000u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const auto p = a.worldPosition(i), q = b.worldPosition(i);
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(p[k], q[k], 0.001) << "point " << i << " axis " << k;
  }
}

TEST(LasRealData, AutzenCoordinatesMatchTheStoredIntegers)
{
  REQUIRE_SHARED("pdal/autzen_trim.las");
  const auto file = kShared / "pdal/autzen_trim.las";
  const PointCloud cloud = readCloud(file);
  const auto raw = test::rawLasWorld(file);
  ASSERT_EQ(raw.size(), cloud.size());
  for (std::size_t i = 0; i < raw.size(); ++i)
  {
    const auto p = cloud.worldPosition(i);
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(p[k], raw[i][k], 0.001) << "point " << i;
  }
}

TEST(LasRealData, AutzenHasTheStandardFieldsAndClassesAsLabels)
{
  REQUIRE_SHARED("pdal/autzen_trim.las");
  const PointCloud cloud = readCloud(kShared / "pdal/autzen_trim.las");
  for (const char* name : { "intensity",
                            "return_number",
                            "number_of_returns",
                            "gps_time",
                            "red",
                            "green",
                            "blue",
                            "point_source_id",
                            "scan_angle_rank",
                            "classification_flags" })
    EXPECT_NE(cloud.findColumn(name), nullptr) << name;
  EXPECT_EQ(cloud.findColumn("gps_time")->type(), ScalarType::Float64);
  EXPECT_EQ(cloud.findColumn("intensity")->type(), ScalarType::UInt16);
  ASSERT_TRUE(cloud.hasLabels());
  std::set<int> classes(cloud.labels(), cloud.labels() + cloud.size());
  EXPECT_GE(classes.size(), 2u); // ASPRS ground, vegetation, ... kept as raw codes
  EXPECT_TRUE(std::all_of(classes.begin(), classes.end(), [](int c) { return c < 32; }));
  EXPECT_FALSE(cloud.metadata().at("las.wkt").empty());
}

TEST(LasRealData, ExtraBytesBecomeNamedTypedColumns)
{
  REQUIRE_SHARED("pdal/extrabytes.las");
  const PointCloud cloud = readCloud(kShared / "pdal/extrabytes.las");
  ASSERT_EQ(cloud.size(), 1065u);
  struct Expect
  {
    const char* name;
    ScalarType type;
  };
  for (const auto& e : { Expect{ "Colors_0", ScalarType::UInt16 },
                         Expect{ "Colors_2", ScalarType::UInt16 },
                         Expect{ "Flags_0", ScalarType::Int8 },
                         Expect{ "Flags_1", ScalarType::Int8 },
                         Expect{ "Intensity", ScalarType::UInt32 },
                         Expect{ "Time", ScalarType::UInt64 },
                         Expect{ "Reserved_6", ScalarType::UInt8 } })
  {
    const Column* c = cloud.findColumn(e.name);
    ASSERT_NE(c, nullptr) << e.name;
    EXPECT_EQ(c->type(), e.type) << e.name;
  }
  // The extra "Intensity" carries the same values as the standard one in this sample.
  const Column* a = cloud.findColumn("Intensity");
  const Column* b = cloud.findColumn("intensity");
  for (std::size_t i = 0; i < cloud.size(); ++i)
    ASSERT_EQ(a->get(i), b->get(i)) << "point " << i;
}

TEST(LasRealData, ExtraBytesSurviveLasToLas)
{
  REQUIRE_SHARED("pdal/extrabytes.las");
  test::TempDir dir;
  const PointCloud a = readCloud(kShared / "pdal/extrabytes.las");
  writeCloud(a, dir / "copy.las");
  const PointCloud b = readCloud(dir / "copy.las");
  ASSERT_EQ(b.size(), a.size());
  ASSERT_EQ(b.columns().size(), a.columns().size());
  for (const Column& c : a.columns())
  {
    const Column* d = b.findColumn(c.name());
    ASSERT_NE(d, nullptr) << c.name();
    EXPECT_EQ(d->type(), c.type()) << c.name();
    for (std::size_t i = 0; i < c.size(); ++i)
      ASSERT_EQ(d->get(i), c.get(i)) << c.name();
  }
}

TEST(LasRealData, CoordinateSystemRecordsSurviveLasToLas)
{
  REQUIRE_SHARED("pdal/autzen_trim.las");
  test::TempDir dir;
  const PointCloud a = readCloud(kShared / "pdal/autzen_trim.las");
  const auto& m = a.metadata();
  ASSERT_TRUE(m.count("las.vlr.LASF_Projection.34735")); // GeoTIFF keys
  ASSERT_TRUE(m.count("las.vlr.LASF_Projection.2112"));  // WKT
  writeCloud(a, dir / "copy.las");
  const PointCloud b = readCloud(dir / "copy.las");
  for (const char* key : { "las.vlr.LASF_Projection.34735",
                           "las.vlr.LASF_Projection.34736",
                           "las.vlr.LASF_Projection.34737",
                           "las.vlr.LASF_Projection.2112",
                           "las.wkt" })
  {
    ASSERT_TRUE(b.metadata().count(key)) << key;
    EXPECT_EQ(b.metadata().at(key), m.at(key)) << key;
  }
}

TEST(LasRealData, GeographicCoordinatesStayDistinctInFloat)
{
  REQUIRE_SHARED("pdal/epsg_4326.las");
  const auto file = kShared / "pdal/epsg_4326.las";
  const PointCloud cloud = readCloud(file);
  const auto raw = test::rawLasWorld(file);
  ASSERT_EQ(cloud.size(), raw.size());
  std::set<std::tuple<double, double, double>> stored, loaded;
  for (std::size_t i = 0; i < raw.size(); ++i)
  {
    stored.insert({ raw[i][0], raw[i][1], raw[i][2] });
    const float* p = cloud.xyz() + 3 * i;
    loaded.insert({ p[0], p[1], p[2] });
    const auto w = cloud.worldPosition(i);
    ASSERT_NEAR(w[0], raw[i][0], 1e-7) << "point " << i; // degrees: 1e-7 is about 1 cm
    ASSERT_NEAR(w[1], raw[i][1], 1e-7) << "point " << i;
  }
  EXPECT_EQ(loaded.size(), stored.size());
}

TEST(LasRealData, EveryPdalSampleLoadsWithItsHeaderPointCount)
{
  REQUIRE_SHARED("pdal");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kShared / "pdal"))
  {
    if (entry.path().extension() != ".las")
      continue;
    ++files;
    SCOPED_TRACE(entry.path().filename().string());
    const auto raw = test::rawLasWorld(entry.path());
    PointCloud cloud;
    ASSERT_NO_THROW(cloud = readCloud(entry.path()));
    ASSERT_EQ(cloud.size(), raw.size());
    const auto last = cloud.worldPosition(cloud.size() - 1);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(last[k], raw.back()[k], 0.001);
  }
  EXPECT_GE(files, 10);
}

TEST(LasRealData, LazDecodesToExactlyThePointsOfThePlainLas)
{
  // Each .laz as published, and its points decoded once by a reference decoder into the .las.
  const std::pair<const char*, const char*> pairs[] = {
    { "laz/autzen_trim.laz", "pdal/autzen_trim.las" },                     // LAS 1.2, format 3
    { "airborne-bridges/ahn3-delft-1.laz", "airborne-bridges/ahn3-delft-1.las" }, // 1.2, format 1
    { "airborne-bridges/ahn3-delft-2.laz", "airborne-bridges/ahn3-delft-2.las" },
    { "airborne-bridges/ign-0299.laz", "airborne-bridges/ign-0299.las" }, // LAS 1.4, format 6
  };
  int compared = 0;
  for (const auto& [laz, las] : pairs)
  {
    if (!std::filesystem::exists(kShared / laz) || !std::filesystem::exists(kShared / las))
      continue;
    SCOPED_TRACE(laz);
    EXPECT_EQ(detectFormat(kShared / laz), CloudFormat::Laz);
    const PointCloud a = readCloud(kShared / laz);
    const PointCloud b = readCloud(kShared / las);
    EXPECT_EQ(a.metadata().at("las.point_format"), b.metadata().at("las.point_format"));
    EXPECT_NE(a.metadata().at("laz.compressor").find("LASzip"), std::string::npos);
    test::expectSameCloud(a, b);
    ++compared;
  }
  if (compared == 0)
    GTEST_SKIP() << "shared LAZ data not found under " << kShared;
}

TEST(LasRealData, LazNamedLasIsStillDecoded)
{
  REQUIRE_SHARED("laz/autzen_trim.laz");
  test::TempDir dir;
  const auto copy = dir / "looks_plain.las";
  std::filesystem::copy_file(kShared / "laz/autzen_trim.laz", copy);
  EXPECT_EQ(detectFormat(copy), CloudFormat::Laz);
  // The header's compression bit decides, not the name: compressed bytes are never read as points.
  test::expectSameCloud(readLas(copy), readLas(kShared / "pdal/autzen_trim.las"));
}

} // namespace
} // namespace trestle
