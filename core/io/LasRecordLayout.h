#pragma once
// Where each field of a LAS point record sits and which column it maps to, resolved once per file,
// plus the chunk kernels that move records to columns and back. The kernels loop field by field
// over a chunk of records (a tight strided loop per field, no per-point dispatch).
// Internal to core/io.

#include "core/cloud/ScalarType.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace trestle::las
{

/// One field of a record: a plain little-endian value, or a bit range of one byte.
struct RecordField
{
  std::string name;
  ScalarType type = ScalarType::UInt8; ///< type in the record (bit ranges are UInt8)
  std::uint16_t offset = 0;            ///< byte offset within the record
  bool bits = false;
  std::uint8_t shift = 0;
  std::uint8_t mask = 0xff;
};

/// The standard fields of a point format (0-10) after X, Y, Z, in record order.
std::vector<RecordField> standardFields(int pointFormat);

/// X, Y, Z int32 at record offsets 0, 4, 8 map to float local = X * scale + (offset - origin).
struct CoordinateMapping
{
  std::array<double, 3> scale{ 1, 1, 1 };
  std::array<double, 3> shift{ 0, 0, 0 }; ///< LAS offset minus cloud origin
};

/// A field being read into the column memory `out` (a column of `field.type`).
struct DecodeTarget
{
  RecordField field;
  void* out = nullptr;
};

/// Decodes `count` records starting at `records` into entries [first, first + count) of the
/// targets and of the interleaved xyz array.
void decodeRecords(const std::uint8_t* records,
                   std::size_t count,
                   std::size_t stride,
                   std::size_t first,
                   const CoordinateMapping& mapping,
                   float* xyz,
                   const std::vector<DecodeTarget>& targets);

/// A field being written from a source array of any scalar type. Values are multiplied by
/// `factor`, rounded (for integer fields) and clamped to the field's range (or bit mask).
struct EncodeSource
{
  RecordField field;
  const void* data = nullptr;
  ScalarType type = ScalarType::UInt8;
  double factor = 1.0;
};

/// Encodes entries [first, first + count) into zeroed `records`. X, Y, Z are computed as
/// round((local - shift) / scale); the caller has checked that they fit int32.
void encodeRecords(std::uint8_t* records,
                   std::size_t count,
                   std::size_t stride,
                   std::size_t first,
                   const CoordinateMapping& mapping,
                   const float* xyz,
                   const std::vector<EncodeSource>& sources);

} // namespace trestle::las
