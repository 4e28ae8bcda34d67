#pragma once
// ASCII XYZ/TXT/CSV as CloudCompare writes them: optional header line (with or without '//'),
// delimiter detected (space, tab, comma, semicolon), extra columns become attributes.

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace trestle
{

PointCloud readAscii(const std::filesystem::path& file, Progress* progress = nullptr);
PointCloud readAsciiBuffer(const void* data, std::size_t size, const std::string& name);
void writeAscii(const PointCloud& cloud, const std::filesystem::path& file,
  const WriteOptions& options, Progress* progress = nullptr);

} // namespace trestle
