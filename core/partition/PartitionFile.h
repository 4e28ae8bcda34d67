#pragma once
// The partition file (.tpart): a 64-byte header (magic "TRSTPART", format version, payload size,
// payload checksum, header checksum) followed by the payload (parameters, voxels, levels, each
// array as a length and raw little-endian values). Written to a temporary file beside the
// target, synced and renamed, so a failed or cancelled write leaves nothing half-written.

#include "core/partition/Partition.h"

#include <filesystem>

namespace trestle
{

class Progress;

/// 2: adds the ground method and RANSAC threshold after the ground opening radius (version 1
/// files are still read; their ground was always the terrain model).
inline constexpr std::uint32_t kPartitionFileVersion = 2;

/// Writes atomically; throws FileError (or Cancelled, leaving no file behind). `formatVersion`
/// 1 writes the previous format for older readers; it cannot record a RANSAC ground, so such a
/// partition is refused with Error (nothing written).
void writePartition(const Partition& partition, const std::filesystem::path& file,
  Progress* progress = nullptr, std::uint32_t formatVersion = kPartitionFileVersion);

/// Reads and verifies a partition file. Throws FileError for a file that is not a partition,
/// truncated, corrupted (checksum or inconsistent indices) or from a newer format version.
Partition readPartition(const std::filesystem::path& file, Progress* progress = nullptr);

/// True when the file starts with the partition magic (cheap; does not verify the rest).
bool isPartitionFile(const std::filesystem::path& file);

} // namespace trestle
