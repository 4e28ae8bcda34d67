#pragma once
// Number parsing for the text readers (ASCII PLY, XYZ/CSV): std::from_chars, which is exact,
// locale-free and several times faster than strtod or streams.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace trestle::text
{

inline bool isBlank(char c) noexcept
{
  return c == ' ' || c == '\t' || c == '\r';
}

inline const char* skipBlanks(const char* p, const char* end) noexcept
{
  while (p < end && isBlank(*p))
    ++p;
  return p;
}

/// True when [begin, end) holds only blanks.
inline bool isBlankLine(const char* begin, const char* end) noexcept
{
  return skipBlanks(begin, end) == end;
}

/// Parses one number of type T starting at p (no leading blanks); moves p past it. Integers
/// written with a fraction or exponent ("3.0", "1e2") are accepted when the value is integral
/// and in range. Returns false when no valid number of that type starts at p.
template <class T>
bool parseNumber(const char*& p, const char* end, T& out) noexcept
{
  const char* s = p;
  if (s < end && *s == '+')
    ++s;
  if constexpr (std::is_floating_point_v<T>)
  {
    auto [ptr, ec] = std::from_chars(s, end, out);
    if (ec == std::errc::result_out_of_range)
    {
      // Denormal or huge: let the caller see 0 or infinity rather than a parse error.
      double d = 0;
      auto r = std::from_chars(s, end, d);
      if (r.ptr == s)
        return false;
      out = static_cast<T>(d);
      p = r.ptr;
      return true;
    }
    if (ec != std::errc())
      return false;
    p = ptr;
    return true;
  }
  else
  {
    using Wide = std::conditional_t<std::is_signed_v<T>, std::int64_t, std::uint64_t>;
    Wide w = 0;
    auto [ptr, ec] = std::from_chars(s, end, w);
    if (ec == std::errc() && (ptr == end || (*ptr != '.' && *ptr != 'e' && *ptr != 'E')))
    {
      if (w < static_cast<Wide>(std::numeric_limits<T>::lowest()) ||
        w > static_cast<Wide>(std::numeric_limits<T>::max()))
        return false;
      out = static_cast<T>(w);
      p = ptr;
      return true;
    }
    double d = 0;
    auto r = std::from_chars(s, end, d);
    // Bounds as exact powers of two: double(max) of a 64-bit type rounds up to 2^64 (or 2^63),
    // which would let an out-of-range value through to an undefined conversion.
    const double limit = std::ldexp(1.0, std::numeric_limits<T>::digits);
    const double lowest = std::is_signed_v<T> ? -limit : 0.0;
    if (r.ec != std::errc() || d != std::floor(d) || d < lowest || d >= limit)
      return false;
    out = static_cast<T>(d);
    p = r.ptr;
    return true;
  }
}

} // namespace trestle::text
