// Manifests in their three forms, relative paths, truth files versus truth columns, and the
// entries that cannot run (duplicates, unusable names) kept with the reason.

#include "core/batch/BatchManifest.h"

#include "core/util/Error.h"

#include <gtest/gtest.h>

using namespace trestle;
using namespace trestle::batch;
namespace fs = std::filesystem;

TEST(BatchManifest, TextListNamesBridgesByStemAndResolvesRelativePaths)
{
  const Manifest m = parseManifest("# inventory\nclouds/a.ply\n\n  /data/b c.laz  \n", "text", "/survey");
  ASSERT_EQ(m.bridges.size(), 2u);
  EXPECT_EQ(m.bridges[0].name, "a");
  EXPECT_EQ(m.bridges[0].cloud, fs::path("/survey/clouds/a.ply"));
  EXPECT_EQ(m.bridges[0].line, 2);
  EXPECT_EQ(m.bridges[1].name, "b_c"); // a space cannot name a folder safely
  EXPECT_EQ(m.bridges[1].cloud, fs::path("/data/b c.laz"));
  EXPECT_TRUE(m.bridges[1].problem.empty());
}

TEST(BatchManifest, CsvWithTruthFileAndTruthColumn)
{
  const Manifest m = parseManifest(
    "Name,Path,Truth\nnorth,n.ply,truth/n.ply\n\"south, old\",s.ply,class\neast,e.ply,\n", "csv", "/w");
  ASSERT_EQ(m.bridges.size(), 3u);
  EXPECT_EQ(m.bridges[0].truth, "/w/truth/n.ply");
  EXPECT_FALSE(m.bridges[0].truthIsColumn);
  EXPECT_EQ(m.bridges[1].name, "south, old");
  EXPECT_NE(m.bridges[1].problem.find("cannot name an output folder"), std::string::npos);
  EXPECT_EQ(m.bridges[1].truth, "class");
  EXPECT_TRUE(m.bridges[1].truthIsColumn);
  EXPECT_TRUE(m.bridges[2].truth.empty());
}

TEST(BatchManifest, CsvWithoutPathColumnIsRefused)
{
  EXPECT_THROW(parseManifest("name,file\na,a.ply\n", "csv", "/w"), Error);
}

TEST(BatchManifest, JsonObjectOrArrayAndDuplicateNamesAreReported)
{
  const Manifest m = parseManifest(
    R"({"bridges":[{"name":"a","path":"a.ply"},{"name":"a","path":"other.ply"},"c.ply",{"name":"d"}]})",
    "json", "/w");
  ASSERT_EQ(m.bridges.size(), 4u);
  EXPECT_TRUE(m.bridges[0].problem.empty());
  EXPECT_NE(m.bridges[1].problem.find("duplicate bridge name 'a'"), std::string::npos);
  EXPECT_NE(m.bridges[1].problem.find("line 1"), std::string::npos);
  EXPECT_EQ(m.bridges[2].name, "c");
  EXPECT_EQ(m.bridges[3].problem, "no cloud path");
  EXPECT_EQ(m.find("c"), 2);
  EXPECT_EQ(m.find("zz"), -1);
  EXPECT_THROW(parseManifest("{\"bridges\": 3}", "json", "/w"), Error);
  EXPECT_THROW(parseManifest("[{", "json", "/w"), Error);
}

TEST(BatchManifest, ValidNames)
{
  EXPECT_TRUE(isValidBridgeName("A-12_b.3"));
  EXPECT_FALSE(isValidBridgeName(""));
  EXPECT_FALSE(isValidBridgeName(".."));
  EXPECT_FALSE(isValidBridgeName("a/b"));
}

TEST(BatchManifest, UnreadableManifestNamesTheFile)
{
  try
  {
    readManifest("/nonexistent/inventory.csv");
    FAIL();
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("inventory.csv"), std::string::npos);
  }
}
