#include "core/util/DataPaths.h"

#include <cstdlib>
#include <system_error>

#ifndef TRESTLE_SOURCE_RESOURCES
#define TRESTLE_SOURCE_RESOURCES ""
#endif

namespace trestle
{

std::vector<std::filesystem::path> dataDirectories()
{
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("TRESTLE_DATA_DIR"); env && *env)
    candidates.emplace_back(env);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    candidates.push_back(exe.parent_path().parent_path() / "share" / "trestle");
  if (*TRESTLE_SOURCE_RESOURCES)
    candidates.emplace_back(TRESTLE_SOURCE_RESOURCES);
  std::vector<std::filesystem::path> existing;
  for (auto& c : candidates)
    if (std::filesystem::is_directory(c, ec))
      existing.push_back(std::move(c));
  return existing;
}

std::optional<std::filesystem::path> findDataFile(const std::filesystem::path& relative)
{
  std::error_code ec;
  for (const auto& dir : dataDirectories())
    if (std::filesystem::exists(dir / relative, ec))
      return dir / relative;
  return std::nullopt;
}

} // namespace trestle
