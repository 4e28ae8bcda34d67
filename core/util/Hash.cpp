#include "core/util/Hash.h"

#include "core/util/Error.h"

#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <tbb/parallel_for.h>
#include <unistd.h>
#include <vector>

namespace trestle
{
namespace
{
constexpr std::uint64_t kMul = 0x9fb21c651e98df25ull;

inline std::uint64_t mix(std::uint64_t h)
{
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}
} // namespace

std::uint64_t hashBytes(const void* data, std::size_t size, std::uint64_t seed)
{
  // Four independent lanes over 8-byte words keep the multiplier pipeline busy.
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint64_t lane[4] = { seed ^ 0x243f6a8885a308d3ull, seed ^ 0x13198a2e03707344ull,
    seed ^ 0xa4093822299f31d0ull, seed ^ 0x082efa98ec4e6c89ull };
  std::size_t i = 0;
  for (; i + 32 <= size; i += 32)
    for (int k = 0; k < 4; ++k)
    {
      std::uint64_t w;
      std::memcpy(&w, p + i + 8 * k, 8);
      lane[k] = (lane[k] ^ w) * kMul;
      lane[k] ^= lane[k] >> 29;
    }
  std::uint64_t h = mix(lane[0]) ^ (mix(lane[1]) * 3) ^ (mix(lane[2]) * 5) ^ (mix(lane[3]) * 7);
  for (; i + 8 <= size; i += 8)
  {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = mix(h ^ w);
  }
  std::uint64_t tail = 0;
  for (int shift = 0; i < size; ++i, shift += 8)
    tail |= static_cast<std::uint64_t>(p[i]) << shift;
  return mix(h ^ tail ^ (static_cast<std::uint64_t>(size) * kMul));
}

void StreamHasher::update(const void* data, std::size_t size)
{
  state_ = mix(state_ ^ hashBytes(data, size, length_));
  length_ += size;
}

std::uint64_t StreamHasher::digest() const noexcept
{
  return mix(state_ ^ length_);
}

std::string toHex(std::uint64_t value)
{
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(value));
  return buf;
}

std::string fileChecksum(const std::filesystem::path& file)
{
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw FileError(file, std::string("cannot be opened: ") + std::strerror(errno));
  struct stat st{};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
  {
    ::close(fd);
    throw FileError(file, "is not a regular file");
  }
  constexpr std::size_t kBlock = 8u << 20;
  const auto size = static_cast<std::size_t>(st.st_size);
  const std::size_t blocks = (size + kBlock - 1) / kBlock;
  std::vector<std::uint64_t> digests(blocks, 0);
  bool failed = false;
  tbb::parallel_for(std::size_t{ 0 }, blocks, [&](std::size_t b) {
    std::vector<unsigned char> buf(kBlock);
    const std::size_t offset = b * kBlock;
    const std::size_t want = std::min(kBlock, size - offset);
    std::size_t got = 0;
    while (got < want)
    {
      ssize_t r = ::pread(fd, buf.data() + got, want - got, static_cast<off_t>(offset + got));
      if (r <= 0)
      {
        failed = true;
        return;
      }
      got += static_cast<std::size_t>(r);
    }
    digests[b] = hashBytes(buf.data(), want, b);
  });
  ::close(fd);
  if (failed)
    throw FileError(file, "could not be read to the end");
  StreamHasher h;
  h.update(digests.data(), digests.size() * sizeof(std::uint64_t));
  h.update(&size, sizeof size);
  return toHex(h.digest());
}

} // namespace trestle
