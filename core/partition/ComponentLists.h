#pragma once
// Elements grouped by component (a CSR by counting sort): for cut pursuit's components and the
// contact refinement's superpoints.

#include <cstdint>
#include <vector>

namespace trestle
{

/// Elements grouped by component, ascending within each.
struct ComponentLists
{
  std::vector<std::uint64_t> start; ///< component c holds vertices[start[c], start[c + 1])
  std::vector<std::uint32_t> vertices;
  std::uint32_t size(std::uint32_t c) const { return std::uint32_t(start[c + 1] - start[c]); }
  const std::uint32_t* begin(std::uint32_t c) const { return vertices.data() + start[c]; }
  const std::uint32_t* end(std::uint32_t c) const { return vertices.data() + start[c + 1]; }
};

/// Fills `lists` from `comp` (element -> component, `count` components), reusing its buffers
/// and `cursor`: on millions of elements a fresh list per call is a fresh mmap'd block that the
/// kernel has to fault in and zero every time.
inline void groupComponents(const std::vector<std::uint32_t>& comp, std::uint32_t count,
  ComponentLists& lists, std::vector<std::uint64_t>& cursor)
{
  lists.start.assign(std::size_t(count) + 1, 0);
  for (std::uint32_t c : comp)
    ++lists.start[c + 1];
  for (std::uint32_t c = 0; c < count; ++c)
    lists.start[c + 1] += lists.start[c];
  lists.vertices.resize(comp.size());
  cursor.assign(lists.start.begin(), lists.start.end() - 1);
  for (std::uint32_t v = 0; v < comp.size(); ++v)
    lists.vertices[cursor[comp[v]]++] = v;
}

} // namespace trestle
