#pragma once
// The ground of the paper and of the reference SPT: one plane fitted with RANSAC (PCL sample
// consensus, SampleConsensusModelPlane) to the lowest point of every XY cell, then refined by
// least squares on its inliers. Elevation is then z minus the plane's height at (x, y).
//
// Well-defined on every input: fewer than three candidate points, candidates that are collinear
// (no plane through them), or a best plane steeper than 45 degrees (lowest points of walls, not
// ground) give the horizontal plane through the lowest candidate, flagged as not fitted.

#include <cstddef>

namespace trestle
{

struct GroundPlane
{
  /// z = slopeX * x + slopeY * y + offset, local coordinates.
  double slopeX = 0, slopeY = 0, offset = 0;
  std::size_t candidates = 0; ///< lowest points the plane was fitted to
  std::size_t inliers = 0;    ///< of them, within the threshold of the plane
  bool fitted = false;        ///< false: the horizontal fallback described above

  float heightAt(float x, float y) const noexcept
  {
    return float(slopeX * x + slopeY * y + offset);
  }
};

/// Fits the plane to `count` candidate positions (xyz interleaved), inliers within
/// `threshold` metres (distance to the plane). Deterministic: PCL's fixed-seed sampler.
GroundPlane fitRansacGroundPlane(const float* xyz, std::size_t count, double threshold);

} // namespace trestle
