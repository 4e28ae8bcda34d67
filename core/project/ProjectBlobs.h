#pragma once
// The typed contents of a project's blobs: the partition (stored as the bytes of a .tpart file,
// so it is verified by the same checksums as a partition file), the base labels and the
// prediction (per-point classes, level-1 superpoint confidence).

#include <cstdint>
#include <optional>
#include <vector>

namespace trestle
{

class ProjectFile;
struct Partition;

namespace blob
{
inline constexpr const char* kBaseLabels = "labels.base";
inline constexpr const char* kPartition = "partition";
inline constexpr const char* kPrediction = "prediction";
inline constexpr const char* kSuperpointConfidence = "confidence.level1";
} // namespace blob

void storePartition(ProjectFile& project, const Partition& partition);
/// Nullopt when the project has none; throws FileError when the stored one is corrupted.
std::optional<Partition> loadPartition(const ProjectFile& project);

void storeFloats(ProjectFile& project, const char* name, const std::vector<float>& values);
std::optional<std::vector<float>> loadFloats(const ProjectFile& project, const char* name);

} // namespace trestle
