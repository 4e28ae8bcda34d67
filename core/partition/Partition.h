#pragma once
// The hierarchical superpoint partition of one cloud: the data contract between the partition
// (core/partition), the model (core/model), the brush (widgets) and the project file.
//
// Level 0 is the voxel grid (core/geometry/VoxelSet.h): every raw point maps to one voxel. Levels 1..L are superpoints; each
// level's `parent` maps every element of the level below (voxels for level 1) to one of its
// superpoints. Labels stay on raw points; the hierarchy is a way to select and to pool them.

#include "core/geometry/GroundMethod.h"
#include "core/geometry/VoxelSet.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace trestle
{

/// Per-edge features of a superpoint graph, in this order in SuperpointGraph::edgeFeatures.
enum class EdgeFeature : int
{
  OffsetX = 0, ///< centroid(target) - centroid(source), metres
  OffsetY,
  OffsetZ,
  Distance, ///< centroid distance, metres
  LogSizeRatio, ///< log(size(target) / size(source)), sizes in raw points
  NormalAngle, ///< |cos| of the angle between the two superpoints' mean normals
  Count
};
inline constexpr int kEdgeFeatureCount = static_cast<int>(EdgeFeature::Count);

/// Adjacent superpoints of one level, each undirected edge stored once with source < target.
struct SuperpointGraph
{
  std::vector<std::uint32_t> source;
  std::vector<std::uint32_t> target;
  /// kEdgeFeatureCount floats per edge, EdgeFeature order.
  std::vector<float> edgeFeatures;
  std::size_t edgeCount() const noexcept { return source.size(); }
};

/// One level of superpoints (level >= 1).
struct PartitionLevel
{
  double lambda = 0; ///< regularisation strength used for this level
  std::uint32_t count = 0; ///< superpoints at this level
  /// For each element of the level below (voxel for level 1), its superpoint at this level.
  std::vector<std::uint32_t> parent;
  /// Raw points per superpoint.
  std::vector<std::uint32_t> pointCount;
  /// Point-weighted centroid, local cloud coordinates, xyz interleaved (3 * count).
  std::vector<float> centroid;
  /// Point-weighted mean of the voxel features, kVoxelFeatureCount per superpoint.
  std::vector<float> features;
  SuperpointGraph graph;
  /// Eq. 1 energy reached by cut pursuit at this level, and the iterations it took.
  double energy = 0;
  int iterations = 0;
  /// Eq. 1 at the start and after each cut-pursuit iteration (before the minimum-size merge).
  std::vector<double> energyHistory;
  /// Voxels per superpoint (the weights cut pursuit used at the next level).
  std::vector<std::uint32_t> voxelCount;
};

struct PartitionParameters
{
  double voxelSize = 0.05;
  int knn = 25; ///< neighbours for the PCA features
  int adjacencyK = 10; ///< neighbours for the adjacency graph
  std::vector<double> lambdas{ 0.1, 0.2, 0.4 };
  /// Level 1 uses 0.3 rather than SPT's 0.1: on an 18.6 M-point simulated UAV bridge (5 cm
  /// voxels) it raised level-1 oracle mIoU from 96.6 % to 97.1 % (purity 99.4 -> 99.5 %).
  std::vector<double> spatialWeights{ 0.3, 0.01, 0.001 };
  std::vector<int> minSizes{ 10, 30, 100 }; ///< minimum superpoint size per level, in voxels
  int maxIterations = 15;
  int threads = 0; ///< 0 = all cores
  /// Scale of the elevation (metres) in the cut-pursuit signal; the shape features are in [0, 1].
  double elevationScale = 0.1;
  double groundCellSize = 1.0; ///< metres, XY cell of the ground model's lowest-point grid
  double groundOpeningRadius = kDefaultGroundOpeningRadius; ///< metres (GroundMethod.h)
  GroundMethod groundMethod = GroundMethod::Terrain;
  /// metres; RANSAC ground: a cell's lowest point within this of the plane is an inlier
  double groundRansacThreshold = 0.5;
  /// Crease factor of the voxel graph's edge weights (VoxelFeatureParameters): neighbours whose
  /// small-neighbourhood normals differ are cheap to cut. creaseK < 2 = plain 1 / (1 + d / mean d).
  int creaseK = 8;
  double creaseFloor = 0.1;
  /// Shape features from the inliers of each voxel's own plane, within this many times the
  /// cloud's estimated noise (at least 0.2 voxel): a voxel at a contact then describes its own
  /// surface rather than a blend of both (VoxelFeatures.h). 0 = from all knn neighbours, as SPT.
  /// Pieces scene of the tests, 6 seeds x 2 voxel sizes, factor 0 -> 5: superpoints more than
  /// 10 % another piece 89 -> 15, stray points 1,527 -> 1,032, stray points more than a voxel
  /// from their superpoint's piece 144 -> 12 (an early version measured factors 4 / 5 / 6:
  /// 12 / 10 / 11 superpoints over 10 %). The cloud's noise sets the tolerance: 1.2 cm on
  /// simulated UAV bridges, whose level-1 oracle mIoU it leaves within 0.2 point (README).
  double inlierNoiseFactor = 5.0;
  /// Weight in the cut-pursuit signal of 1 - |n_z| of the same small-neighbourhood normals (a
  /// verticality that does not blend a wall's foot with the floor it stands on). 0 = left out.
  double fineVerticalityWeight = 1.0;
  /// The spatial term weighs z this many times more than x and y. Bridge components are layered
  /// (ground, caps, girders, deck, curbs, parapets), and an isotropic term lets a superpoint of
  /// the deck reach 25 cm up into a curb as cheaply as 25 cm sideways. Level-1 oracle mIoU on
  /// simulated UAV bridges (5 cm voxels), factor 1 / 6 / 8: test bridges 96.66 / 97.76 / 98.02,
  /// 95.91 / 98.75 / 98.85, 96.51 / 98.03 / 98.35 %; validation 95.08 / 97.87 / 98.08, 94.71 /
  /// 96.70 / 97.18 %; 6 made 15-35 % more superpoints than 1, and 8 another 7 % (seed 2001).
  /// 10 breaks the oracle annotator's one-stroke test (deck superpoints take the lowest voxels
  /// of the synthetic bridge's parapets). 1 = isotropic, as SPT.
  double verticalSpatialFactor = 8.0;
  /// Split level-1 superpoints' border voxels point by point (ContactRefinement.h): a voxel
  /// where two surfaces meet holds raw points of both, which no partition of whole voxels
  /// separates.
  bool refineContacts = true;
  /// Voxel sizes by which another superpoint's local surface must pass closer to a raw point
  /// for the point to leave its voxel's superpoint.
  double contactMargin = 0.05;
  /// Refinement passes; each later one examines the border voxels near the last one's changes.
  ///
  /// Pieces scene, seeds 1-6 x voxels 0.1 / 0.05 m, summed at 150 and 400 points / m2
  /// (superpoints more than 10 % another piece / stray points): one pass with margin 0.1 and
  /// fitted planes 15 / 1,032 and 9 / 2,621; two passes 11 / 869 and 6 / 2,096; margin 0.05
  /// 14 / 972 and 9 / 2,380; tangent blends 10 / 973 and 9 / 2,350; the three together (these
  /// defaults) 8 / 726 and 7 / 1,757. Simulated UAV bridges' level-1 oracle mIoU moves by at
  /// most 0.02 point. The 21 M-point generated bridge's refinement takes 10.5 s with two passes.
  int contactPasses = 2;
  /// Level-1 superpoints of at most this many times the level-1 minimum size (in voxels) are
  /// dissolved into their neighbours when those explain them (contact strips,
  /// ContactRefinement.h); 0 = off. On the pieces scene (seeds 1-6 x voxels 0.1 / 0.05 m),
  /// superpoints more than 10 % another piece: 8 -> 0 at 150 points / m2, 7 -> 1 at 400; UAV
  /// bridges 7-12 % fewer level-1 superpoints, oracle mIoU within 0.1 point; the demo bridge
  /// (0.16 m thinning) 0.49 point lower (ContactRefinement.h, README).
  double contactStrips = 2.0;
};

/// The whole hierarchy of one cloud.
struct Partition
{
  PartitionParameters parameters;
  std::uint64_t cloudPointCount = 0;
  /// A digest of the cloud it was computed on (positions), to refuse a mismatched pairing.
  std::string cloudChecksum;
  VoxelSet voxels;
  std::vector<PartitionLevel> levels; ///< levels[0] is level 1

  std::size_t levelCount() const noexcept { return levels.size(); }
};

} // namespace trestle
