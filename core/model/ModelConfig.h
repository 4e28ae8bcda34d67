#pragma once
// The shape of a Superpoint Transformer (stored in every model file) and the input features it
// reads. Plain data, no LibTorch: the rest of the code base includes this freely.

#include <string>
#include <vector>

namespace trestle
{

/// Inputs of the point MLP, one row per voxel, in this order. A model file lists the names it was
/// trained with; a file whose list differs is refused.
inline const std::vector<std::string>& modelVoxelInputNames()
{
  static const std::vector<std::string> names{ "intensity", "linearity", "planarity",
    "scattering", "verticality", "elevation", "rel_x", "rel_y", "rel_z", "log_size" };
  return names;
}
/// Handcrafted inputs of MLP_enc at levels 1 and 2, one row per superpoint.
inline const std::vector<std::string>& modelSuperpointInputNames()
{
  static const std::vector<std::string> names{ "linearity", "planarity", "scattering",
    "verticality", "elevation", "rel_x", "rel_y", "rel_z", "log_size", "log_radius" };
  return names;
}
/// Adjacency inputs of MLP_adj, one row per directed superpoint-graph edge.
inline const std::vector<std::string>& modelEdgeInputNames()
{
  static const std::vector<std::string> names{ "dir_x", "dir_y", "dir_z", "log_distance",
    "log_size_ratio", "normal_cos", "self" };
  return names;
}
inline constexpr int kVoxelInputCount = 10;
inline constexpr int kSuperpointInputCount = 10;
inline constexpr int kEdgeInputCount = 7;

struct ModelConfig
{
  int pointHidden = 32; ///< point MLP: inputs -> pointHidden -> pointDim
  int pointDim = 64;
  int dim = 64; ///< width of the transformer stages
  int heads = 4;
  int adjacencyHidden = 32; ///< MLP_adj: edge inputs -> adjacencyHidden -> 3 * dim
  int feedForwardMultiplier = 2;
  int level1Blocks = 2; ///< Trans_enc^1
  int level2Blocks = 2; ///< Trans_enc^2
  int decoderBlocks = 1; ///< Trans_dec^1
  double elevationScale = 10.0; ///< metres of elevation that map to 1.0
  /// Voxels per level-1 superpoint that reach the point MLP, in training (random) and in
  /// prediction (evenly spread over the superpoint's voxels); 0 = all. Max-pooling over the
  /// same number in both keeps the pooled features alike, and bounds the point stage's cost.
  int voxelsPerSuperpoint = 32;
  /// Graph edges per superpoint the attention looks at (its nearest neighbours, plus itself),
  /// in training and prediction; 0 = every adjacent superpoint.
  int maxNeighbours = 16;
};

} // namespace trestle
