#pragma once
// Decoding and encoding of one LAZ chunk from and to plain LAS point records. A chunk is
// independent of every other (its models start afresh), so chunks are coded in parallel, one
// ChunkDecoder / ChunkEncoder per thread. Both directions run the same model code.
//
// Supported items (LASzip VLR item type / version):
//   point10 (6/2), gpstime11 (7/2), rgb12 (8/2), byte (0/2)            -> point formats 0-3
//   point14 (10/3,4), rgb14 (11/3,4), rgbnir14 (12/3,4), byte14 (14/3,4) -> point formats 6-8
// Waveform packets (9, 13) and the version-1 items of LASzip 1.x are refused by name.
// Internal to core/io.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace trestle::laz
{

enum ItemType : std::uint16_t
{
  kByte = 0,
  kPoint10 = 6,
  kGpsTime11 = 7,
  kRgb12 = 8,
  kWavePacket13 = 9,
  kPoint14 = 10,
  kRgb14 = 11,
  kRgbNir14 = 12,
  kWavePacket14 = 13,
  kByte14 = 14,
};

struct Item
{
  std::uint16_t type = 0;
  std::uint16_t size = 0;
  std::uint16_t version = 0;
};

/// A readable name for an item, e.g. "point14 v3".
std::string itemName(const Item& item);

/// Why this item list cannot be decoded, or an empty string when it can.
std::string unsupportedReason(const std::vector<Item>& items);

/// True for item lists coded in layers (LAS 1.4 point14 and the items that follow it).
bool isLayered(const std::vector<Item>& items);

class ChunkDecoder
{
public:
  /// `items` must have passed unsupportedReason().
  explicit ChunkDecoder(const std::vector<Item>& items);
  ~ChunkDecoder();
  ChunkDecoder(const ChunkDecoder&) = delete;
  ChunkDecoder& operator=(const ChunkDecoder&) = delete;

  /// Sum of the item sizes: the bytes of one decoded record.
  std::size_t recordBytes() const;

  /// Decodes `points` points from the `size` bytes at `data` into `records` (one record every
  /// `stride` bytes, stride >= recordBytes()). Throws las::Invalid naming what is wrong when the
  /// chunk is shorter than its points need or its streams are corrupt.
  void decode(const std::uint8_t* data,
              std::size_t size,
              std::size_t points,
              std::uint8_t* records,
              std::size_t stride);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class ChunkEncoder
{
public:
  /// `items` must have passed unsupportedReason(); version-3 items are written for LAS 1.4.
  explicit ChunkEncoder(const std::vector<Item>& items);
  ~ChunkEncoder();
  ChunkEncoder(const ChunkEncoder&) = delete;
  ChunkEncoder& operator=(const ChunkEncoder&) = delete;

  /// Encodes `points` records (one every `stride` bytes) into `out` (replaced).
  void encode(const std::uint8_t* records,
              std::size_t points,
              std::size_t stride,
              std::vector<std::uint8_t>& out);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The items LASzip uses for a LAS point format (0-3, 6-8) with `extraBytes` bytes beyond the
/// standard record.
std::vector<Item> itemsForPointFormat(int pointFormat, std::size_t extraBytes);

} // namespace trestle::laz
