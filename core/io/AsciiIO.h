#pragma once
// ASCII XYZ/TXT/CSV as CloudCompare writes them: optional header line (with or without '//'),
// optional point-count line (checked), delimiter detected (space, tab, comma, semicolon), extra
// columns become attributes: float, or double when a value needs more than float at the decimals
// written; R, G, B become uchar red, green, blue. Unnamed columns are scalar_field_N. A header
// with no rows is a valid empty cloud; an empty file is an error. Writing: "//X Y Z names..."
// header (WriteOptions::asciiHeader), world coordinates with asciiPrecision decimals, columns in
// shortest round-trip form, labels and prediction as integers under their FieldOrigin name.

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
