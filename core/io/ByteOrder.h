#pragma once
// Unaligned loads and stores of scalars in either byte order, for the binary readers and writers.

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace trestle
{

inline constexpr bool kHostIsLittleEndian = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__;

template <class T>
inline T byteSwapped(T v) noexcept
{
  static_assert(std::is_trivially_copyable_v<T>);
  if constexpr (sizeof(T) == 1)
    return v;
  else if constexpr (sizeof(T) == 2)
  {
    std::uint16_t u;
    std::memcpy(&u, &v, 2);
    u = __builtin_bswap16(u);
    std::memcpy(&v, &u, 2);
    return v;
  }
  else if constexpr (sizeof(T) == 4)
  {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    u = __builtin_bswap32(u);
    std::memcpy(&v, &u, 4);
    return v;
  }
  else
  {
    static_assert(sizeof(T) == 8);
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    u = __builtin_bswap64(u);
    std::memcpy(&v, &u, 8);
    return v;
  }
}

/// Reads a T at p; Swap = the data's byte order differs from the host's.
template <class T, bool Swap>
inline T loadScalar(const char* p) noexcept
{
  T v;
  std::memcpy(&v, p, sizeof(T));
  if constexpr (Swap)
    v = byteSwapped(v);
  return v;
}

template <class T, bool Swap>
inline void storeScalar(char* p, T v) noexcept
{
  if constexpr (Swap)
    v = byteSwapped(v);
  std::memcpy(p, &v, sizeof(T));
}

/// A little-endian T at p (LAS, LAZ and PLY's binary_little_endian).
template <class T>
inline T loadLittle(const std::uint8_t* p) noexcept
{
  return loadScalar<T, !kHostIsLittleEndian>(reinterpret_cast<const char*>(p));
}

template <class T>
inline void storeLittle(std::uint8_t* p, T v) noexcept
{
  storeScalar<T, !kHostIsLittleEndian>(reinterpret_cast<char*>(p), v);
}

} // namespace trestle
