// Damaged and hostile LAS files: each gives one FileError naming the file and the problem.
#include "LasTestUtil.h"
#include "core/io/CloudIO.h"
#include "core/io/LasIO.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

namespace trestle
{
namespace
{
class LasBadInput : public ::testing::Test
{
protected:
  void SetUp() override
  {
    PointCloud cloud;
    cloud.resize(100);
    for (std::size_t i = 0; i < 300; ++i)
      cloud.xyz()[i] = static_cast<float>(i) * 0.01f;
    cloud.addColumn("gps_time", ScalarType::Float64);
    for (std::size_t i = 0; i < 100; ++i)
      cloud.findColumn("gps_time")->set(i, static_cast<double>(i));
    writeCloud(cloud, dir_ / "good.las");
    good_ = test::readBytes(dir_ / "good.las");
    ASSERT_EQ(good_.size(), 227u + 100u * 28u); // LAS 1.2, format 1, no VLR
  }

  /// Writes `bytes` as bad.las, reads it, and returns the error message ("" when it loaded).
  std::string errorFor(const std::vector<std::uint8_t>& bytes)
  {
    const auto file = dir_ / "bad.las";
    test::writeBytes(file, bytes);
    std::string fromFile, fromBuffer;
    try
    {
      readCloud(file);
    }
    catch (const FileError& e)
    {
      fromFile = e.what();
      EXPECT_NE(fromFile.find("bad.las"), std::string::npos) << fromFile;
    }
    try
    {
      readLasBuffer(bytes.data(), bytes.size(), "buffer");
    }
    catch (const FileError& e)
    {
      fromBuffer = e.what();
    }
    EXPECT_EQ(fromFile.empty(), fromBuffer.empty()) << "file and buffer readers disagree";
    return fromFile;
  }

  test::TempDir dir_;
  std::vector<std::uint8_t> good_;
};

bool mentions(const std::string& message, const char* what)
{
  return message.find(what) != std::string::npos;
}

TEST_F(LasBadInput, TheUntouchedFileLoads)
{
  EXPECT_EQ(errorFor(good_), "");
}

TEST_F(LasBadInput, TruncatedPointDataIsReported)
{
  auto bytes = good_;
  bytes.resize(bytes.size() - 500);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "truncated")) << m;
}

TEST_F(LasBadInput, FileCutInsideTheHeaderIsReported)
{
  auto bytes = good_;
  bytes.resize(100);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "too short")) << m;
}

TEST_F(LasBadInput, HeaderClaimingMorePointsThanTheFileHoldsIsReported)
{
  auto bytes = good_;
  test::storeLe<std::uint32_t>(bytes, 107, 4000000000u);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "claims 4000000000 points")) << m;
}

TEST_F(LasBadInput, InvalidPointFormatIsReported)
{
  auto bytes = good_;
  bytes[104] = 13;
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "point data format 13")) << m;
}

TEST_F(LasBadInput, RecordShorterThanItsFormatIsReported)
{
  auto bytes = good_;
  test::storeLe<std::uint16_t>(bytes, 105, 12);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "shorter than")) << m;
}

TEST_F(LasBadInput, AbsurdHeaderSizeIsReported)
{
  auto bytes = good_;
  test::storeLe<std::uint16_t>(bytes, 94, 60000);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "header size")) << m;
  test::storeLe<std::uint16_t>(bytes, 94, 20);
  EXPECT_TRUE(mentions(errorFor(bytes), "header size"));
}

TEST_F(LasBadInput, AbsurdPointDataOffsetIsReported)
{
  auto bytes = good_;
  test::storeLe<std::uint32_t>(bytes, 96, 0xfffffff0u);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "offset to point data")) << m;
}

TEST_F(LasBadInput, VlrCountRunningIntoThePointsIsReported)
{
  auto bytes = good_;
  test::storeLe<std::uint32_t>(bytes, 100, 1000000000u);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "variable-length records")) << m;
}

TEST_F(LasBadInput, ZeroPointsIsReported)
{
  auto bytes = good_;
  test::storeLe<std::uint32_t>(bytes, 107, 0);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "no points")) << m;
}

TEST_F(LasBadInput, ThousandsOfUndeclaredBytesPerPointAreRefused)
{
  auto bytes = good_;
  test::storeLe<std::uint16_t>(bytes, 105, 2000); // one record of 2000 bytes fits in the file
  test::storeLe<std::uint32_t>(bytes, 107, 1);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "attributes per point")) << m;
}

TEST_F(LasBadInput, UndeclaredTrailingBytesAreKeptAsColumns)
{
  auto bytes = good_;
  test::storeLe<std::uint16_t>(bytes, 105, 30); // format 1 is 28 bytes: two more per point
  test::storeLe<std::uint32_t>(bytes, 107, 50);
  bytes[227 + 28] = 0xab;
  bytes[227 + 29] = 0xcd;
  test::writeBytes(dir_ / "trailing.las", bytes);
  const PointCloud cloud = readCloud(dir_ / "trailing.las");
  ASSERT_EQ(cloud.size(), 50u);
  ASSERT_NE(cloud.findColumn("extra_0"), nullptr);
  ASSERT_NE(cloud.findColumn("extra_1"), nullptr);
  EXPECT_EQ(cloud.findColumn("extra_0")->get(0), 0xab);
  EXPECT_EQ(cloud.findColumn("extra_1")->get(0), 0xcd);
}

TEST_F(LasBadInput, WaveformFormatExposesThePacketFields)
{
  auto bytes = good_;
  bytes[104] = 4; // format 1 + a 29-byte wave packet
  test::storeLe<std::uint16_t>(bytes, 105, 57);
  test::storeLe<std::uint32_t>(bytes, 107, 40);                   // 40 * 57 bytes fit in the file
  test::storeLe<std::uint64_t>(bytes, 227 + 29, 123456789012ull); // point 0's packet offset
  test::writeBytes(dir_ / "wave.las", bytes);
  const PointCloud cloud = readCloud(dir_ / "wave.las");
  ASSERT_EQ(cloud.size(), 40u);
  EXPECT_EQ(cloud.metadata().at("las.point_format"), "4");
  const Column* offset = cloud.findColumn("wave_packet_offset");
  ASSERT_NE(offset, nullptr);
  EXPECT_EQ(offset->type(), ScalarType::UInt64);
  EXPECT_EQ(offset->as<std::uint64_t>()[0], 123456789012ull);
  for (const char* name : { "wave_packet_descriptor_index",
                            "wave_packet_size",
                            "wave_return_point",
                            "wave_dx",
                            "wave_dy",
                            "wave_dz",
                            "gps_time" })
    EXPECT_NE(cloud.findColumn(name), nullptr) << name;
}

TEST_F(LasBadInput, ZeroScaleIsReported)
{
  auto bytes = good_;
  test::storeLe<double>(bytes, 139, 0.0);
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "scale")) << m;
}

TEST_F(LasBadInput, UnsupportedVersionIsReported)
{
  auto bytes = good_;
  bytes[25] = 9;
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "version 1.9")) << m;
}

TEST_F(LasBadInput, CompressedFlagGivesTheLazMessage)
{
  auto bytes = good_;
  bytes[104] |= 0x80;
  const std::string m = errorFor(bytes);
  EXPECT_TRUE(mentions(m, "LAZ")) << m;
}

TEST_F(LasBadInput, BufferReaderRejectsGarbage)
{
  const std::vector<std::uint8_t> junk(300, 0x41);
  EXPECT_THROW(readLasBuffer(junk.data(), junk.size(), "junk"), FileError);
  EXPECT_THROW(readLasBuffer(nullptr, 0, "empty"), FileError);
}

} // namespace
} // namespace trestle
