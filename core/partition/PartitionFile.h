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

/// 2: adds the ground method and RANSAC threshold after the ground opening radius; 3: adds the
/// edge crease k and floor and the fine verticality weight after them; 4: the vertical spatial
/// factor; 5: the contact refinement and its margin; 6: the inlier noise factor. Older files are still
/// read: version 1 had the terrain ground, versions 1 and 2 plain distance edge weights and no
/// fine verticality (crease k 0, weight 0), versions before 4 factor 1, before 5 no contact
/// refinement, before 6 features from all neighbours (inlier noise factor 0), before 7 no
/// dissolved contact strips (contact strips 0).
inline constexpr std::uint32_t kPartitionFileVersion = 7;

/// Writes atomically; throws FileError (or Cancelled, leaving no file behind). An older
/// `formatVersion` writes that format for older readers; a partition it cannot describe (a RANSAC
/// ground in version 1, crease-weighted edges before version 3) is refused with Error and
/// nothing is written.
void writePartition(const Partition& partition, const std::filesystem::path& file,
  Progress* progress = nullptr, std::uint32_t formatVersion = kPartitionFileVersion);

/// Reads and verifies a partition file. Throws FileError for a file that is not a partition,
/// truncated, corrupted (checksum or inconsistent indices) or from a newer format version.
Partition readPartition(const std::filesystem::path& file, Progress* progress = nullptr);

/// True when the file starts with the partition magic (cheap; does not verify the rest).
bool isPartitionFile(const std::filesystem::path& file);

/// The format version in a partition file's header (0 when it is not a partition file).
std::uint32_t partitionFileVersion(const std::filesystem::path& file);

} // namespace trestle
