#pragma once
// LAS 1.2-1.4, point formats 0-3 and 6-8, extra bytes kept as columns. Integer coordinates are
// scaled and offset into double world coordinates and stored as float around a double origin.
// LAZ is recognised and refused with a message that says how to decompress it.

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"

#include <cstddef>
#include <filesystem>
#include <string>

namespace trestle
{

PointCloud readLas(const std::filesystem::path& file, Progress* progress = nullptr);
PointCloud readLasBuffer(const void* data, std::size_t size, const std::string& name);
void writeLas(const PointCloud& cloud, const std::filesystem::path& file,
  Progress* progress = nullptr);
/// The message given for a LAZ file.
std::string lazNotSupportedMessage();

} // namespace trestle
