#include "core/util/AtomicFile.h"
#include "core/util/Error.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

using namespace trestle;
namespace fs = std::filesystem;

namespace
{
std::string slurp(const fs::path& f)
{
  std::ifstream in(f, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
} // namespace

TEST(AtomicFile, ReplacesContentsAndLeavesNoTemporary)
{
  const fs::path dir = fs::temp_directory_path() / ("atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  writeFileAtomically(dir / "a.txt", "first");
  writeFileAtomically(dir / "a.txt", "second, longer");
  EXPECT_EQ(slurp(dir / "a.txt"), "second, longer");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
    ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(dir);
}

TEST(AtomicFile, FailureNamesTheFileAndKeepsTheOldOne)
{
  const fs::path dir = fs::temp_directory_path() / ("atomic-fail-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "plain") << "x";
  try
  {
    writeFileAtomically(dir / "plain" / "inside.txt", "data"); // parent is a file
    FAIL() << "wrote below a regular file";
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("inside.txt"), std::string::npos) << e.what();
  }
  fs::create_directories(dir / "target-is-dir");
  EXPECT_THROW(writeFileAtomically(dir / "target-is-dir", "data"), FileError);
  EXPECT_TRUE(fs::is_directory(dir / "target-is-dir"));
  EXPECT_EQ(slurp(dir / "plain"), "x");
  fs::remove_all(dir);
}
