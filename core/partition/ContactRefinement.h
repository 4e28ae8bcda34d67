#pragma once
// Point-level split of level-1 superpoints' border voxels.
//
// Cut pursuit assigns whole voxels, and a voxel where two surfaces meet (a wall's foot on a
// floor, a box on a box) holds raw points of both: no partition of whole voxels can separate
// them. This pass splits such voxels. First every superpoint gets a plane fitted to all its
// voxel centroids (PCA, refitted once without the centroids farther than three times the median
// distance); it is planar when the centroids kept lie within half a voxel (RMS) of that plane.
// Then, for every voxel with a graph neighbour in another superpoint, and with at least two raw
// points or a planar superpoint:
//
//   1. its `neighbours` nearest voxels (the voxel itself left out: its centroid blends the
//      surfaces) are grouped by superpoint, and each group gets a surface: the superpoint's
//      plane when it is planar (so that the stray voxels cut pursuit gave it at a contact do
//      not pull its surface towards the neighbour they belong to); for three or more voxels
//      whose mean linearity is over 0.6 (a railing), a line or plane fitted to their centroids
//      as above; else the blend of the group's voxels' tangent planes (centroid and normal,
//      core/geometry/TangentBlend.h, h = one voxel), which follows a pier's curve or a box's
//      corner where one plane through the centroids misses it by centimetres;
//   2. each raw point of the voxel goes to the superpoint whose surface passes closest to it,
//      but leaves its voxel's superpoint only when that is closer by more than `margin` and
//      by 2.5 times the RMS distance of the centroids from the better defined of the two
//      surfaces (for a blend: of each centroid from the blend of the others), so that a point
//      between two superpoints of one noisy surface stays;
//   3. the points that go elsewhere become new voxels, one per superpoint, appended after the
//      existing ones with their own mean position and label histogram and their parent voxel's
//      intensity and features; the parent keeps the rest. When every point leaves, the voxel
//      itself changes superpoint.
//
// Strips. Cut pursuit leaves small superpoints along a contact (a box's or a pier's foot on
// the ground) whose voxels blend the two surfaces; one plane or blend through them lies between
// the two, so the points keep to them and the strip holds points of both pieces. A superpoint of
// at most `stripVoxels` voxels, all of whose points are examined, is dissolved when its
// neighbours' surfaces explain it: every point within half a voxel of the surface of a
// neighbouring superpoint that is not dissolved itself, at least 70 % of them within that
// surface's spread margin (below), and the points' nearest surfaces belonging to at least two
// superpoints (a strip between two surfaces, not a piece of one), and every point within 5
// voxels of that superpoint's bounding box (a strip does not continue a surface past its end).
// Each point then goes to that nearest surface, and points that were to join a dissolved
// superpoint stay. On the pieces
// scene (seeds 1-12 x voxels 0.1 / 0.05 m), superpoints more than 10 % another piece: 18 -> 2
// at 150 points / m2, 8 -> 1 at 400.
//
// A voxel with a single raw point is examined only when its superpoint is planar: then the
// point's distance to that plane is evidence; against a local fit it is a coin toss. On
// validation bridge seed 2001 (about one point per voxel), of the points moved between
// superpoints of different majority classes, 1,470 were right and 1,761 wrong when every
// single-point voxel was examined; 1,046 right and 455 wrong with this rule.
//
// Decisions read only the partition before the pass (deterministic, parallel); raw labels are
// read only to recount split voxels' histograms. Superpoints left without voxels are dropped
// and the ids compacted.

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
  double margin = 0.0025; ///< metres a new superpoint's surface must be closer by (at least)
  /// Passes; each later one decides on the superpoints the one before left, for the border
  /// voxels among the nearest neighbours of the voxels it changed.
  int passes = 2;
  /// Superpoints of at most this many voxels are strip candidates (above); 0: none.
  std::uint32_t stripVoxels = 0;
};

/// What the contact refinement did.
struct ContactRefinementStats
{
  std::size_t examinedVoxels = 0; ///< border voxels examined (largest pass)
  std::size_t movedPoints = 0; ///< raw points whose superpoint changed
  std::size_t splitVoxels = 0; ///< voxels split between superpoints
  std::size_t movedVoxels = 0; ///< voxels whose every point changed superpoint
  std::size_t dissolvedStrips = 0; ///< small superpoints dissolved into their neighbours
};

struct ContactRefinementResult
{
  ContactRefinementStats stats; ///< what it examined and changed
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
