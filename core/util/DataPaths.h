#pragma once
// Where Trestle's shipped data (schemas, models, demo bridge, translations) is found at run time:
// $TRESTLE_DATA_DIR, then <executable>/../share/trestle (installed), then the source tree's
// resources/ (a build that was not installed).

#include <filesystem>
#include <optional>
#include <vector>

namespace trestle
{

/// Folders searched for shipped data, in order; only existing ones.
std::vector<std::filesystem::path> dataDirectories();
/// The first existing `relative` path (e.g. "models/bridge-spt.tmodel") under dataDirectories().
std::optional<std::filesystem::path> findDataFile(const std::filesystem::path& relative);

} // namespace trestle
