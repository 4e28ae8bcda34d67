#pragma once
// Per-voxel geometric features (linearity, planarity, scattering, verticality, normal from the
// PCA of the k nearest voxels; elevation above a GroundModel) and the voxel adjacency graph on
// the nearest `adjacencyK` voxels, computed in one parallel k-NN pass (nanoflann k-d tree).
//
// Definitions, with s1 >= s2 >= s3 the square roots of the covariance eigenvalues of the
// neighbourhood (the voxel and its k nearest voxels), u1 the principal direction and n the
// normal (smallest direction, oriented to n_z >= 0):
//   linearity   = (s1 - s2) / s1
//   planarity   = (s2 - s3) / s1
//   scattering  = s3 / s1
//   verticality = linearity * |u1_z| + (1 - linearity) * (1 - |n_z|)
//                 (1 for walls and vertical poles, 0 for floors and horizontal beams)
//   elevation   = z - ground(x, y), metres
// A neighbourhood of identical positions (s1 = 0) gets 0 for the four shape features and the
// normal (0, 0, 1).
//
// Inlier neighbourhoods (inlierNoiseFactor > 0). Near a contact (a wall's foot on a floor, a
// box on a box) the k nearest voxels hold both surfaces, and their PCA blends them: the
// features of the voxels there resemble neither surface, and cut pursuit gives them superpoints
// of their own that hold points of both pieces. With the option, each voxel's neighbourhood is
// first reduced to the voxel's own surface: of the planes through the voxel and two of its 8
// nearest voxels, the one that most of the k nearest lie within a tolerance of; the features
// are then the PCA of those inliers (all k when the best plane has fewer than 6, or has them
// all). The tolerance is inlierNoiseFactor times the cloud's noise (the median over a sample of
// voxels of s3 in metres: a surface's thickness) and at least 0.2 voxel: on dense clean scans
// it is the voxel term, on sparse noisy ones (simulated UAV bridges: 1.2 cm noise) the noise
// term. A voxel whose k neighbours all lie within the tolerance of the plane through it normal
// to their PCA keeps the all-neighbour features without a search (most voxels: on the 5.45 M
// point generated bridge the features take 4.25 s, against 4.19 s with the option off and
// 13.9 s without this test);
// the others test 28 candidate planes against their k neighbours.

#include "core/geometry/AdjacencyGraph.h"
#include "core/geometry/GroundModel.h"
#include "core/geometry/VoxelSet.h"

namespace trestle
{

class Progress;

struct VoxelFeatureParameters
{
  int knn = 25; ///< neighbours for the PCA (clamped to the voxels available)
  int adjacencyK = 10; ///< neighbours joined in the adjacency graph
  /// Crease factor of the edge weights: each weight 1 / (1 + d / mean d) is multiplied by
  /// creaseFloor + (1 - creaseFloor) * (n_u . n_v)^2, with n the normals of the voxel and its
  /// creaseK nearest voxels (a smaller neighbourhood than the knn of the features, so that it
  /// stays on one surface next to a contact). creaseK < 2 turns it off.
  int creaseK = 8;
  double creaseFloor = 0.1;
  /// Features from the inliers of the voxel's own plane (above); 0 = from all k neighbours.
  double inlierNoiseFactor = 0;
  GroundParameters ground;
};

/// The cloud's noise as the features see it: the median, over up to 20,000 voxels spread
/// evenly through the set, of s3 (metres) of the voxel's k-neighbourhood PCA.
double estimateSurfaceNoise(const VoxelSet& voxels, int knn);

/// Fills voxels.features and, when `graph` is not null, the symmetric adjacency graph with edge
/// weights 1 / (1 + d / mean d). Every vertex has at least one edge when there are >= 2 voxels.
/// With `fineVerticality`, also 1 - |n_z| of the small-neighbourhood normal of every voxel (the
/// creaseK neighbourhood; 0 everywhere when creaseK < 2).
void computeVoxelFeatures(VoxelSet& voxels, const VoxelFeatureParameters& parameters,
  AdjacencyGraph* graph, Progress* progress = nullptr,
  std::vector<float>* fineVerticality = nullptr);

} // namespace trestle
