#pragma once
// A fast 64-bit checksum of byte blocks (written here: word-wise multiply-rotate mixing with a
// final avalanche), for partition files and cloud digests. Not cryptographic; it detects
// corruption and truncation.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace trestle
{

class Checksum
{
public:
  void add(const void* data, std::size_t bytes) noexcept
  {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= bytes; i += 8)
    {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      mix(w);
    }
    std::uint64_t tail = 0;
    std::memcpy(&tail, p + i, bytes - i);
    mix(tail ^ (std::uint64_t(bytes) << 56));
  }
  std::uint64_t value() const noexcept
  {
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

private:
  void mix(std::uint64_t w) noexcept
  {
    state_ ^= w * 0x9e3779b97f4a7c15ULL;
    state_ = ((state_ << 29) | (state_ >> 35)) * 0xc2b2ae3d27d4eb4fULL;
  }
  std::uint64_t state_ = 0x2545f4914f6cdd1dULL;
};

} // namespace trestle
