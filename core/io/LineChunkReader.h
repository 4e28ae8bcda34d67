#pragma once
// Reads a text body from a ByteSource as runs of complete lines, a few MB at a time, so text
// readers can parse each run in parallel without holding the file in memory.

#include <cstddef>
#include <cstdint>

namespace trestle
{

class ByteSource;

class LineChunkReader
{
public:
  LineChunkReader(ByteSource& source, std::uint64_t offset, std::size_t chunkBytes = 8 << 20);
  /// The next run of complete lines (the last line of the source may lack its newline).
  /// Returns false at the end of the source. The view is valid until the next call.
  bool next(const char*& begin, const char*& end);
  /// Source offset of the byte after the last run returned.
  std::uint64_t offset() const noexcept { return offset_; }
  /// Continues reading from `offset` (used after a consumer stopped mid-run).
  void seek(std::uint64_t offset) noexcept { offset_ = offset; }

private:
  ByteSource& source_;
  std::uint64_t offset_;
  std::size_t chunkBytes_;
};

} // namespace trestle
