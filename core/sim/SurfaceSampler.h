#pragma once
// Sampling-based synthetic clouds: area-weighted uniform points on a labelled mesh, as
// CloudCompare's "Sample points on a mesh" does. Every face is sampled, so points land where no
// sensor could see (inside abutments, under the embankment) — the paper's Fig. 9(a).

#include "core/cloud/PointCloud.h"
#include "core/mesh/LabelledMesh.h"

#include <cstdint>
#include <optional>

namespace trestle
{
class Progress;
}

namespace trestle::sim
{

struct SamplingOptions
{
  /// Points per square metre; used when `count` is not set.
  double density = 100;
  /// About this many points in total (the expected total is exact, the drawn one within ~√N).
  std::optional<std::size_t> count;
  std::uint64_t seed = 0;
  /// Adds an "intensity" column (float, 0–255) from each face's material reflectivity.
  bool intensity = true;
};

/// Samples the mesh. Per face the number of points is floor(area · density) plus one with
/// probability of the remainder, so every class gets its area share in expectation. The result
/// depends only on the mesh, the options and the seed (not on the thread count). Throws Error
/// for an empty mesh, a non-positive density or a total area of zero.
PointCloud sampleMesh(const LabelledMesh& mesh, const SamplingOptions& options,
  Progress* progress = nullptr);

} // namespace trestle::sim
