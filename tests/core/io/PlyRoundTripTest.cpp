#include "IoTestFiles.h"

#include "core/io/CloudIO.h"
#include "core/io/PlyIO.h"
#include "core/io/PlyWriter.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using namespace trestle;
using trestle::test::ScratchDir;

namespace
{
const ScalarType kAllTypes[] = { ScalarType::Int8, ScalarType::UInt8, ScalarType::Int16,
  ScalarType::UInt16, ScalarType::Int32, ScalarType::UInt32, ScalarType::Int64,
  ScalarType::UInt64, ScalarType::Float32, ScalarType::Float64 };

/// A cloud with one column of every type holding extremes and random values, labels, prediction.
PointCloud cloudWithEveryType(std::size_t n)
{
  PointCloud c;
  c.resize(n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-50.f, 50.f);
  for (std::size_t i = 0; i < 3 * n; ++i)
    c.xyz()[i] = u(rng);
  for (ScalarType t : kAllTypes)
  {
    Column& col = c.addColumn("f_" + std::string(scalarTypeName(t)), t);
    col.visit([&](auto* p) {
      using T = std::remove_pointer_t<decltype(p)>;
      for (std::size_t i = 0; i < n; ++i)
        p[i] = static_cast<T>(rng());
      p[0] = std::numeric_limits<T>::lowest();
      p[1] = std::numeric_limits<T>::max();
      if constexpr (std::is_floating_point_v<T>)
        p[2] = static_cast<T>(0.1); // needs shortest round-trip formatting in ASCII
    });
  }
  c.ensureLabels();
  c.ensurePrediction();
  for (std::size_t i = 0; i < n; ++i)
  {
    c.labels()[i] = static_cast<std::uint8_t>(i % 5 == 4 ? kUnlabelled : i % 4);
    c.prediction()[i] = static_cast<std::uint8_t>((i * 7) % 4);
  }
  return c;
}

void expectSameColumns(const PointCloud& a, const PointCloud& b)
{
  ASSERT_EQ(a.columns().size(), b.columns().size());
  for (const auto& ca : a.columns())
  {
    const Column* cb = b.findColumn(ca.name());
    ASSERT_NE(cb, nullptr) << ca.name();
    EXPECT_EQ(ca.type(), cb->type()) << ca.name();
    ASSERT_EQ(ca.bytes(), cb->bytes());
    EXPECT_EQ(std::memcmp(ca.data(), cb->data(), ca.bytes()), 0) << ca.name();
  }
}

std::string encodingName(PlyEncoding e)
{
  return e == PlyEncoding::Ascii ? "ascii"
    : e == PlyEncoding::BinaryBigEndian ? "binary_big_endian" : "binary_little_endian";
}
} // namespace

class PlyEncodingRoundTrip : public ::testing::TestWithParam<PlyEncoding>
{
};

TEST_P(PlyEncodingRoundTrip, KeepsEveryColumnTypeLabelsAndFloatCoordinatesExactly)
{
  ScratchDir dir;
  const PointCloud original = cloudWithEveryType(1000);
  WriteOptions wo;
  wo.ply = GetParam();
  writeCloud(original, dir / "c.ply", wo);
  const PointCloud back = readCloud(dir / "c.ply");
  ASSERT_EQ(back.size(), original.size());
  EXPECT_EQ(back.metadata().at("ply.format"), encodingName(GetParam()));
  EXPECT_EQ(std::memcmp(back.xyz(), original.xyz(), 3 * sizeof(float) * original.size()), 0);
  expectSameColumns(original, back);
  ASSERT_TRUE(back.hasLabels());
  ASSERT_TRUE(back.hasPrediction());
  EXPECT_EQ(back.labelOrigin().name, "class");
  EXPECT_EQ(std::memcmp(back.labels(), original.labels(), original.size()), 0);
  EXPECT_EQ(std::memcmp(back.prediction(), original.prediction(), original.size()), 0);
}

TEST_P(PlyEncodingRoundTrip, GeoreferencedPointSurvivesToTheMillimetre)
{
  ScratchDir dir;
  PointCloud c;
  c.resize(2);
  c.setOrigin({ 352000.0, 4132000.0, 40.0 });
  const float local[6] = { 134.123f, 345.456f, 5.789f, -20.5f, 10.25f, 1.0f };
  std::copy(local, local + 6, c.xyz());
  WriteOptions wo;
  wo.ply = GetParam();
  writeCloud(c, dir / "geo.ply", wo);
  EXPECT_NE(test::fileText(dir / "geo.ply").find("property double x"), std::string::npos);
  const PointCloud back = readCloud(dir / "geo.ply");
  const auto p = back.worldPosition(0);
  EXPECT_NEAR(p[0], 352134.123, 1e-3);
  EXPECT_NEAR(p[1], 4132345.456, 1e-3);
  EXPECT_NEAR(p[2], 45.789, 1e-3);
  // The reader picked an origin near the data, so local floats keep the millimetres.
  EXPECT_LT(std::fabs(back.xyz()[0]), 1000.f);
  EXPECT_EQ(back.metadata().at("ply.xyz_type"), "double");
  // ... and writing again keeps double (the source was double).
  writeCloud(back, dir / "again.ply", wo);
  const auto q = readCloud(dir / "again.ply").worldPosition(1);
  EXPECT_NEAR(q[0], 351979.5, 1e-3);
  EXPECT_NEAR(q[1], 4132010.25, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Encodings, PlyEncodingRoundTrip,
  ::testing::Values(PlyEncoding::BinaryLittleEndian, PlyEncoding::BinaryBigEndian, PlyEncoding::Ascii),
  [](const auto& param) { return encodingName(param.param); });

TEST(PlyReader, ReadsHandWrittenBigEndianBytes)
{
  std::string f = "ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty float x\n"
                  "property float y\nproperty float z\nproperty short t\nend_header\n";
  const float v[2][3] = { { 1.5f, -2.25f, 3.0f }, { 4.0f, 5.5f, -6.75f } };
  for (int i = 0; i < 2; ++i)
  {
    for (float x : v[i])
      test::appendBytes(f, x, true);
    test::appendBytes(f, static_cast<std::int16_t>(-300 + i), true);
  }
  const PointCloud c = readPlyBuffer(f.data(), f.size(), "be.ply");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.xyz()[1], -2.25f);
  EXPECT_EQ(c.xyz()[5], -6.75f);
  EXPECT_EQ(c.findColumn("t")->as<std::int16_t>()[0], -300);
  EXPECT_EQ(c.findColumn("t")->as<std::int16_t>()[1], -299);
}

TEST(PlyReader, DoubleCoordinatesGetAnOriginThatKeepsMillimetres)
{
  std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
                  "property double y\nproperty double z\nend_header\n";
  for (double x : { 352134.123, 4132345.456, 45.789, 352134.124, 4132345.457, 45.790 })
    test::appendBytes(f, x, false);
  const PointCloud c = readPlyBuffer(f.data(), f.size(), "d.ply");
  EXPECT_EQ(c.origin()[0], 352134.0);
  EXPECT_EQ(c.origin()[1], 4132345.0);
  EXPECT_EQ(c.origin()[2], 0.0);
  EXPECT_NEAR(c.worldPosition(1)[0] - c.worldPosition(0)[0], 0.001, 1e-5);
  EXPECT_NEAR(c.worldPosition(1)[1], 4132345.457, 1e-5);
}

TEST(PlyReader, LargeFloatCoordinatesStayBitExactThroughAShiftedOrigin)
{
  // Float input: every value is kept exactly, also when the first point is far from the rest.
  std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                  "property float y\nproperty float z\nend_header\n";
  const float v[9] = { 352134.12f, 4132345.5f, 45.78f, 352200.75f, 4132300.25f, 50.f, 0.1f, 1e-3f, 7.f };
  for (float x : v)
    test::appendBytes(f, x, false);
  const PointCloud c = readPlyBuffer(f.data(), f.size(), "f.ply");
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_EQ(static_cast<float>(c.worldPosition(i)[k]), v[3 * i + k]) << i << "," << k;
  // A float source with origin 0 writes float again, bit for bit.
  ScratchDir dir;
  writePly(c, dir / "f.ply", PlyEncoding::BinaryLittleEndian);
  EXPECT_EQ(test::fileText(dir / "f.ply"), f);
}

TEST(PlyReader, SkipsFacesAndListsInEveryEncoding)
{
  for (std::string enc : { "ascii", "binary_little_endian", "binary_big_endian" })
  {
    const bool ascii = enc == "ascii";
    const bool be = enc == "binary_big_endian";
    std::string f = "ply\nformat " + enc + " 1.0\ncomment made by hand\n"
      "element camera 1\nproperty list uchar int ids\nproperty float fov\n"
      "element vertex 3\nproperty float x\nproperty list uchar float junk\nproperty float y\n"
      "property float z\nproperty uchar class\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
    if (ascii)
      f += "2 7 8 60.5\n"
           "0 0 0.5 1 3\n1 1 9 1 3 1\n2 2 9 9 2 2 0\n"
           "3 0 1 2\n3 0 2 1\n";
    else
    {
      f += '\2';
      test::appendBytes(f, std::int32_t{ 7 }, be);
      test::appendBytes(f, std::int32_t{ 8 }, be);
      test::appendBytes(f, 60.5f, be);
      const float xyz[3][3] = { { 0, 0.5f, 1 }, { 1, 1, 3 }, { 2, 2, 2 } };
      const std::uint8_t cls[3] = { 3, 1, 0 };
      for (int i = 0; i < 3; ++i)
      {
        test::appendBytes(f, xyz[i][0], be);
        f += static_cast<char>(i); // list of i floats
        for (int j = 0; j < i; ++j)
          test::appendBytes(f, 9.f, be);
        test::appendBytes(f, xyz[i][1], be);
        test::appendBytes(f, xyz[i][2], be);
        f += static_cast<char>(cls[i]);
      }
      for (int face = 0; face < 2; ++face)
      {
        f += '\3';
        for (int j = 0; j < 3; ++j)
          test::appendBytes(f, std::int32_t{ j }, be);
      }
    }
    ScratchDir dir;
    test::writeText(dir / "mesh.ply", f);
    const PointCloud c = readCloud(dir / "mesh.ply");
    ASSERT_EQ(c.size(), 3u) << enc;
    EXPECT_EQ(c.xyz()[1], 0.5f) << enc;
    EXPECT_EQ(c.xyz()[5], 3.f) << enc;
    EXPECT_EQ(c.xyz()[8], 2.f) << enc;
    ASSERT_TRUE(c.hasLabels());
    EXPECT_EQ(c.labels()[0], 3);
    EXPECT_EQ(c.labels()[2], 0);
    EXPECT_TRUE(c.columns().empty()) << enc;
    EXPECT_EQ(c.metadata().at("ply.comments"), "made by hand");
    // A face element cut short is noticed.
    test::writeText(dir / "cut.ply", f.substr(0, f.size() - (ascii ? 8 : 3)));
    EXPECT_THROW(readCloud(dir / "cut.ply"), FileError) << enc;
  }
}

TEST(PlyReader, CommentsAndObjInfoAreWrittenBack)
{
  const std::string f = "ply\nformat ascii 1.0\ncomment first line\ncomment   second\n"
                        "obj_info scanner X\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "property float z\nend_header\n1 2 3\n";
  PointCloud c = readPlyBuffer(f.data(), f.size(), "c.ply");
  EXPECT_EQ(c.metadata().at("ply.comments"), "first line\n  second");
  ScratchDir dir;
  writePly(c, dir / "o.ply", PlyEncoding::Ascii);
  EXPECT_EQ(test::fileText(dir / "o.ply"), f);
}

TEST(PlyLabels, ClassAndFloatScalarClassificationBecomeLabelsAndGoBackUnderTheirName)
{
  const std::string f = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                        "property float z\nproperty float scalar_Classification\n"
                        "property float scalar_pred\nend_header\n"
                        "0 0 0 1 0\n1 0 0 3 3\n0 1 0 2.5 1\n0 0 1 -1 2\n";
  ScratchDir dir;
  test::writeText(dir / "l.ply", f);
  const PointCloud c = readCloud(dir / "l.ply");
  ASSERT_TRUE(c.hasLabels());
  EXPECT_EQ(c.labelOrigin().name, "scalar_Classification");
  EXPECT_EQ(c.labelOrigin().type, ScalarType::Float32);
  EXPECT_EQ(c.labels()[0], 1);
  EXPECT_EQ(c.labels()[1], 3);
  EXPECT_EQ(c.labels()[2], kUnlabelled); // fractional
  EXPECT_EQ(c.labels()[3], kUnlabelled); // negative
  ASSERT_TRUE(c.hasPrediction());
  EXPECT_EQ(c.prediction()[1], 3);
  writeCloud(c, dir / "out.ply");
  const std::string out = test::fileText(dir / "out.ply");
  EXPECT_NE(out.find("property float scalar_Classification\n"), std::string::npos);
  EXPECT_NE(out.find("property float scalar_pred\n"), std::string::npos);
  const PointCloud back = readCloud(dir / "out.ply");
  EXPECT_EQ(back.labels()[1], 3);
  EXPECT_EQ(back.labels()[2], kUnlabelled);
}

TEST(PlyLabels, ClassUcharIsDetected)
{
  std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
                  "property float y\nproperty float z\nproperty float intensity\n"
                  "property uchar class\nend_header\n";
  for (int i = 0; i < 2; ++i)
  {
    for (float x : { 1.f, 2.f, 3.f, 0.5f })
      test::appendBytes(f, x, false);
    f += static_cast<char>(i ? 2 : 255);
  }
  ScratchDir dir;
  test::writeText(dir / "c.ply", f);
  const PointCloud c = readCloud(dir / "c.ply");
  ASSERT_TRUE(c.hasLabels());
  EXPECT_EQ(c.labels()[0], kUnlabelled);
  EXPECT_EQ(c.labels()[1], 2);
  ASSERT_NE(c.findColumn("intensity"), nullptr);
  EXPECT_EQ(c.findColumn("class"), nullptr);
  // Writing gives back the same bytes: x y z intensity class, binary little endian.
  writeCloud(c, dir / "again.ply");
  EXPECT_EQ(test::fileText(dir / "again.ply"), f);
}

TEST(PlyWriter, ChoosesFloatOnlyWhenItIsExactEnough)
{
  PointCloud c;
  c.resize(1);
  c.xyz()[0] = 1.25f;
  c.xyz()[1] = 2.f;
  c.xyz()[2] = 3.f;
  EXPECT_FALSE(PlyWriter::needsDoubleCoordinates(c)); // origin 0: float is exact
  c.setOrigin({ 1000.0, 0, 0 });
  EXPECT_FALSE(PlyWriter::needsDoubleCoordinates(c)); // 1001.25 is a float
  c.setOrigin({ 352000.0, 4132000.0, 0 });
  c.xyz()[0] = 134.123f;
  EXPECT_TRUE(PlyWriter::needsDoubleCoordinates(c)); // float would move it by millimetres
  c.setOrigin({ 0, 0, 0 });
  c.metadata()["ply.xyz_type"] = "double";
  EXPECT_TRUE(PlyWriter::needsDoubleCoordinates(c)); // the source was double
}

TEST(PlyReader, ZeroVerticesIsAValidEmptyCloud)
{
  const std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                        "property float y\nproperty float z\nproperty uchar class\nend_header\n";
  ScratchDir dir;
  test::writeText(dir / "empty.ply", f);
  const PointCloud c = readCloud(dir / "empty.ply");
  EXPECT_EQ(c.size(), 0u);
  writeCloud(c, dir / "again.ply");
  EXPECT_EQ(readCloud(dir / "again.ply").size(), 0u);
}

TEST(PlyReader, VerticesWithEmptyListsAreNotMistakenForATruncatedFile)
{
  // Each vertex takes 13 bytes (3 floats + an empty list's uchar length), less than the 16 a
  // careless size check would count for "list uchar int".
  std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\n"
                  "property float y\nproperty float z\nproperty list uchar int ids\nend_header\n";
  for (int i = 0; i < 10; ++i)
  {
    for (float v : { static_cast<float>(i), 1.f, 2.f })
      test::appendBytes(f, v, false);
    f += '\0';
  }
  const PointCloud c = readPlyBuffer(f.data(), f.size(), "lists.ply");
  ASSERT_EQ(c.size(), 10u);
  EXPECT_EQ(c.xyz()[27], 9.f);
}
