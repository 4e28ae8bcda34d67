#pragma once
// A nanoflann k-d tree over voxel centroids (3 floats per voxel, interleaved), for the
// features' neighbourhoods and the partition's contact refinement.

#include <nanoflann.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle
{

struct VoxelCloudAdaptor
{
  const float* xyz;
  std::size_t count;
  std::size_t kdtree_get_point_count() const { return count; }
  float kdtree_get_pt(std::uint32_t i, std::size_t dim) const { return xyz[3 * std::size_t(i) + dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const
  {
    return false;
  }
};

using VoxelTree = nanoflann::KDTreeSingleIndexAdaptor<
  nanoflann::L2_Simple_Adaptor<float, VoxelCloudAdaptor, float, std::uint32_t>, VoxelCloudAdaptor, 3,
  std::uint32_t>;

/// One thread's k-nearest-neighbour results (indices and squared distances), sized once per
/// parallel block and reused for every query in it.
struct VoxelNeighbours
{
  std::vector<std::uint32_t> index;
  std::vector<float> dist;
  void size(std::size_t k)
  {
    index.resize(k);
    dist.resize(k);
  }
};

} // namespace trestle
