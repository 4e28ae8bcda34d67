#pragma once
// Point-level split of level-1 superpoints' border voxels.
//
// Cut pursuit assigns whole voxels, and a voxel where two surfaces meet (a wall's foot on a
// floor, a box on a box) holds raw points of both: no partition of whole voxels can separate
// them. This pass splits such voxels. For every voxel with at least two raw points and a graph
// neighbour in another superpoint:
//
//   1. its `neighbours` nearest voxels are grouped by superpoint, and each group of at least
//      three (the voxel itself left out: its centroid blends the surfaces) gets a local surface,
//      a plane fitted by PCA to the group's centroids, refitted once without the centroids
//      farther than three times the median distance. Where the centroids lie along a line, a
//      line if the voxels' linearity says so (a railing), else the plane through that line
//      closest to the voxels' mean normal (a narrow band of a wall);
//   2. each raw point of the voxel goes to the superpoint whose surface passes closest to it,
//      but leaves its voxel's superpoint only when that is closer by more than `margin` and
//      by 2.5 times the centroids' RMS distance from the better defined of the two surfaces
//      (a point between two superpoints of one noisy surface stays);
//   3. the points that go elsewhere become new voxels, one per superpoint, appended after the
//      existing ones with their own mean position and label histogram and their parent voxel's
//      intensity and features; the parent keeps the rest. When every point leaves, the voxel
//      itself changes superpoint.
//
// Voxels with a single raw point are never touched: moving whole voxels is cut pursuit's job,
// and on sparse clouds (a UAV flight, about one point per 5 cm voxel) this pass then changes
// little. Decisions read only the partition before the pass (deterministic, parallel); raw
// labels are read only to recount split voxels' histograms. Superpoints left without voxels
// are dropped and the ids compacted.

#include "core/geometry/AdjacencyGraph.h"
#include "core/partition/Partition.h"

#include <cstdint>
#include <vector>

namespace trestle
{

class PointCloud;
class Progress;

struct ContactRefinementParameters
{
  int neighbours = 25; ///< nearest voxels searched around a border voxel
  double margin = 0.005; ///< metres a new superpoint's surface must be closer by (at least)
  /// Passes; each later one decides on the superpoints the one before left, for the border
  /// voxels among the nearest neighbours of the voxels it changed.
  int passes = 1;
};

struct ContactRefinementResult
{
  ContactRefinementStats stats; ///< what it examined and changed (Partition.h)
  /// For each voxel appended by a split, in order, the voxel it was split from.
  std::vector<std::uint32_t> splitFrom;
  std::uint32_t droppedSuperpoints = 0; ///< superpoints left empty and dropped
};

/// Refines `component` (voxel -> level-1 superpoint, `componentCount` of them) as described
/// above. `voxels` grows by the split voxels (and `component` with them); `graph` is the voxel
/// graph the components were cut on and is not changed. `cloud` is the cloud `voxels` was built
/// from. Throws Cancelled when `progress` asks to stop (checked every 256 voxels, before any
/// change is made in a pass; a cancelled partition is thrown away whole).
ContactRefinementResult refineContacts(const PointCloud& cloud, VoxelSet& voxels,
  const AdjacencyGraph& graph, std::vector<std::uint32_t>& component,
  std::uint32_t& componentCount, const ContactRefinementParameters& parameters,
  Progress* progress = nullptr);

} // namespace trestle
