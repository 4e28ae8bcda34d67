#pragma once
// The header of a PLY file: encoding, elements with their properties, comments. Parsed once and
// checked (known types, counts, a vertex element with x, y, z) before any body byte is read.

#include "core/cloud/ScalarType.h"
#include "core/io/CloudIO.h"

#include <cstdint>
#include <string>
#include <vector>

namespace trestle
{

class ByteSource;

struct PlyProperty
{
  std::string name;
  ScalarType type = ScalarType::Float32; ///< value type; the item type for lists
  bool isList = false;
  ScalarType countType = ScalarType::UInt8; ///< lists only
};

struct PlyElement
{
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;

  bool hasLists() const noexcept;
  /// Bytes per record in binary encodings; only meaningful without lists.
  std::size_t stride() const noexcept;
};

struct PlyHeader
{
  PlyEncoding encoding = PlyEncoding::BinaryLittleEndian;
  std::vector<PlyElement> elements;
  std::vector<std::string> comments;
  std::vector<std::string> objInfo;
  std::uint64_t bodyOffset = 0; ///< first byte after the end_header line
  std::size_t vertexElement = 0; ///< index into elements
};

/// Reads and validates the header; throws FileError naming the source and the problem.
PlyHeader parsePlyHeader(ByteSource& source);

/// "ascii", "binary_little_endian", "binary_big_endian".
const char* plyEncodingName(PlyEncoding encoding) noexcept;

} // namespace trestle
