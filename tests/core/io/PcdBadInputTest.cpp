// Damaged PCD files: each gives one FileError naming the file and the problem.
#include "LasTestUtil.h"
#include "core/io/CloudIO.h"
#include "core/util/Error.h"

#include <fstream>
#include <gtest/gtest.h>

namespace trestle
{
namespace
{
std::string readError(const std::filesystem::path& file)
{
  try
  {
    readCloud(file);
  }
  catch (const FileError& e)
  {
    return e.what();
  }
  return "";
}

TEST(PcdBadInput, TruncatedBinaryDataIsReported)
{
  test::TempDir dir;
  PointCloud cloud;
  cloud.resize(1000);
  for (std::size_t i = 0; i < 3000; ++i)
    cloud.xyz()[i] = static_cast<float>(i);
  writeCloud(cloud, dir / "t.pcd");
  auto bytes = test::readBytes(dir / "t.pcd");
  bytes.resize(bytes.size() / 2);
  test::writeBytes(dir / "t.pcd", bytes);
  const std::string m = readError(dir / "t.pcd");
  EXPECT_NE(m.find("t.pcd"), std::string::npos) << m;
  EXPECT_NE(m.find("truncated"), std::string::npos) << m;
}

TEST(PcdBadInput, HeaderClaimingMorePointsThanTheAsciiBodyIsReported)
{
  test::TempDir dir;
  std::ofstream(dir / "short.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
                                      "TYPE F F F\nCOUNT 1 1 1\nWIDTH 5\nHEIGHT 1\n"
                                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\nDATA ascii\n"
                                      "1 2 3\n4 5 6\n";
  const std::string m = readError(dir / "short.pcd");
  EXPECT_NE(m.find("short.pcd"), std::string::npos) << m;
}

TEST(PcdBadInput, BillionsOfDeclaredPointsAreRefusedBeforeAllocating)
{
  test::TempDir dir;
  for (const char* data : { "ascii", "binary", "binary_compressed" })
  {
    const auto file = dir / (std::string(data) + ".pcd");
    std::ofstream(file) << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\n"
                           "TYPE F F F\nCOUNT 1 1 1\nWIDTH 4000000000\nHEIGHT 1\n"
                           "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4000000000\nDATA "
                        << data << "\n1 2 3\n";
    const std::string m = readError(file);
    EXPECT_NE(m.find("claims 4000000000 points"), std::string::npos) << data << ": " << m;
  }
}

TEST(PcdBadInput, GarbageHeaderIsReported)
{
  test::TempDir dir;
  std::ofstream(dir / "junk.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nthis is not a pcd\n";
  const std::string m = readError(dir / "junk.pcd");
  EXPECT_NE(m.find("junk.pcd"), std::string::npos) << m;
}

TEST(PcdBadInput, MissingCoordinatesAreReported)
{
  test::TempDir dir;
  std::ofstream(dir / "noxyz.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS a b\nSIZE 4 4\n"
                                      "TYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\n"
                                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2\n";
  const std::string m = readError(dir / "noxyz.pcd");
  EXPECT_NE(m.find("x, y, z"), std::string::npos) << m;
}

TEST(PcdBadInput, ZeroPointsIsReported)
{
  test::TempDir dir;
  std::ofstream(dir / "empty.pcd") << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
                                      "TYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
                                      "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n";
  const std::string m = readError(dir / "empty.pcd");
  EXPECT_NE(m.find("empty.pcd"), std::string::npos) << m;
}

} // namespace
} // namespace trestle
