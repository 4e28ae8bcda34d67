#include "core/util/DataPaths.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

using namespace trestle;
namespace fs = std::filesystem;

namespace
{
/// Sets an environment variable for one scope, restoring it after.
class ScopedEnv
{
public:
  ScopedEnv(const char* name, const char* value) : name_(name)
  {
    if (const char* old = std::getenv(name))
      old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv()
  {
    if (old_.empty())
      ::unsetenv(name_);
    else
      ::setenv(name_, old_.c_str(), 1);
  }

private:
  const char* name_;
  std::string old_;
};
} // namespace

TEST(DataPaths, OneModelRuleOptionThenEnvironmentThenDataFolders)
{
  const fs::path dir = fs::temp_directory_path() / "trestle-datapaths-test";
  fs::remove_all(dir);
  fs::create_directories(dir / "models");
  std::ofstream(dir / "models" / "zeta.tmodel") << "x";
  std::ofstream(dir / "models" / "alpha.tmodel") << "x";
  ScopedEnv data("TRESTLE_DATA_DIR", dir.c_str());
  {
    ScopedEnv model("TRESTLE_MODEL", "/somewhere/else.tmodel");
    EXPECT_EQ(findModelFile("given.tmodel"), fs::path("given.tmodel"));
    EXPECT_EQ(findModelFile(), fs::path("/somewhere/else.tmodel"));
  }
  ScopedEnv noModel("TRESTLE_MODEL", nullptr);
  const auto found = findModelFile();
  ASSERT_TRUE(found.has_value());
  // The shipped name wins when present (the source tree's resources/ may hold it); otherwise
  // the first model by name in the first data folder that has one.
  if (found->filename() != "bridge-spt.tmodel")
    EXPECT_EQ(*found, dir / "models" / "alpha.tmodel");
  std::ofstream(dir / "models" / "bridge-spt.tmodel") << "x";
  EXPECT_EQ(findModelFile(), dir / "models" / "bridge-spt.tmodel");
  fs::remove_all(dir);
}
