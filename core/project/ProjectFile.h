#pragma once
// A Trestle project on disk: an SQLite file holding the cloud reference (path, size, checksum),
// the base labels, prediction and other blobs (partition ...), and the journal of label edits.
// Every journal write is its own transaction (WAL), so a stroke is on disk when the call returns
// and a kill -9 loses nothing that was committed.

#include "core/labels/LabelEdit.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace trestle
{

class LabelHistory;

/// The point cloud file a project annotates.
struct CloudReference
{
  std::filesystem::path path; ///< absolute
  std::uint64_t fileSize = 0;
  std::string checksum; ///< fileChecksum() of the contents
  std::uint64_t pointCount = 0;
};

enum class CloudStatus
{
  Unchanged,
  Missing,
  Changed ///< size or checksum differ
};

/// Builds a reference to `file` (reads it once to checksum it).
CloudReference referenceCloud(const std::filesystem::path& file, std::uint64_t pointCount);
/// Compares a reference against what is on disk now.
CloudStatus checkCloud(const CloudReference& reference);

class ProjectFile
{
public:
  /// Format written by this build; files with a newer one are refused.
  static constexpr int kFormatVersion = 1;

  /// Creates a new project at `file`; fails if it exists. Throws FileError.
  static ProjectFile create(const std::filesystem::path& file, const CloudReference& cloud);
  /// Opens an existing project; refuses non-projects, corrupted files and newer formats.
  static ProjectFile open(const std::filesystem::path& file);

  ProjectFile(ProjectFile&&) noexcept;
  ProjectFile& operator=(ProjectFile&&) noexcept;
  ~ProjectFile();

  const std::filesystem::path& path() const noexcept;
  const CloudReference& cloud() const noexcept;
  /// Points the project at another copy of its cloud (relocation after a move).
  void setCloud(const CloudReference& cloud);

  std::optional<std::string> metadata(const std::string& key) const;
  void setMetadata(const std::string& key, const std::string& value);

  /// Named binary blobs: "labels.base", "prediction", "confidence", "partition" ...
  void storeBlob(const std::string& name, const void* data, std::size_t size);
  std::optional<std::vector<std::uint8_t>> loadBlob(const std::string& name) const;

  // ---- the edit journal ----------------------------------------------------------------------
  void recordApplied(const LabelEdit& edit);
  void recordUndone(std::uint64_t id);
  void recordRedone(std::uint64_t id);
  /// All journaled edits in id order, and how many of them are applied.
  std::pair<std::vector<LabelEdit>, std::size_t> loadHistory() const;
  /// Replaces the whole journal with `edits`, the first `applied` of them applied, in one
  /// transaction (Save As of a session that already has a history).
  void writeHistory(const std::vector<LabelEdit>& edits, std::size_t applied);
  /// Writes every event of `history` to this file as it happens.
  void attach(LabelHistory& history);

  /// Writes a consistent copy of the whole project to `target` atomically (temporary file,
  /// fsync, rename). On failure (read-only folder, full disk) `target` is left as it was.
  void saveCopyAs(const std::filesystem::path& target) const;

private:
  struct Impl;
  explicit ProjectFile(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Applies the first `applied` edits in order to a class column holding the base labels.
void replayHistory(std::uint8_t* labels, std::size_t size, const std::vector<LabelEdit>& edits,
  std::size_t applied);

} // namespace trestle
