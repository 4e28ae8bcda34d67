#pragma once
// Where a LAZ file keeps its points: the LASzip VLR (compressor, item list, chunk size) and the
// chunk table (byte size and point count of every chunk). Both are read before any point, so a
// damaged table is an error naming its byte offset, and the chunks can be decoded in parallel.
// Internal to core/io.

#include "core/io/LazChunk.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace trestle::laz
{

inline constexpr std::uint16_t kLaszipRecordId = 22204;
inline constexpr const char* kLaszipUserId = "laszip encoded";

enum Compressor : std::uint16_t
{
  kNone = 0,
  kPointwise = 1,
  kPointwiseChunked = 2,
  kLayeredChunked = 3,
};

struct LaszipVlr
{
  std::uint16_t compressor = 0;
  std::uint16_t coder = 0;
  std::uint8_t versionMajor = 0, versionMinor = 0;
  std::uint16_t revision = 0;
  std::uint32_t options = 0;
  std::uint32_t chunkSize = 0; ///< points per chunk; 0xffffffff = variable (the table says)
  std::vector<Item> items;

  bool variableChunks() const { return chunkSize == 0xffffffffu; }
  /// "LASzip 3.4.3" as the file records it.
  std::string version() const;
};

/// Parses the LASzip VLR payload. Throws las::Invalid on a malformed or unsupported one (the
/// message names the compressor, coder or item, and the LASzip version that wrote the file).
LaszipVlr parseLaszipVlr(const std::uint8_t* payload, std::size_t size, std::size_t recordLength);

struct Chunk
{
  std::uint64_t offset = 0; ///< first byte in the file
  std::uint64_t bytes = 0;
  std::uint64_t firstPoint = 0;
  std::uint64_t points = 0;
};

/// Reads `n` bytes at a file offset (into scratch or in place); throws las::Invalid past the end.
using ReadAt = std::function<const std::uint8_t*(std::uint64_t offset, std::size_t n,
                                                 std::vector<std::uint8_t>& scratch)>;

/// The chunks of a LAZ file whose points start at `pointDataOffset` and end no later than
/// `dataEnd` (the file's end, or its first EVLR). Checks that the chunks tile the point data and
/// hold `pointCount` points.
std::vector<Chunk> readChunkTable(const LaszipVlr& vlr,
                                  std::uint64_t pointDataOffset,
                                  std::uint64_t dataEnd,
                                  std::uint64_t fileSize,
                                  std::uint64_t pointCount,
                                  const ReadAt& read);

} // namespace trestle::laz
