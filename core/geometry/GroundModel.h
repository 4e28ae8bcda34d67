#pragma once
// The ground under the elevation feature, one of two methods (GroundMethod.h):
//
// Ransac: the lowest point of every XY cell, one plane through them fitted with RANSAC
// (RansacGroundPlane), as the paper and the reference SPT do. Right for flat sites; on rolling
// terrain a single plane is metres off under parts of the site.
//
// Terrain: a height field that follows rolling ground instead of a single plane. Each XY cell keeps the lowest voxel above it; a grey-scale morphological
// opening (minimum then maximum filter over a square window of `openingRadius`) removes
// everything narrower than the window (decks, girders, parapets, vehicles) while reproducing
// sloped planes exactly; cells whose lowest point lies within groundTolerance above the opened
// surface keep their own height (the opening alone would flatten hill tops); cells without data take the values of their nearest filled cells.
// Heights between cell centres are interpolated bilinearly.

#include "core/geometry/RansacGroundPlane.h"
#include "core/geometry/GroundMethod.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace trestle
{

struct GroundParameters
{
  double cellSize = 1.0; ///< metres; raised automatically so that the grid has <= 2048^2 cells
  double openingRadius = kDefaultGroundOpeningRadius; ///< metres (GroundMethod.h)
  /// metres; a cell whose lowest point is within this of the opened surface is ground itself
  double groundTolerance = 1.0;
  GroundMethod method = GroundMethod::Terrain;
  double ransacThreshold = 0.5; ///< metres, inlier distance of the RANSAC plane
};

class GroundModel
{
public:
  /// Fits the model to `count` positions (xyz interleaved, local coordinates).
  GroundModel(const float* xyz, std::size_t count, const GroundParameters& parameters);
  /// Ground height under (x, y), local coordinates.
  float heightAt(float x, float y) const noexcept;
  int columns() const noexcept { return nx_; }
  int rows() const noexcept { return ny_; }
  double cellSize() const noexcept { return cell_; }
  GroundMethod method() const noexcept { return method_; }
  /// The RANSAC plane (method Ransac only).
  const GroundPlane& plane() const noexcept { return plane_; }

private:
  float cellValue(int ix, int iy) const noexcept;

  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<float> height_;
  GroundMethod method_ = GroundMethod::Terrain;
  GroundPlane plane_;
};

} // namespace trestle
