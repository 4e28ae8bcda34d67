#include "core/labels/ViewProjection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace trestle
{
namespace
{

/// Inverse of a column-major 4x4 matrix by Gauss-Jordan elimination with partial pivoting; false
/// when it is singular.
bool invert(const std::array<double, 16>& m, std::array<double, 16>& inverse)
{
  double a[4][8];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
    {
      a[r][c] = m[c * 4 + r];
      a[r][c + 4] = r == c ? 1.0 : 0.0;
    }
  double scale = 0;
  for (double v : m)
    scale = std::max(scale, std::abs(v));
  for (int c = 0; c < 4; ++c)
  {
    int pivot = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c]))
        pivot = r;
    if (!(std::abs(a[pivot][c]) > 1e-14 * scale))
      return false;
    if (pivot != c)
      for (int k = 0; k < 8; ++k)
        std::swap(a[pivot][k], a[c][k]);
    const double inv = 1.0 / a[c][c];
    for (int k = 0; k < 8; ++k)
      a[c][k] *= inv;
    for (int r = 0; r < 4; ++r)
      if (r != c && a[r][c] != 0)
      {
        const double f = a[r][c];
        for (int k = 0; k < 8; ++k)
          a[r][k] -= f * a[c][k];
      }
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      inverse[c * 4 + r] = a[r][c + 4];
  return true;
}

} // namespace

ViewProjection::ViewProjection(const std::array<double, 16>& columnMajor, int width, int height)
  : m_(columnMajor)
  , width_(width)
  , height_(height)
  , halfWidth_(0.5 * width)
  , halfHeight_(0.5 * height)
{
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("brush viewport " + std::to_string(width) + " x " +
                                std::to_string(height) + " has no pixels");
  if (!invert(m_, inverse_))
    throw std::invalid_argument("brush view-projection matrix is singular");
  const double cx = halfWidth_, cy = halfHeight_;
  const auto a = unproject(cx, cy, 0.5), b = unproject(cx + 1, cy, 0.5);
  const double w = project(a[0], a[1], a[2]).w;
  const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                             (a[2] - b[2]) * (a[2] - b[2]));
  pixelSizeAtUnitW_ = w > 0 ? d / w : d;
}

std::array<double, 3> ViewProjection::unproject(double x, double y, double depth) const noexcept
{
  const double nx = x / halfWidth_ - 1.0, ny = y / halfHeight_ - 1.0, nz = 2.0 * depth - 1.0;
  const auto& v = inverse_;
  const double px = v[0] * nx + v[4] * ny + v[8] * nz + v[12];
  const double py = v[1] * nx + v[5] * ny + v[9] * nz + v[13];
  const double pz = v[2] * nx + v[6] * ny + v[10] * nz + v[14];
  const double pw = v[3] * nx + v[7] * ny + v[11] * nz + v[15];
  const double inv = 1.0 / pw;
  return { px * inv, py * inv, pz * inv };
}

} // namespace trestle
