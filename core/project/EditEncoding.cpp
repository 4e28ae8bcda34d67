#include "core/project/EditEncoding.h"

#include "core/util/Error.h"

namespace trestle
{
namespace
{
void putVarint(std::vector<std::uint8_t>& out, std::uint64_t v)
{
  while (v >= 0x80)
  {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

std::uint64_t getVarint(const std::uint8_t*& p, const std::uint8_t* end)
{
  std::uint64_t v = 0;
  for (int shift = 0; shift < 64; shift += 7)
  {
    if (p == end)
      throw Error("project journal: truncated number");
    const std::uint8_t b = *p++;
    v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
    if (!(b & 0x80))
      return v;
  }
  throw Error("project journal: malformed number");
}
} // namespace

std::vector<std::uint8_t> encodePointIndices(const std::vector<std::uint32_t>& ascending)
{
  std::vector<std::uint8_t> out;
  out.reserve(ascending.size() + 8);
  putVarint(out, ascending.size());
  std::uint64_t prev = 0;
  for (std::size_t i = 0; i < ascending.size(); ++i)
  {
    const std::uint64_t v = ascending[i];
    putVarint(out, i == 0 ? v : v - prev - 1);
    prev = v;
  }
  return out;
}

std::vector<std::uint32_t> decodePointIndices(const std::uint8_t* data, std::size_t size)
{
  const std::uint8_t* p = data;
  const std::uint8_t* end = data + size;
  const std::uint64_t n = getVarint(p, end);
  if (n > size) // every index takes at least one byte
    throw Error("project journal: point list claims more entries than it holds");
  std::vector<std::uint32_t> out;
  out.reserve(n);
  std::uint64_t prev = 0;
  for (std::uint64_t i = 0; i < n; ++i)
  {
    const std::uint64_t d = getVarint(p, end);
    const std::uint64_t v = i == 0 ? d : prev + 1 + d;
    if (v > 0xffffffffull)
      throw Error("project journal: point index out of range");
    out.push_back(static_cast<std::uint32_t>(v));
    prev = v;
  }
  if (p != end)
    throw Error("project journal: trailing bytes after a point list");
  return out;
}

std::vector<std::uint8_t> encodeClassRuns(const std::vector<std::uint8_t>& classes)
{
  std::vector<std::uint8_t> out;
  putVarint(out, classes.size());
  for (std::size_t i = 0; i < classes.size();)
  {
    std::size_t j = i + 1;
    while (j < classes.size() && classes[j] == classes[i])
      ++j;
    out.push_back(classes[i]);
    putVarint(out, j - i);
    i = j;
  }
  return out;
}

std::vector<std::uint8_t> decodeClassRuns(const std::uint8_t* data, std::size_t size)
{
  const std::uint8_t* p = data;
  const std::uint8_t* end = data + size;
  const std::uint64_t n = getVarint(p, end);
  std::vector<std::uint8_t> out;
  while (out.size() < n)
  {
    if (p == end)
      throw Error("project journal: truncated class runs");
    const std::uint8_t c = *p++;
    const std::uint64_t run = getVarint(p, end);
    if (run == 0 || run > n - out.size())
      throw Error("project journal: class run out of range");
    out.insert(out.end(), run, c);
  }
  if (p != end)
    throw Error("project journal: trailing bytes after class runs");
  return out;
}

} // namespace trestle
