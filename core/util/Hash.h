#pragma once
// Fast non-cryptographic 64-bit checksums for detecting changed or corrupted files (cloud
// references in projects, partition and model file integrity). Not for security.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace trestle
{

/// Hash of a byte range; the same bytes give the same value on every machine.
std::uint64_t hashBytes(const void* data, std::size_t size, std::uint64_t seed = 0);

/// Incremental hash: feed blocks in order; equal to hashing the blocks' digests in sequence.
class StreamHasher
{
public:
  void update(const void* data, std::size_t size);
  std::uint64_t digest() const noexcept;

private:
  std::uint64_t state_ = 0x9e3779b97f4a7c15ull;
  std::uint64_t length_ = 0;
};

/// Checksum of a whole file's contents as 16 hex digits; blocks are hashed in parallel.
/// Throws FileError when it cannot be read.
std::string fileChecksum(const std::filesystem::path& file);

std::string toHex(std::uint64_t value);

} // namespace trestle
