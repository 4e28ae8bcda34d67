#pragma once
// LAS 1.2-1.4, point formats 0-3 and 6-8, extra bytes kept as columns; LAZ (LASzip-compressed
// LAS, the same formats) read through the same path. Integer coordinates are scaled and offset into
// double world coordinates and stored as float around a double origin.

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace trestle
{

/// Reads LAS or LAZ (told apart by the header, not the name).
PointCloud readLas(const std::filesystem::path& file, Progress* progress = nullptr);
PointCloud readLasBuffer(const void* data, std::size_t size, const std::string& name);
void writeLas(const PointCloud& cloud, const std::filesystem::path& file,
  Progress* progress = nullptr);
/// LAZ: the records writeLas would write, LASzip-compressed (point10/gpstime11/rgb12 items for
/// formats 0-3, layered point14/rgb14/rgbnir14 for 6-8, extra bytes compressed too).
void writeLaz(const PointCloud& cloud, const std::filesystem::path& file,
  Progress* progress = nullptr, std::uint32_t chunkPoints = 50000);

} // namespace trestle
