#pragma once
// Compact byte encodings of a LabelEdit for the project journal: ascending point indices as
// delta varints (a brushed superpoint is mostly runs of nearby indices, ~1-2 bytes a point) and
// previous classes as (class, run length) pairs.

#include <cstdint>
#include <vector>

namespace trestle
{

std::vector<std::uint8_t> encodePointIndices(const std::vector<std::uint32_t>& ascending);
/// Throws Error on malformed input (a corrupted journal).
std::vector<std::uint32_t> decodePointIndices(const std::uint8_t* data, std::size_t size);

std::vector<std::uint8_t> encodeClassRuns(const std::vector<std::uint8_t>& classes);
std::vector<std::uint8_t> decodeClassRuns(const std::uint8_t* data, std::size_t size);

} // namespace trestle
