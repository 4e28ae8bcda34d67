#pragma once
// Writes a PointCloud as PLY (ascii, binary little or big endian): x, y, z, then every column
// with its own name and type, then the class and prediction columns under the name and type they
// were read with (FieldOrigin). Comments and obj_info kept by the reader are written back.
//
// Coordinates are written in world units. They are written as double when the cloud was read
// from double x, y, z (metadata ply.xyz_type = double) or when float would move some point by more
// than 0.1 mm (a non-zero origin with georeferenced or finely offset coordinates); otherwise as
// float, which is exact whenever the origin is zero or the cloud came from a float PLY.
// 64-bit integer columns are written as int64/uint64 (an extension most PLY readers lack).

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace trestle
{

class Progress;

class PlyWriter
{
public:
  PlyWriter(const PointCloud& cloud, PlyEncoding encoding);
  void write(const std::filesystem::path& file, Progress* progress);

  /// True when x, y, z are written as double (see the rule above).
  static bool needsDoubleCoordinates(const PointCloud& cloud);

  enum class Source
  {
    Coordinate,
    Column,
    Labels,
    Prediction
  };
  struct Field
  {
    std::string name;
    ScalarType type;
    Source source;
    int coordinate = -1;
    const void* data = nullptr;
    std::size_t offset = 0; ///< in a binary record
  };

private:
  std::string header() const;
  void writeBinary(class OutputFile& out, std::uint64_t bodyOffset, Progress* progress) const;
  void writeAscii(class OutputFile& out, Progress* progress) const;

  const PointCloud& cloud_;
  PlyEncoding encoding_;
  std::vector<Field> fields_;
  std::size_t stride_ = 0;
};

} // namespace trestle
