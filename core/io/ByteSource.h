#pragma once
// A file or memory buffer read in chunks. Readers stream through it with a bounded buffer instead
// of mapping or slurping the whole file, so peak memory stays the size of the columns they fill.

#include <cstddef>
#include <cstdint>
#include <string>

namespace trestle
{

class ByteSource
{
public:
  virtual ~ByteSource() = default;
  /// Total bytes available.
  virtual std::uint64_t size() const noexcept = 0;
  /// Returns bytes [offset, offset + length) (clamped to size()); valid until the next call.
  /// `length` is the number of bytes actually returned. Throws FileError on a read failure.
  virtual const char* view(std::uint64_t offset, std::size_t& length) = 0;
  /// The name used in error messages (a path, or a label for memory buffers).
  virtual const std::string& name() const noexcept = 0;
};

} // namespace trestle
