#include "core/util/DataPaths.h"

#include "core/util/Error.h"

#include <algorithm>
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

std::optional<std::filesystem::path> findModelFile(const std::string& given)
{
  if (!given.empty())
    return std::filesystem::path(given);
  if (const char* configured = std::getenv("TRESTLE_MODEL"); configured && *configured)
    return std::filesystem::path(configured);
  if (auto shipped = findDataFile("models/bridge-spt.tmodel"))
    return shipped;
  std::error_code ec;
  for (const auto& dir : dataDirectories())
  {
    std::vector<std::filesystem::path> models;
    for (const auto& entry : std::filesystem::directory_iterator(dir / "models", ec))
      if (entry.path().extension() == ".tmodel")
        models.push_back(entry.path());
    if (!models.empty())
      return *std::min_element(models.begin(), models.end());
  }
  return std::nullopt;
}

std::filesystem::path requireModelFile(const std::string& given, const std::string& what)
{
  if (auto found = findModelFile(given))
    return *found;
  throw Error(what + ": no --model given, $TRESTLE_MODEL is not set, and no model is in the data "
    "folders' models/ (share/trestle, resources/, $TRESTLE_DATA_DIR)");
}

} // namespace trestle
