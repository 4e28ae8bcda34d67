#pragma once
// PCD through PCL (ascii, binary, binary_compressed): every field becomes a column.

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"

#include <filesystem>

namespace trestle
{

PointCloud readPcd(const std::filesystem::path& file, Progress* progress = nullptr);
void writePcd(const PointCloud& cloud, const std::filesystem::path& file, PcdEncoding encoding,
  Progress* progress = nullptr);

} // namespace trestle
