#pragma once
// PLY: ascii, binary little and big endian. Every scalar vertex property becomes a column with
// its name and type; other elements (faces, ...) are walked (a truncated one is an error) and
// dropped; list properties on the vertex element are skipped with a warning.
//
// Reading: x, y, z (float, double or any integer type) go to the cloud's double origin plus float
// local coordinates. The origin is the first vertex rounded to the metre (0 per axis below 4096);
// float input stays bit-exact (an axis falls back to origin 0 when it would not), double input
// keeps sub-millimetre precision within ~16 km of the first point. Metadata: ply.format (encoding
// name), ply.xyz_type (float/double), ply.comments, ply.obj_info. Zero vertices is a valid empty
// cloud. Binary bodies are streamed through 1 MB slices per thread, never mapped or slurped.
//
// Writing: x, y, z, the columns, then labels and prediction under their FieldOrigin name and type.
// x, y, z are double when the source was double or when float would move a point by more than
// 0.1 mm (non-zero origin with georeferenced coordinates), float otherwise (see PlyWriter.h).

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
