// LAZ reading and writing: small fixtures of every supported point format, each with the LAS that
// an independent decoder (npm laz-perf) made of it (tests/data/laz, see make-fixtures.py); round
// trips through Trestle's writer; and damaged files, which must fail with a message that says
// where, never with a crash or a partial cloud.
#include "CloudCompare.h"
#include "LasTestUtil.h"
#include "core/io/CloudFormat.h"
#include "core/io/CloudIO.h"
#include "core/io/LasIO.h"
#include "core/io/LazEntropy.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <gtest/gtest.h>

namespace trestle
{
namespace
{
const std::filesystem::path kFixtures = std::filesystem::path(TRESTLE_SOURCE_DIR) / "tests/data/laz";
const int kFormats[] = { 0, 1, 2, 3, 6, 7, 8 };

std::filesystem::path fixture(int format, const char* ext)
{
  return kFixtures / ("format" + std::to_string(format) + ext);
}

std::string errorFor(const std::filesystem::path& file)
{
  try
  {
    readCloud(file);
  }
  catch (const FileError& e)
  {
    return e.what();
  }
  return "(no error)";
}

bool mentions(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

template <class T>
void storeLe(std::vector<std::uint8_t>& b, std::size_t at, T v)
{
  std::memcpy(b.data() + at, &v, sizeof v);
}

/// Byte offset of the LASzip record's payload in a LAZ file.
std::size_t laszipPayload(const std::vector<std::uint8_t>& b)
{
  std::size_t at = test::loadLe<std::uint16_t>(b, 94);
  const auto vlrs = test::loadLe<std::uint32_t>(b, 100);
  for (std::uint32_t i = 0; i < vlrs; ++i)
  {
    if (test::loadLe<std::uint16_t>(b, at + 18) == 22204)
      return at + 54;
    at += 54 + test::loadLe<std::uint16_t>(b, at + 20);
  }
  return 0;
}

TEST(Laz, EveryPointFormatDecodesToTheReferenceDecodersPoints)
{
  for (const int format : kFormats)
  {
    SCOPED_TRACE("point format " + std::to_string(format));
    ASSERT_TRUE(std::filesystem::exists(fixture(format, ".laz")));
    EXPECT_EQ(detectFormat(fixture(format, ".laz")), CloudFormat::Laz);
    const PointCloud laz = readCloud(fixture(format, ".laz"));
    const PointCloud las = readCloud(fixture(format, ".las"));
    EXPECT_EQ(laz.size(), 3000u);
    EXPECT_EQ(laz.metadata().at("las.point_format"), std::to_string(format));
    test::expectSameCloud(laz, las);
  }
  // The fixtures carry what the models must get right: switching scanner channels (formats 6-8),
  // NIR and extra bytes.
  const PointCloud eight = readCloud(fixture(8, ".laz"));
  EXPECT_EQ(eight.findColumn("scanner_channel")->range().second, 2.0);
  EXPECT_GT(eight.findColumn("nir")->range().second, 0.0);
  EXPECT_NE(eight.findColumn("amplitude"), nullptr);
  EXPECT_NE(readCloud(fixture(3, ".laz")).findColumn("range_cm"), nullptr);
}

TEST(Laz, WritingAndReadingBackKeepsEveryAttributeAtAnyChunkSize)
{
  test::TempDir dir;
  for (const int format : kFormats)
    for (const std::uint32_t chunk : { 1u, 7u, 50000u })
    {
      SCOPED_TRACE("point format " + std::to_string(format) + ", chunks of " + std::to_string(chunk));
      const PointCloud original = readCloud(fixture(format, ".las"));
      WriteOptions options;
      options.lazChunkPoints = chunk;
      const auto file = dir / "out.laz";
      writeCloud(original, file, options);
      const PointCloud back = readCloud(file);
      EXPECT_EQ(back.metadata().at("las.point_format"), std::to_string(format));
      test::expectSameCloud(back, original);
      // Compressed: well under the plain records.
      if (chunk == 50000u)
        EXPECT_LT(std::filesystem::file_size(file), std::filesystem::file_size(fixture(format, ".las")) / 1.5);
    }
}

TEST(Laz, TruncatedFileNamesWhereItEnds)
{
  test::TempDir dir;
  auto bytes = test::readBytes(fixture(7, ".laz"));
  bytes.resize(bytes.size() / 2); // inside the chunks; the chunk table is gone
  test::writeBytes(dir / "cut.laz", bytes);
  const std::string m = errorFor(dir / "cut.laz");
  EXPECT_TRUE(mentions(m, "cut.laz")) << m;
  EXPECT_TRUE(mentions(m, "chunk table")) << m;
  EXPECT_TRUE(mentions(m, "truncated")) << m;
}

TEST(Laz, WrongChunkTableOffsetIsAnErrorNamingTheOffset)
{
  test::TempDir dir;
  for (const std::int64_t wrong : { std::int64_t{ 1 } << 40, std::int64_t{ 400 } })
  {
    auto bytes = test::readBytes(fixture(1, ".laz"));
    storeLe(bytes, test::loadLe<std::uint32_t>(bytes, 96), wrong);
    test::writeBytes(dir / "offset.laz", bytes);
    const std::string m = errorFor(dir / "offset.laz");
    EXPECT_TRUE(mentions(m, "chunk table")) << m;
    EXPECT_TRUE(mentions(m, std::to_string(wrong))) << m;
  }
}

TEST(Laz, CorruptChunkTableIsAnError)
{
  test::TempDir dir;
  auto bytes = test::readBytes(fixture(6, ".laz"));
  const auto table = test::loadLe<std::int64_t>(bytes, test::loadLe<std::uint32_t>(bytes, 96));
  // The table's coded sizes: garbage there gives chunks that do not tile the point data.
  for (std::size_t i = static_cast<std::size_t>(table) + 8; i < bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(0x5a ^ (i * 31));
  test::writeBytes(dir / "table.laz", bytes);
  const std::string m = errorFor(dir / "table.laz");
  EXPECT_TRUE(mentions(m, "chunk table at byte " + std::to_string(table))) << m;
}

/// Rewrites the chunk table with the given sizes, and with points per chunk when `counts` is not
/// empty (a variable-chunk table).
void rewriteChunkTable(std::vector<std::uint8_t>& bytes, const std::vector<std::uint32_t>& sizes,
                       const std::vector<std::uint32_t>& counts = {})
{
  const auto table =
    static_cast<std::size_t>(test::loadLe<std::int64_t>(bytes, test::loadLe<std::uint32_t>(bytes, 96)));
  bytes.resize(table + 8);
  storeLe(bytes, table + 4, static_cast<std::uint32_t>(sizes.size()));
  std::vector<std::uint8_t> coded;
  laz::ArithmeticEncoder enc;
  enc.init(coded);
  laz::IntegerCoder ic(32, 2);
  ic.init();
  std::int32_t last = 0, lastCount = 0;
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    if (!counts.empty())
    {
      ic.compress(enc, lastCount, static_cast<std::int32_t>(counts[i]), 0);
      lastCount = static_cast<std::int32_t>(counts[i]);
    }
    ic.compress(enc, last, static_cast<std::int32_t>(sizes[i]), 1);
    last = static_cast<std::int32_t>(sizes[i]);
  }
  enc.done();
  bytes.insert(bytes.end(), coded.begin(), coded.end());
}

/// The chunk sizes of a fixture (five chunks), read with the reader's own coder.
std::vector<std::uint32_t> chunkSizes(const std::vector<std::uint8_t>& bytes)
{
  const std::size_t first = test::loadLe<std::uint32_t>(bytes, 96) + 8;
  const auto table = static_cast<std::size_t>(test::loadLe<std::int64_t>(bytes, first - 8));
  laz::ArithmeticDecoder dec;
  dec.init(bytes.data() + table + 8, bytes.size() - table - 8);
  laz::IntegerCoder ic(32, 2);
  ic.init();
  std::vector<std::uint32_t> sizes;
  std::int32_t last = 0;
  for (int c = 0; c < 5; ++c)
    sizes.push_back(static_cast<std::uint32_t>(last = ic.decompress(dec, last, 1)));
  return sizes;
}

TEST(Laz, VariableChunkSizesComeFromTheChunkTable)
{
  test::TempDir dir;
  for (const int format : { 1, 7 })
  {
    SCOPED_TRACE(format);
    auto bytes = test::readBytes(fixture(format, ".laz"));
    const auto sizes = chunkSizes(bytes);
    storeLe<std::uint32_t>(bytes, laszipPayload(bytes) + 12, 0xffffffffu); // variable chunks
    rewriteChunkTable(bytes, sizes, { 700, 700, 700, 700, 200 });
    test::writeBytes(dir / "variable.laz", bytes);
    test::expectSameCloud(readCloud(dir / "variable.laz"), readCloud(fixture(format, ".las")));
    // A table whose counts do not add up to the header's is refused.
    rewriteChunkTable(bytes, sizes, { 700, 700, 700, 700, 199 });
    test::writeBytes(dir / "variable.laz", bytes);
    EXPECT_TRUE(mentions(errorFor(dir / "variable.laz"), "hold 2999 points")) << errorFor(dir / "variable.laz");
  }
}

TEST(Laz, ExtendedRecordsAfterTheChunkTableAreRead)
{
  test::TempDir dir;
  auto bytes = test::readBytes(fixture(6, ".laz"));
  const std::string wkt = "PROJCS[\"RGF93 v1 / Lambert-93\"]";
  const std::uint64_t start = bytes.size();
  std::vector<std::uint8_t> evlr(60, 0);
  std::memcpy(evlr.data() + 2, "LASF_Projection", 15);
  const std::uint16_t id = 2112;
  std::memcpy(evlr.data() + 18, &id, 2);
  const std::uint64_t length = wkt.size() + 1;
  std::memcpy(evlr.data() + 20, &length, 8);
  evlr.insert(evlr.end(), wkt.begin(), wkt.end());
  evlr.push_back(0);
  bytes.insert(bytes.end(), evlr.begin(), evlr.end());
  storeLe<std::uint64_t>(bytes, 235, start);
  storeLe<std::uint32_t>(bytes, 243, 1);
  test::writeBytes(dir / "evlr.laz", bytes);
  const PointCloud cloud = readCloud(dir / "evlr.laz");
  EXPECT_EQ(cloud.metadata().at("las.wkt"), wkt);
  test::expectSameCloud(cloud, readCloud(fixture(6, ".las")));
}

TEST(Laz, ChunkThatDecodesPastItsEndNamesTheChunkAndItsOffset)
{
  test::TempDir dir;
  // format0.laz holds 3000 points in chunks of 700: give chunk 2 only 40 of its bytes (the rest
  // goes to chunk 3, which then starts in the middle of chunk 2's stream).
  for (const int format : { 0, 7 })
  {
    auto bytes = test::readBytes(fixture(format, ".laz"));
    const std::size_t first = test::loadLe<std::uint32_t>(bytes, 96) + 8;
    auto sizes = chunkSizes(bytes);
    const std::uint64_t secondAt = first + sizes[0];
    sizes[2] += sizes[1] - 40;
    sizes[1] = 40;
    rewriteChunkTable(bytes, sizes);
    test::writeBytes(dir / "short.laz", bytes);
    const std::string m = errorFor(dir / "short.laz");
    SCOPED_TRACE(m);
    EXPECT_TRUE(mentions(m, "chunk 2 of 5")) << m;
    EXPECT_TRUE(mentions(m, "at byte " + std::to_string(secondAt))) << m;
  }
}

TEST(Laz, UnsupportedCompressorVersionIsNamed)
{
  test::TempDir dir;
  auto bytes = test::readBytes(fixture(1, ".laz"));
  const std::size_t payload = laszipPayload(bytes);
  ASSERT_GT(payload, 0u);
  storeLe<std::uint16_t>(bytes, payload + 34 + 4, 1); // point10 version 2 -> 1
  test::writeBytes(dir / "old.laz", bytes);
  std::string m = errorFor(dir / "old.laz");
  EXPECT_TRUE(mentions(m, "point10 v1")) << m;
  EXPECT_TRUE(mentions(m, "compressor version")) << m;

  bytes = test::readBytes(fixture(6, ".laz"));
  storeLe<std::uint16_t>(bytes, laszipPayload(bytes) + 34 + 4, 5); // point14 version 3 -> 5
  test::writeBytes(dir / "future.laz", bytes);
  m = errorFor(dir / "future.laz");
  EXPECT_TRUE(mentions(m, "point14 v5")) << m;

  bytes = test::readBytes(fixture(1, ".laz"));
  storeLe<std::uint16_t>(bytes, laszipPayload(bytes), 9); // compressor 9
  test::writeBytes(dir / "compressor.laz", bytes);
  m = errorFor(dir / "compressor.laz");
  EXPECT_TRUE(mentions(m, "compressor 9")) << m;
}

TEST(Laz, Point14VersionFourDecodesLikeVersionThree)
{
  // Version 4 differs from 3 only in how the items after point14 follow a change of scanner
  // channel; a file of point14 alone (format 6, switching channels) decodes the same.
  test::TempDir dir;
  auto bytes = test::readBytes(fixture(6, ".laz"));
  storeLe<std::uint16_t>(bytes, laszipPayload(bytes) + 34 + 4, 4);
  test::writeBytes(dir / "v4.laz", bytes);
  test::expectSameCloud(readCloud(dir / "v4.laz"), readCloud(fixture(6, ".las")));
}

TEST(Laz, ProgressIsReportedPerChunkAndCancelStopsTheRead)
{
  struct CancelAfter final : Progress
  {
    int reports = 0;
    std::string stage;
    void setStage(const std::string& s) override { stage = s; }
    void update(double) override { ++reports; }
    bool isCancelRequested() const override { return reports >= 2; }
  };
  CancelAfter progress;
  EXPECT_THROW(readCloud(fixture(7, ".laz"), {}, &progress), Cancelled);
  EXPECT_EQ(progress.stage, "Reading LAZ");
  EXPECT_GE(progress.reports, 2);
  EXPECT_LT(progress.reports, 5) << "the read stops before its last chunk";
}

TEST(Laz, GarbageInsideAChunkNeverCrashes)
{
  // Every chunk byte flipped in turn would take long; a spread of them covers the models.
  test::TempDir dir;
  const auto original = test::readBytes(fixture(8, ".laz"));
  const std::size_t first = test::loadLe<std::uint32_t>(original, 96) + 8;
  int errors = 0, decoded = 0;
  for (std::size_t at = first + 40; at < original.size() - 64; at += 97)
  {
    auto bytes = original;
    bytes[at] ^= 0xa5;
    test::writeBytes(dir / "flip.laz", bytes);
    try
    {
      const PointCloud c = readCloud(dir / "flip.laz");
      EXPECT_EQ(c.size(), 3000u);
      ++decoded;
    }
    catch (const FileError&)
    {
      ++errors;
    }
  }
  EXPECT_GT(errors + decoded, 100);
}

} // namespace
} // namespace trestle
