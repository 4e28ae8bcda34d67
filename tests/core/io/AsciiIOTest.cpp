#include "IoTestFiles.h"

#include "core/io/AsciiIO.h"
#include "core/io/CloudIO.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace trestle;
using trestle::test::ScratchDir;

namespace
{
std::string errorFor(const std::string& text, const std::string& name = "bad.txt")
{
  ScratchDir dir;
  const auto file = dir / name;
  test::writeText(file, text);
  try
  {
    PointCloud c = readCloud(file);
    ADD_FAILURE() << "no error; read " << c.size() << " points";
  }
  catch (const FileError& e)
  {
    EXPECT_EQ(e.file(), file);
    return e.problem();
  }
  return {};
}

bool mentions(const std::string& message, const std::string& word)
{
  return message.find(word) != std::string::npos;
}

const std::filesystem::path kData = std::filesystem::path(TRESTLE_SOURCE_DIR) / "tests" / "data";
} // namespace

TEST(AsciiReader, LoadsTheRealBridgePierScan)
{
  const std::filesystem::path file = std::filesystem::path(TRESTLE_SHARED_DATA) / "bridge-pier-tls" / "pier_1.txt";
  if (!std::filesystem::exists(file))
    GTEST_SKIP() << file << " is not here";
  const PointCloud c = readCloud(file);
  ASSERT_EQ(c.size(), 120636u);
  EXPECT_TRUE(c.columns().empty());
  // The file's first line: 1.521500 14.685000 -1.697200
  const auto p = c.worldPosition(0);
  EXPECT_NEAR(p[0], 1.5215, 1e-6);
  EXPECT_NEAR(p[1], 14.685, 1e-6);
  EXPECT_NEAR(p[2], -1.6972, 1e-6);
  EXPECT_EQ(c.metadata().at("ascii.delimiter"), "blank");
}

TEST(AsciiReader, ReadsCloudCompareExportsInEveryStyle)
{
  for (const char* name : { "cloudcompare-header-space.asc", "cloudcompare-header-count-comma.asc",
         "cloudcompare-semicolon.txt" })
  {
    SCOPED_TRACE(name);
    const PointCloud c = readCloud(kData / name);
    ASSERT_EQ(c.size(), 3u);
    EXPECT_DOUBLE_EQ(c.worldPosition(0)[0], 352134.125);
    EXPECT_DOUBLE_EQ(c.worldPosition(0)[1], 4132345.5);
    EXPECT_NEAR(c.worldPosition(0)[2], 45.789, 1e-5);
    EXPECT_DOUBLE_EQ(c.worldPosition(1)[0], 1.5);
    const bool headed = std::string(name).find("header") != std::string::npos;
    if (headed)
    {
      ASSERT_NE(c.findColumn("red"), nullptr);
      EXPECT_EQ(c.findColumn("red")->type(), ScalarType::UInt8);
      EXPECT_EQ(c.findColumn("red")->as<std::uint8_t>()[1], 255);
      EXPECT_EQ(c.findColumn("blue")->as<std::uint8_t>()[0], 30);
      ASSERT_NE(c.findColumn("intensity"), nullptr);
      EXPECT_EQ(c.findColumn("intensity")->type(), ScalarType::Float32);
      EXPECT_EQ(c.findColumn("intensity")->as<float>()[2], 0.125f);
      // CloudCompare's "Classification" (from scalar_Classification) becomes the class column.
      ASSERT_TRUE(c.hasLabels());
      EXPECT_EQ(c.labelOrigin().name, "Classification");
      EXPECT_EQ(c.labelOrigin().type, ScalarType::UInt8); // "1.000000000000" fits a uchar
      EXPECT_EQ(c.labels()[0], 1);
      EXPECT_EQ(c.labels()[2], 3);
    }
    else
    {
      ASSERT_EQ(c.columns().size(), 5u);
      EXPECT_EQ(c.columns()[0].name(), "scalar_field_1");
      EXPECT_EQ(c.columns()[4].as<float>()[1], 2.f);
    }
  }
}

TEST(AsciiReader, DetectsDelimitersAndPlainHeaders)
{
  const std::string rows[] = { "x\ty\tz\tgps_time\n1\t2\t3\t250000.123456\n4\t5\t6\t250000.5\n",
    "X,Y,Z,Intensity\n1, 2, 3, 7\n4, 5, 6, 8\n", "1;2;3;7\n4;5;6;8\n", "# comment\n\n1 2 3 7\n4   5 6 8\n\n" };
  for (const auto& text : rows)
  {
    SCOPED_TRACE(text);
    const PointCloud c = readAsciiBuffer(text.data(), text.size(), "t.txt");
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c.xyz()[3], 4.f);
    EXPECT_EQ(c.xyz()[5], 6.f);
    ASSERT_EQ(c.columns().size(), 1u);
    EXPECT_EQ(c.columns()[0].get(1), text[0] == 'x' ? 250000.5 : 8.0);
  }
  // gps_time needs double at the decimals it was written with; the rest stay float.
  const PointCloud c = readAsciiBuffer(rows[0].data(), rows[0].size(), "t.txt");
  EXPECT_EQ(c.columns()[0].type(), ScalarType::Float64);
  EXPECT_DOUBLE_EQ(c.columns()[0].get(0), 250000.123456);
  EXPECT_EQ(readAsciiBuffer(rows[1].data(), rows[1].size(), "t.csv").columns()[0].name(), "Intensity");
}

TEST(AsciiReader, XyzColumnsAreFoundByName)
{
  const std::string text = "//intensity,X,Y,Z\n0.5,1,2,3\n";
  const PointCloud c = readAsciiBuffer(text.data(), text.size(), "t.txt");
  EXPECT_EQ(c.xyz()[0], 1.f);
  EXPECT_EQ(c.xyz()[2], 3.f);
  EXPECT_EQ(c.columns()[0].name(), "intensity");
}

TEST(AsciiRoundTrip, GeoreferencedPointSurvivesToTheMillimetreWithColumnsAndLabels)
{
  PointCloud c;
  c.resize(3);
  c.setOrigin({ 352000.0, 4132000.0, 40.0 });
  const float local[9] = { 134.123f, 345.456f, 5.789f, 0, 0, 0, -10.5f, 3.25f, 1.f };
  std::copy(local, local + 9, c.xyz());
  Column& i = c.addColumn("intensity", ScalarType::Float32);
  i.as<float>()[0] = 0.1f;
  i.as<float>()[1] = 1e-7f;
  i.as<float>()[2] = 12345.678f;
  c.ensureLabels();
  c.labels()[0] = 2;
  c.ensurePrediction();
  c.prediction()[2] = 3;
  for (char d : { ' ', ',', ';', '\t' })
  {
    SCOPED_TRACE(std::string("delimiter ") + d);
    ScratchDir dir;
    WriteOptions wo;
    wo.asciiDelimiter = d;
    writeCloud(c, dir / "c.xyz", wo);
    const PointCloud back = readCloud(dir / "c.xyz");
    ASSERT_EQ(back.size(), 3u);
    EXPECT_NEAR(back.worldPosition(0)[0], 352134.123, 1e-3);
    EXPECT_NEAR(back.worldPosition(0)[1], 4132345.456, 1e-3);
    EXPECT_NEAR(back.worldPosition(0)[2], 45.789, 1e-3);
    EXPECT_NEAR(back.worldPosition(2)[0], 351989.5, 1e-3);
    ASSERT_NE(back.findColumn("intensity"), nullptr);
    EXPECT_EQ(back.findColumn("intensity")->as<float>()[0], 0.1f);
    EXPECT_EQ(back.findColumn("intensity")->as<float>()[1], 1e-7f);
    EXPECT_EQ(back.findColumn("intensity")->as<float>()[2], 12345.678f);
    ASSERT_TRUE(back.hasLabels());
    EXPECT_EQ(back.labels()[0], 2);
    EXPECT_EQ(back.labels()[1], kUnlabelled);
    ASSERT_TRUE(back.hasPrediction());
    EXPECT_EQ(back.prediction()[2], 3);
  }
}

TEST(AsciiRoundTrip, EmptyCloudWithHeaderReadsBackEmpty)
{
  PointCloud c;
  c.addColumn("intensity", ScalarType::Float32);
  ScratchDir dir;
  writeCloud(c, dir / "e.txt");
  const PointCloud back = readCloud(dir / "e.txt");
  EXPECT_EQ(back.size(), 0u);
  ASSERT_EQ(back.columns().size(), 1u);
  EXPECT_EQ(back.columns()[0].name(), "intensity");
}

TEST(AsciiBadInput, EachProblemIsNamed)
{
  EXPECT_TRUE(mentions(errorFor(""), "empty"));
  EXPECT_TRUE(mentions(errorFor("\n# only a comment\n\n"), "no points"));
  EXPECT_TRUE(mentions(errorFor("1 2\n3 4\n"), "at least 3"));
  std::string p = errorFor("1 2 3\n4 5 6\n7 8\n");
  EXPECT_TRUE(mentions(p, "row 3")) << p;
  p = errorFor("1 2 3\n4 5 six\n");
  EXPECT_TRUE(mentions(p, "row 2")) << p;
  EXPECT_TRUE(mentions(p, "not a number")) << p;
  p = errorFor("1,2,3\n4,5,6,7\n");
  EXPECT_TRUE(mentions(p, "more values")) << p;
  // A point count line that promises more than the file holds.
  p = errorFor("//X Y Z\n5\n1 2 3\n4 5 6\n");
  EXPECT_TRUE(mentions(p, "declares 5 points")) << p;
  EXPECT_TRUE(mentions(p, "truncated")) << p;
  EXPECT_TRUE(mentions(errorFor("1 2 3\nnan 5 6\n"), "NaN"));
  EXPECT_TRUE(mentions(errorFor("1 2 3\n4 inf 6\n"), "infinite"));
}

TEST(AsciiBadInput, GarbageAndDirectoriesAreRefused)
{
  std::mt19937 rng(5);
  std::string junk(4000, '\0');
  for (auto& ch : junk)
    ch = static_cast<char>(rng());
  EXPECT_TRUE(mentions(errorFor(junk), "binary")) << errorFor(junk);
  EXPECT_TRUE(mentions(errorFor("hello world again\n"), "no rows of numbers"));
  EXPECT_TRUE(mentions(errorFor("1 2 3\n4 5 \x01\n"), "row 2"));
  ScratchDir dir;
  std::filesystem::create_directories(dir / "cloud.xyz");
  EXPECT_THROW(readAscii(dir / "cloud.xyz"), FileError);
}
