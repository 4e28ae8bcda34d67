#pragma once
// A surface through a few oriented samples that follows curved and folded geometry: the blend
// of their tangent planes,
//
//   f(p) = sum_i w_i n_i . (p - x_i) / sum_i w_i,   w_i = exp(-|p - x_i|^2 / h^2),
//
// the implicit surface of moving least squares (Kolluri, "Provably good moving least squares",
// 2005). The normals need no consistent orientation: each is turned to agree with the normal of
// the sample nearest p, which holds where the surface turns by less than 90 degrees between
// samples within a few h of p. |f(p)| is the distance from p to the surface.
//
// The partition's contact refinement (core/partition/ContactRefinement.h) uses it for the surface
// of a superpoint near a border voxel, with the voxels' centroids and their normals (which the
// features take from each voxel's own surface) and h the voxel size: one plane through the
// centroids near a voxel misses a cylinder of 0.6 m radius by centimetres.
//
// A view: the samples are not copied and must outlive it.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace trestle
{

struct TangentBlend
{
  const Eigen::Vector3d* positions = nullptr;
  const Eigen::Vector3d* normals = nullptr; ///< unit length
  std::uint32_t count = 0;
  double bandwidth = 1; ///< h, metres

  /// |f(p)| from every sample but `skip` (pass count to use all). Infinite without samples.
  /// Where p lies so far from every sample that the weights underflow, the tangent plane of
  /// the nearest sample.
  double distance(const Eigen::Vector3d& p, std::uint32_t skip) const
  {
    std::uint32_t nearest = count;
    double nearestDistance = std::numeric_limits<double>::infinity();
    for (std::uint32_t i = 0; i < count; ++i)
    {
      const double d = (positions[i] - p).squaredNorm();
      if (i != skip && d < nearestDistance)
      {
        nearestDistance = d;
        nearest = i;
      }
    }
    if (nearest == count)
      return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d& reference = normals[nearest];
    const double scale = -1 / (bandwidth * bandwidth);
    double weights = 0, sum = 0;
    for (std::uint32_t i = 0; i < count; ++i)
    {
      if (i == skip)
        continue;
      const double w = std::exp(scale * (positions[i] - p).squaredNorm());
      const double f = normals[i].dot(p - positions[i]);
      weights += w;
      sum += w * (normals[i].dot(reference) < 0 ? -f : f);
    }
    if (!(weights > 1e-300))
      return std::abs(reference.dot(p - positions[nearest]));
    return std::abs(sum / weights);
  }

  double distance(const Eigen::Vector3d& p) const { return distance(p, count); }

  /// RMS distance of each sample from the blend of the others, each capped at 1 m (0 for fewer
  /// than two samples): how well the samples agree on one surface.
  double spread() const
  {
    if (count < 2)
      return 0;
    double sum = 0;
    for (std::uint32_t j = 0; j < count; ++j)
      sum += std::pow(std::min(distance(positions[j], j), 1.0), 2);
    return std::sqrt(sum / double(count));
  }
};

} // namespace trestle
