#pragma once
// Splits a run of complete text lines into blocks and numbers the data rows in each, so that the
// rows of every block can be parsed in parallel straight into their place in the columns.

#include "core/io/TextNumbers.h"

#include <cstddef>
#include <cstring>
#include <vector>

#include <tbb/parallel_for.h>

namespace trestle
{

struct LineBlock
{
  const char* begin;
  const char* end;
  std::size_t rows = 0; ///< data rows in the block
  std::size_t firstRow = 0; ///< index of its first row within the run
};

/// Calls f(lineBegin, lineEnd) for every line of [begin, end), without the newline.
template <class F>
void forEachLine(const char* begin, const char* end, F&& f)
{
  const char* p = begin;
  while (p < end)
  {
    const char* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    const char* lineEnd = nl ? nl : end;
    f(p, lineEnd);
    p = nl ? nl + 1 : end;
  }
}

/// Cuts [begin, end) at line ends into blocks of about `blockBytes` and counts in parallel the
/// lines for which isRow(lineBegin, lineEnd) holds.
template <class IsRow>
std::vector<LineBlock> splitLineBlocks(const char* begin, const char* end, IsRow&& isRow,
  std::size_t blockBytes = 256 << 10)
{
  std::vector<LineBlock> blocks;
  const char* p = begin;
  while (p < end)
  {
    const char* cut = p + blockBytes < end ? p + blockBytes : end;
    if (cut < end)
    {
      const char* nl = static_cast<const char*>(std::memchr(cut, '\n', static_cast<std::size_t>(end - cut)));
      cut = nl ? nl + 1 : end;
    }
    blocks.push_back({ p, cut });
    p = cut;
  }
  tbb::parallel_for(std::size_t{ 0 }, blocks.size(), [&](std::size_t b) {
    std::size_t rows = 0;
    forEachLine(blocks[b].begin, blocks[b].end, [&](const char* lb, const char* le) { rows += isRow(lb, le); });
    blocks[b].rows = rows;
  });
  std::size_t row = 0;
  for (auto& b : blocks)
  {
    b.firstRow = row;
    row += b.rows;
  }
  return blocks;
}

} // namespace trestle
