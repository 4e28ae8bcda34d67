#pragma once
// Where Trestle's shipped data (schemas, models, demo bridge, translations) is found at run time:
// $TRESTLE_DATA_DIR, then <executable>/../share/trestle (installed), then the source tree's
// resources/ (a build that was not installed).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace trestle
{

/// Folders searched for shipped data, in order; only existing ones.
std::vector<std::filesystem::path> dataDirectories();
/// The first existing `relative` path (e.g. "models/bridge-spt.tmodel") under dataDirectories().
std::optional<std::filesystem::path> findDataFile(const std::filesystem::path& relative);

/// The one rule every front end (window, infer, batch) uses to pick a model: `given` (an option)
/// when not empty; else $TRESTLE_MODEL; else the shipped models/bridge-spt.tmodel in the data
/// folders; else the first *.tmodel (by name) in a models/ data folder. Empty when none exists.
std::optional<std::filesystem::path> findModelFile(const std::string& given = {});
/// findModelFile(), or an Error naming the places looked in ("`what`: no model ...").
std::filesystem::path requireModelFile(const std::string& given, const std::string& what);

} // namespace trestle
