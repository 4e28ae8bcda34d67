#pragma once
// The shape of a Superpoint Transformer (stored in every model file) and the input features it
// reads. Plain data, no LibTorch: the rest of the code base includes this freely.

#include <string>
#include <vector>

namespace trestle
{

/// The feature set new models are trained with. Version 2 reads only quantities that mean the
/// same on every sensor and density: intensity as its rank in the cloud (VoxelGrid.h), sizes
/// as voxel counts (a voxel is a fixed metric cell; raw point counts vary a hundredfold between
/// sensors), and no position of a level-2 superpoint relative to the whole cloud (a user's tile
/// is not centred on its bridge). Version 1 (raw point counts, cloud-relative level-2 offsets)
/// is still computed for the models trained with it.
inline constexpr int kFeatureVersion = 2;

/// Inputs of the point MLP, one row per voxel, in this order. A model file lists the names it was
/// trained with; a file whose list is none of these is refused.
inline const std::vector<std::string>& modelVoxelInputNames(int version = kFeatureVersion)
{
  static const std::vector<std::string> v1{ "intensity", "linearity", "planarity",
    "scattering", "verticality", "elevation", "rel_x", "rel_y", "rel_z", "log_size" };
  static const std::vector<std::string> v2{ "intensity_rank", "linearity", "planarity",
    "scattering", "verticality", "elevation", "rel_x", "rel_y", "rel_z", "log_voxels" };
  return version == 1 ? v1 : v2;
}
/// Handcrafted inputs of MLP_enc at levels 1 and 2, one row per superpoint (version 2: the
/// offsets are from the level-2 parent at level 1, and 0 at level 2).
inline const std::vector<std::string>& modelSuperpointInputNames(int version = kFeatureVersion)
{
  static const std::vector<std::string> v1{ "linearity", "planarity", "scattering",
    "verticality", "elevation", "rel_x", "rel_y", "rel_z", "log_size", "log_radius" };
  static const std::vector<std::string> v2{ "linearity", "planarity", "scattering",
    "verticality", "elevation", "rel_x", "rel_y", "rel_z", "log_voxels", "log_radius" };
  return version == 1 ? v1 : v2;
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
  /// Which input features the network reads (kFeatureVersion for new models).
  int featureVersion = kFeatureVersion;
  /// Level-1 logits are divided by this before the softmax (Calibration.h): fitted on held-out
  /// clouds after training so that confidences match accuracies. 1 = uncalibrated.
  double temperature = 1.0;
};

} // namespace trestle
