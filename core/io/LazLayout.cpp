#include "core/io/LazLayout.h"

#include "core/io/ByteOrder.h"
#include "core/io/LasHeader.h"
#include "core/io/LazEntropy.h"

#include <algorithm>
#include <cstring>

namespace trestle::laz
{
namespace
{
std::string at(std::uint64_t offset)
{
  return "byte " + std::to_string(offset);
}
} // namespace

std::string LaszipVlr::version() const
{
  return "LASzip " + std::to_string(versionMajor) + "." + std::to_string(versionMinor) + "." +
         std::to_string(revision);
}

LaszipVlr parseLaszipVlr(const std::uint8_t* p, std::size_t size, std::size_t recordLength)
{
  constexpr std::size_t kFixed = 34;
  if (size < kFixed)
    throw las::Invalid("has a LASzip record of " + std::to_string(size) +
                       " bytes, too short to describe its compression");
  LaszipVlr v;
  v.compressor = loadLittle<std::uint16_t>(p);
  v.coder = loadLittle<std::uint16_t>(p + 2);
  v.versionMajor = p[4];
  v.versionMinor = p[5];
  v.revision = loadLittle<std::uint16_t>(p + 6);
  v.options = loadLittle<std::uint32_t>(p + 8);
  v.chunkSize = loadLittle<std::uint32_t>(p + 12);
  const std::uint16_t count = loadLittle<std::uint16_t>(p + 32);
  if (size < kFixed + 6u * count)
    throw las::Invalid("has a LASzip record that lists " + std::to_string(count) +
                       " items but holds only " + std::to_string((size - kFixed) / 6));
  for (std::uint16_t i = 0; i < count; ++i)
  {
    const std::uint8_t* it = p + kFixed + 6 * i;
    v.items.push_back({ loadLittle<std::uint16_t>(it), loadLittle<std::uint16_t>(it + 2),
                        loadLittle<std::uint16_t>(it + 4) });
  }
  const std::string writer = " (its LASzip record names version " + v.version().substr(7) + ")";
  if (v.coder != 0)
    throw las::Invalid("uses LASzip coder " + std::to_string(v.coder) +
                       "; only the arithmetic coder (0) exists" + writer);
  if (v.compressor == kPointwise)
    throw las::Invalid("uses LASzip's unchunked pointwise compressor (1) of LASzip 1.x, which "
                       "Trestle does not decode" + writer +
                       "; re-compress it with a current LASzip or write plain LAS");
  if (v.compressor != kPointwiseChunked && v.compressor != kLayeredChunked)
    throw las::Invalid("uses LASzip compressor " + std::to_string(v.compressor) +
                       ", which does not exist (1 pointwise, 2 pointwise chunked, 3 layered "
                       "chunked)" + writer);
  if (const std::string why = unsupportedReason(v.items); !why.empty())
    throw las::Invalid(why + writer);
  if ((v.compressor == kLayeredChunked) != isLayered(v.items))
    throw las::Invalid("uses LASzip compressor " + std::to_string(v.compressor) +
                       " with items of the other LAS generation" + writer);
  std::size_t bytes = 0;
  for (const auto& it : v.items)
    bytes += it.size;
  if (bytes != recordLength)
    throw las::Invalid("has LASzip items of " + std::to_string(bytes) +
                       " bytes per point, but point records of " + std::to_string(recordLength) +
                       " bytes");
  if (v.chunkSize == 0)
    throw las::Invalid("has a LASzip chunk size of 0 points");
  return v;
}

std::vector<Chunk> readChunkTable(const LaszipVlr& vlr,
                                  std::uint64_t pointDataOffset,
                                  std::uint64_t dataEnd,
                                  std::uint64_t fileSize,
                                  std::uint64_t pointCount,
                                  const ReadAt& read)
{
  std::vector<std::uint8_t> scratch;
  if (pointDataOffset + 8 > dataEnd)
    throw las::Invalid("ends before the offset of its chunk table (" + at(pointDataOffset) + ")");
  std::int64_t tableStart = loadLittle<std::int64_t>(read(pointDataOffset, 8, scratch));
  if (tableStart == -1)
  {
    // A writer that could not seek back leaves -1 and puts the offset in the last 8 bytes.
    if (fileSize < 8)
      throw las::Invalid("is too short for a chunk table");
    tableStart = loadLittle<std::int64_t>(read(fileSize - 8, 8, scratch));
  }
  const std::uint64_t firstChunk = pointDataOffset + 8;
  if (tableStart < static_cast<std::int64_t>(firstChunk) ||
      static_cast<std::uint64_t>(tableStart) + 8 > dataEnd)
    throw las::Invalid("has a chunk table offset of " + std::to_string(tableStart) +
                       " (read at " + at(pointDataOffset) + "), outside its point data (bytes " +
                       std::to_string(firstChunk) + " to " + std::to_string(dataEnd) +
                       "): the file is truncated or its chunk table offset is wrong");
  const auto start = static_cast<std::uint64_t>(tableStart);
  const std::uint8_t* head = read(start, 8, scratch);
  const std::uint32_t version = loadLittle<std::uint32_t>(head);
  const std::uint32_t count = loadLittle<std::uint32_t>(head + 4);
  if (version != 0)
    throw las::Invalid("has a chunk table of version " + std::to_string(version) + " at " +
                       at(start) + " (only version 0 exists): the chunk table offset is wrong");
  const std::uint64_t expected =
    vlr.variableChunks() ? 0 : (pointCount + vlr.chunkSize - 1) / vlr.chunkSize;
  if (!vlr.variableChunks() && count != expected)
    throw las::Invalid("has a chunk table at " + at(start) + " listing " + std::to_string(count) +
                       " chunks, where " + std::to_string(pointCount) + " points in chunks of " +
                       std::to_string(vlr.chunkSize) + " need " + std::to_string(expected));
  // Every chunk takes at least a byte: a count beyond the bytes there is a corrupt table.
  if (count > start - firstChunk)
    throw las::Invalid("has a chunk table at " + at(start) + " listing " + std::to_string(count) +
                       " chunks in " + std::to_string(start - firstChunk) + " bytes of points");

  std::vector<Chunk> chunks(count);
  if (count > 0)
  {
    // An entry takes at most a few bytes; a wrong offset must not make us read the whole file.
    const std::size_t tableBytes = static_cast<std::size_t>(
      std::min<std::uint64_t>(dataEnd - start - 8, 64 + 24ull * count));
    const std::uint8_t* table = read(start + 8, tableBytes, scratch);
    ArithmeticDecoder dec;
    dec.init(table, tableBytes);
    IntegerCoder ic(32, 2);
    ic.init();
    std::int32_t lastPoints = 0, lastBytes = 0;
    for (auto& c : chunks)
    {
      if (vlr.variableChunks())
        c.points = static_cast<std::uint32_t>(lastPoints = ic.decompress(dec, lastPoints, 0));
      c.bytes = static_cast<std::uint32_t>(lastBytes = ic.decompress(dec, lastBytes, 1));
    }
    if (dec.overrun() > 0 || dec.broken())
      throw las::Invalid("has a chunk table at " + at(start) +
                         " that ends before its " + std::to_string(count) +
                         " entries: the file is truncated");
  }
  std::uint64_t offset = firstChunk, first = 0;
  for (std::size_t i = 0; i < chunks.size(); ++i)
  {
    Chunk& c = chunks[i];
    if (!vlr.variableChunks())
      c.points = std::min<std::uint64_t>(vlr.chunkSize, pointCount - first);
    c.offset = offset;
    c.firstPoint = first;
    if (c.bytes == 0 || c.bytes > start - offset)
      throw las::Invalid("has a corrupt chunk table at " + at(start) + ": chunk " +
                         std::to_string(i + 1) + " of " + std::to_string(count) + " (at " +
                         at(offset) + ") is given " + std::to_string(c.bytes) +
                         " bytes, but the chunk table starts " + std::to_string(start - offset) +
                         " bytes later");
    offset += c.bytes;
    first += c.points;
  }
  if (first != pointCount)
    throw las::Invalid("has a chunk table at " + at(start) + " whose chunks hold " +
                       std::to_string(first) + " points, where the header gives " +
                       std::to_string(pointCount));
  return chunks;
}

} // namespace trestle::laz
