#pragma once
// Feature assembly: turns a Partition (core/partition/Partition.h) into the inputs of the
// Superpoint Transformer — per-voxel point-MLP rows, handcrafted superpoint rows at levels 1 and
// 2, directed superpoint-graph edges with adjacency features, and label histograms for Eq. 4.
// Plain arrays, no LibTorch.
//
// Positions are made scale-free the way the reference SPT does: a voxel's offset from its level-1
// centroid is divided by that superpoint's radius, a level-1 centroid's offset from its level-2
// parent by the parent's radius; sizes (in voxels) and radii enter as logarithms. Feature
// version 1 also gave a level-2 centroid's offset from the cloud centroid over the cloud radius
// and sized superpoints by raw points, neither of which means the same on another sensor's tile. Edges carry the unit direction between centroids,
// log(1 + distance), the log size ratio and |cos| of the normal angle; every superpoint also
// attends to itself (a self edge, flagged), so isolated superpoints are well defined.

#include "core/cloud/ClassSchema.h"
#include "core/model/ModelConfig.h"

#include <array>
#include <cstdint>
#include <vector>

namespace trestle
{

struct Partition;

/// Geometric augmentation applied while assembling (training only).
struct Augmentation
{
  double rotation = 0; ///< radians about z
  double scale = 1; ///< multiplies metric quantities (elevation, radii, distances)
  double jitter = 0; ///< std-dev of Gaussian noise added to voxel inputs
  std::uint64_t seed = 0; ///< seeds the jitter (a hash of seed and voxel id: order independent)
  /// Mirrors y before the rotation (a bridge and its mirror image are both bridges).
  bool mirror = false;
  /// Intensity input set to 0, as for a cloud without intensity (clouds from other sensors, TLS
  /// exports with xyz only): the model must not depend on it alone.
  bool dropIntensity = false;
  /// Every voxel reads the intensity of another voxel drawn by hash: intensity that says nothing.
  bool shuffleIntensity = false;
  /// > 0: intensity passed through a random piecewise-linear map (5 knots drawn from this seed,
  /// not monotone), as another sensor ranks the same materials differently.
  std::uint64_t remapIntensity = 0;
  /// Centre (xyz) and radius of the whole cloud when assembling a training crop of it
  /// (TrainingCrop.h); radius 0 = the partition's own.
  std::array<double, 4> cloudSphere{ 0.0, 0.0, 0.0, 0.0 };
};

struct LevelInputs
{
  std::uint32_t count = 0;
  std::vector<float> features; ///< count * kSuperpointInputCount
  std::vector<float> centroid; ///< count * 3, local cloud coordinates
  std::vector<float> radius; ///< count, metres (at least half a voxel)
  /// count, log(1 + voxels) (feature version 2) or log(1 + raw points) (version 1)
  std::vector<float> logSize;
  /// Directed edges (both directions of each undirected graph edge, plus a self edge per
  /// superpoint), sorted by source; edgeOffsets[s]..edgeOffsets[s+1] are the edges of s.
  std::vector<std::int64_t> edgeSource;
  std::vector<std::int64_t> edgeTarget;
  std::vector<std::int64_t> edgeOffsets;
  std::vector<float> edgeFeatures; ///< edgeCount * kEdgeInputCount
  /// Labelled raw points per class, count * classCount (empty when the cloud has no labels).
  std::vector<float> labelHistogram;
  std::size_t edgeCount() const noexcept { return edgeSource.size(); }
};

struct SceneFeatures
{
  int classCount = 0;
  int featureVersion = kFeatureVersion;
  double elevationScale = 10.0;
  Augmentation augmentation;
  LevelInputs level1;
  LevelInputs level2;
  std::vector<std::int64_t> level1Parent; ///< level-1 superpoint -> level-2 superpoint
  /// Level-1 superpoints grouped by level-2 parent: level1ByParent[level2Offsets[p] ..
  /// level2Offsets[p+1]) are the children of p.
  std::vector<std::int64_t> level1ByParent;
  std::vector<std::int64_t> level2Offsets;
  /// Voxels grouped by level-1 superpoint, the same way.
  std::vector<std::uint32_t> voxelOrder;
  std::vector<std::int64_t> voxelOffsets;
};

/// Checks that a partition is complete and consistent (sizes, index ranges, at least two
/// levels); throws Error saying what is wrong.
void validatePartition(const Partition& partition);

/// Assembles everything but the voxel rows. Label histograms (columns = the schema's classes in
/// schema order) are filled when the partition has labels; a voxel histogram bin is a class id
/// (bins past the partition's classCount are empty, bins of ids outside the schema ignored).
/// maxNeighbours > 0 keeps, per superpoint, only the edges to its nearest maxNeighbours
/// neighbours (plus the self edge): attention cost is per edge, and a level-1 superpoint of a
/// dense bridge cloud can touch dozens.
/// featureVersion selects the inputs (ModelConfig.h: kFeatureVersion for new models).
SceneFeatures assembleScene(const Partition& partition, const ClassSchema& schema,
  double elevationScale, const Augmentation& augmentation = {}, int maxNeighbours = 0,
  int featureVersion = kFeatureVersion);

/// Up to `cap` voxels of every level-1 superpoint (all when it has fewer, or cap <= 0), spread
/// evenly over its voxels in scene.voxelOrder; grouped by superpoint. Deterministic: prediction
/// uses it where training draws a random sample of the same size.
std::vector<std::uint32_t> spreadVoxelSample(const SceneFeatures& scene, int cap);

/// The centre of the cloud's sphere (the point-weighted centroid of level 2) with a radius of half
/// a voxel, to be grown to the farthest voxel by the caller (assembleScene, cloudSphereOf).
std::array<double, 4> cloudSphereCentre(const Partition& partition);

/// Writes kVoxelInputCount floats per voxel for `n` voxels (ids into the partition's VoxelSet)
/// to `out`. Cheap and streaming: callers assemble voxel rows chunk by chunk.
void assembleVoxelInputs(const Partition& partition, const SceneFeatures& scene,
  const std::uint32_t* voxels, std::size_t n, float* out);

} // namespace trestle
