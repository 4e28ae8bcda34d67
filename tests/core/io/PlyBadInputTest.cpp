// Every kind of bad PLY gives one FileError that names the file and says what is wrong.
#include "IoTestFiles.h"

#include "core/io/CloudIO.h"
#include "core/io/PlyIO.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <random>
#include <sys/stat.h>

using namespace trestle;
using trestle::test::ScratchDir;

namespace
{
std::string binaryCloud(std::size_t n, const std::string& declaredCount = "")
{
  std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex " +
    (declaredCount.empty() ? std::to_string(n) : declaredCount) +
    "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar class\nend_header\n";
  for (std::size_t i = 0; i < n; ++i)
  {
    for (int k = 0; k < 3; ++k)
      test::appendBytes(f, static_cast<float>(i + k), false);
    f += '\1';
  }
  return f;
}

/// Reads `bytes` as a .ply file and returns the error's message; fails the test when none.
std::string errorFor(const std::string& bytes, const std::string& name = "bad.ply")
{
  ScratchDir dir;
  const auto file = dir / name;
  test::writeText(file, bytes);
  try
  {
    PointCloud c = readCloud(file);
    ADD_FAILURE() << "no error; read " << c.size() << " points";
  }
  catch (const FileError& e)
  {
    EXPECT_EQ(e.file(), file);
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos);
    return e.problem();
  }
  return {};
}

bool mentions(const std::string& message, const std::string& word)
{
  return message.find(word) != std::string::npos;
}
} // namespace

TEST(PlyBadInput, TruncatedBinaryBodyIsRefused)
{
  const std::string full = binaryCloud(100);
  const std::string problem = errorFor(full.substr(0, full.size() - 7));
  EXPECT_TRUE(mentions(problem, "truncated")) << problem;
  EXPECT_TRUE(mentions(problem, "100 vertices")) << problem;
}

TEST(PlyBadInput, HeaderClaimingMoreVerticesThanTheFileHoldsIsRefused)
{
  // A count far beyond the file must not allocate anything for it.
  EXPECT_TRUE(mentions(errorFor(binaryCloud(10, "4000000000000")), "truncated"));
  EXPECT_TRUE(mentions(errorFor(binaryCloud(10, "11")), "truncated"));
}

TEST(PlyBadInput, TruncatedAsciiBodyIsRefused)
{
  const std::string f = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                        "property float z\nend_header\n1 2 3\n4 5 6\n";
  const std::string problem = errorFor(f);
  EXPECT_TRUE(mentions(problem, "truncated")) << problem;
  EXPECT_TRUE(mentions(problem, "holds only 2")) << problem;
}

TEST(PlyBadInput, UnknownPropertyTypeIsNamed)
{
  const std::string problem = errorFor("ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\n"
                                       "property float y\nproperty float z\nend_header\n1 2 3\n");
  EXPECT_TRUE(mentions(problem, "'flaot'")) << problem;
  EXPECT_TRUE(mentions(problem, "line 4")) << problem;
}

TEST(PlyBadInput, InvalidHeadersAreRefused)
{
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  EXPECT_TRUE(mentions(errorFor("ply\nformat binary_middle_endian 1.0\nelement vertex 0\n" + xyz +
                         "end_header\n"),
    "binary_middle_endian"));
  EXPECT_TRUE(mentions(errorFor("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz), "end_header"));
  EXPECT_TRUE(mentions(errorFor("ply\nformat ascii 1.0\nelement vertex -3\n" + xyz + "end_header\n"),
    "invalid count"));
  EXPECT_TRUE(mentions(errorFor("ply\nformat ascii 1.0\nelement face 0\nend_header\n"), "vertex"));
  EXPECT_TRUE(mentions(errorFor("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                "property float y\nend_header\n1 2\n"),
    "x, y and z"));
  EXPECT_TRUE(mentions(errorFor("ply\nformat ascii 1.0\nelement vertex 1\n" + xyz +
                         "property float x\nend_header\n1 2 3 4\n"),
    "twice"));
  EXPECT_TRUE(mentions(errorFor("ply\nelement vertex 1\n" + xyz + "end_header\n1 2 3\n"), "format"));
  EXPECT_TRUE(mentions(errorFor("ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int l\n" +
                         xyz + "end_header\n1 2 3\n"),
    "integer"));
}

TEST(PlyBadInput, InvalidAsciiValuesNameTheVertex)
{
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nproperty uchar class\nend_header\n";
  std::string problem = errorFor(head + "1 2 3 1\n4 five 6 1\n7 8 9 1\n");
  EXPECT_TRUE(mentions(problem, "vertex 1")) << problem;
  EXPECT_TRUE(mentions(problem, "'y'")) << problem;
  problem = errorFor(head + "1 2 3 1\n4 5 6 300\n7 8 9 1\n"); // 300 is no uchar
  EXPECT_TRUE(mentions(problem, "'class'")) << problem;
  problem = errorFor(head + "1 2 3 1\n4 5 6\n7 8 9 1\n");
  EXPECT_TRUE(mentions(problem, "3 values")) << problem;
  problem = errorFor(head + "1 2 3 1 0\n4 5 6 1\n7 8 9 1\n");
  EXPECT_TRUE(mentions(problem, "more values")) << problem;
}

TEST(PlyBadInput, NegativeListLengthIsRefused)
{
  std::string f = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                  "property float y\nproperty float z\nelement face 1\n"
                  "property list char int vertex_indices\nend_header\n";
  for (float v : { 1.f, 2.f, 3.f })
    test::appendBytes(f, v, false);
  f += static_cast<char>(-2);
  EXPECT_TRUE(mentions(errorFor(f), "negative"));
}

TEST(PlyBadInput, NonFiniteCoordinatesAreRefusedByReadCloud)
{
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n";
  EXPECT_TRUE(mentions(errorFor(head + "1 2 3\nnan 1 1\n"), "NaN"));
  EXPECT_TRUE(mentions(errorFor(head + "1 2 inf\n0 1 1\n"), "NaN or infinite"));
  std::string f = binaryCloud(3);
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(&f[f.size() - 13], &inf, 4);
  EXPECT_TRUE(mentions(errorFor(f), "infinite"));
}

TEST(PlyBadInput, GarbageIsRefused)
{
  std::mt19937 rng(3);
  std::string junk(5000, '\0');
  for (auto& ch : junk)
    ch = static_cast<char>(rng());
  EXPECT_FALSE(errorFor(junk).empty());
  EXPECT_FALSE(errorFor("ply\n" + junk).empty());
  EXPECT_TRUE(mentions(errorFor(""), "empty"));
}

TEST(PlyBadInput, DirectoryAndMissingFileAreNamed)
{
  ScratchDir dir;
  std::filesystem::create_directories(dir / "cloud.ply");
  try
  {
    readPly(dir / "cloud.ply");
    FAIL() << "a directory was read";
  }
  catch (const FileError& e)
  {
    EXPECT_TRUE(mentions(e.problem(), "directory")) << e.what();
  }
  try
  {
    readPly(dir / "missing.ply");
    FAIL() << "a missing file was read";
  }
  catch (const FileError& e)
  {
    EXPECT_TRUE(mentions(e.problem(), "no such file")) << e.what();
  }
}

TEST(PlyBadInput, PipeIsRefusedInsteadOfBlocking)
{
  ScratchDir dir;
  ASSERT_EQ(::mkfifo((dir / "pipe.ply").c_str(), 0600), 0);
  try
  {
    readCloud(dir / "pipe.ply");
    FAIL() << "a pipe was read";
  }
  catch (const FileError& e)
  {
    EXPECT_TRUE(mentions(e.problem(), "not a regular file")) << e.what();
  }
  EXPECT_THROW(readPly(dir / "pipe.ply"), FileError);
}

TEST(PlyBadInput, UnreadableFileIsNamed)
{
  ScratchDir dir;
  test::writeText(dir / "locked.ply", binaryCloud(2));
  ::chmod((dir / "locked.ply").c_str(), 0);
  if (::geteuid() == 0)
    GTEST_SKIP() << "root reads files without permission bits";
  EXPECT_THROW(readPly(dir / "locked.ply"), FileError);
}

TEST(PlyBadInput, UnwritableTargetIsNamed)
{
  PointCloud c;
  c.resize(1);
  c.xyz()[0] = c.xyz()[1] = c.xyz()[2] = 0;
  ScratchDir dir;
  try
  {
    writeCloud(c, dir / "no-such-folder" / "out.ply");
    FAIL() << "wrote into a missing folder";
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("out.ply"), std::string::npos);
  }
}
