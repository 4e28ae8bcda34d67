#pragma once
// A file or memory buffer read in chunks. Readers stream through it with a bounded buffer instead
// of mapping or slurping the whole file, so peak memory stays the size of the columns they fill.

#include "core/util/Array.h"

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
  /// Like view(), but safe to call from several threads at once: a file is read into `scratch`
  /// (grown as needed and reused by the caller), memory is returned in place.
  virtual const char* viewAt(std::uint64_t offset, std::size_t& length, Array<char>& scratch) const = 0;
  /// The name used in error messages (a path, or a label for memory buffers).
  virtual const std::string& name() const noexcept = 0;
};

} // namespace trestle
