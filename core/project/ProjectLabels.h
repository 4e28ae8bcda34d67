#pragma once
// A project's cloud with its current labels, read without a window: the cloud the project
// references (or a copy of it elsewhere), its base labels, and the applied edits of its journal
// replayed in order: what the window shows after opening it. `trestle-cli export` reads projects
// with it.

#include "core/cloud/PointCloud.h"

#include <filesystem>

namespace trestle
{

class Progress;

/// Throws FileError when the project cannot be read, its cloud is missing or changed since the
/// project was made (a moved cloud can be given as `cloudFile`), or the point counts differ.
PointCloud readProjectCloud(const std::filesystem::path& project,
  const std::filesystem::path& cloudFile = {}, Progress* progress = nullptr);

} // namespace trestle
