#pragma once
// The list of bridges of a batch (`trestle-cli batch MANIFEST`): a text file of cloud paths (one
// per line, '#' comments; the name is the file's stem), a CSV with a header naming the columns
// `name`, `path` (or `cloud`) and optionally `truth`, or JSON (an array of objects, or an object
// with a "bridges" array, with the same keys). Relative paths are relative to the manifest's
// folder. `truth` is either a cloud file whose class column is the truth, or the name of a column
// of the bridge's own cloud.
//
// Reading never stops at a bad entry: entries that cannot run (duplicate or unusable name, no
// path) are kept with `problem` set, so the batch reports them and runs the others.

#include <filesystem>
#include <string>
#include <vector>

namespace trestle::batch
{

struct BridgeEntry
{
  std::string name; ///< unique in the manifest; a file-name-safe word ([A-Za-z0-9._-])
  std::filesystem::path cloud; ///< absolute
  std::string truth; ///< empty, an absolute truth cloud path, or a column name of `cloud`
  bool truthIsColumn = false;
  int line = 0; ///< where the entry is in the manifest (1-based line, or JSON array index + 1)
  std::string problem; ///< why it cannot run; empty when it can
};

struct Manifest
{
  std::filesystem::path file;
  std::vector<BridgeEntry> bridges; ///< manifest order (a bridge's index is its Slurm task id)
  /// Index of the bridge called `name`, or -1.
  int find(const std::string& name) const;
};

/// Reads a manifest (format from the extension: .json, .csv, anything else a list of paths).
/// Throws FileError when the file cannot be read or is not JSON/CSV of the expected shape.
Manifest readManifest(const std::filesystem::path& file);

/// Parses manifest text; `folder` resolves relative paths, `format` is "json", "csv" or "text".
Manifest parseManifest(const std::string& text, const std::string& format,
  const std::filesystem::path& folder);

/// Whether `name` can name a bridge's output folder (non-empty, [A-Za-z0-9._-], not "." / "..").
bool isValidBridgeName(const std::string& name);

} // namespace trestle::batch
