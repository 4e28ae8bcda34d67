#pragma once
// PLY: ascii, binary little and big endian. Every scalar vertex property becomes a column with
// its name and type; other elements (faces, ...) are skipped; list properties on the vertex
// element are skipped with a warning.

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace trestle
{

PointCloud readPly(const std::filesystem::path& file, Progress* progress = nullptr);
/// Parses a PLY held in memory; `name` is used in error messages (fuzzing, tests).
PointCloud readPlyBuffer(const void* data, std::size_t size, const std::string& name);
void writePly(const PointCloud& cloud, const std::filesystem::path& file, PlyEncoding encoding,
  Progress* progress = nullptr);

} // namespace trestle
