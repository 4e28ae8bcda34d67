#pragma once
// Writes text rows (ASCII PLY, XYZ/CSV) formatted in parallel blocks into one reused buffer and
// written in order, so a text save costs little more than the formatting itself.

#include "core/io/OutputFile.h"
#include "core/util/Array.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include <tbb/parallel_for.h>

namespace trestle
{

/// Writes rows [0, n). formatBlock(first, count, cursors) appends the text of row first + i at
/// cursors[i] (moving it on), at most maxRowBytes per row, ending each row with '\n'.
template <class FormatBlock>
void writeTextRows(OutputFile& out, std::size_t n, std::size_t maxRowBytes,
  FormatBlock&& formatBlock, Progress* progress)
{
  constexpr std::size_t kBlockRows = 4096;
  constexpr std::size_t kChunkBytes = 8 << 20;
  const std::size_t perChunk = std::max(kBlockRows, kChunkBytes / maxRowBytes);
  Array<char> buffer(std::min(n, perChunk) * maxRowBytes + 64); // slack: to_chars bounds
  std::vector<std::size_t> used;
  for (std::size_t first = 0; first < n; first += perChunk)
  {
    const std::size_t count = std::min(perChunk, n - first);
    const std::size_t blocks = (count + kBlockRows - 1) / kBlockRows;
    used.assign(blocks, 0);
    tbb::parallel_for(std::size_t{ 0 }, blocks, [&](std::size_t b) {
      const std::size_t begin = b * kBlockRows;
      const std::size_t len = std::min(count, begin + kBlockRows) - begin;
      char* const start = buffer.data() + begin * maxRowBytes;
      std::vector<char*> cursor(len);
      for (std::size_t i = 0; i < len; ++i)
        cursor[i] = start + i * maxRowBytes;
      formatBlock(first + begin, len, cursor.data());
      // Close the gaps between rows so the block is one contiguous run.
      char* w = start;
      for (std::size_t i = 0; i < len; ++i)
      {
        char* r = start + i * maxRowBytes;
        const auto bytes = static_cast<std::size_t>(cursor[i] - r);
        if (w != r)
          std::memmove(w, r, bytes);
        w += bytes;
      }
      used[b] = static_cast<std::size_t>(w - start);
    });
    for (std::size_t b = 0; b < blocks; ++b)
      out.write(buffer.data() + b * kBlockRows * maxRowBytes, used[b]);
    reportProgress(progress, static_cast<double>(first + count) / static_cast<double>(n));
  }
}

} // namespace trestle
