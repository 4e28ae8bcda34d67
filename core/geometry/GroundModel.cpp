#include "core/geometry/GroundModel.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trestle
{
namespace
{

constexpr float kEmpty = std::numeric_limits<float>::quiet_NaN();

/// Separable min (erode) or max (dilate) filter over a (2r+1)^2 window, ignoring empty cells.
void filterWindow(std::vector<float>& grid, int nx, int ny, int r, bool takeMin)
{
  std::vector<float> tmp(grid.size());
  auto better = [takeMin](float a, float b) { return takeMin ? std::min(a, b) : std::max(a, b); };
  for (int pass = 0; pass < 2; ++pass)
  {
    const std::vector<float>& src = pass == 0 ? grid : tmp;
    std::vector<float>& dst = pass == 0 ? tmp : grid;
    std::vector<float> out(src.size());
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
      {
        float best = kEmpty;
        for (int d = -r; d <= r; ++d)
        {
          const int xx = pass == 0 ? x + d : x;
          const int yy = pass == 0 ? y : y + d;
          if (xx < 0 || yy < 0 || xx >= nx || yy >= ny)
            continue;
          const float v = src[std::size_t(yy) * nx + xx];
          if (std::isnan(v))
            continue;
          best = std::isnan(best) ? v : better(best, v);
        }
        out[std::size_t(y) * nx + x] = best;
      }
    dst.swap(out);
  }
}

} // namespace

GroundModel::GroundModel(const float* xyz, std::size_t count, const GroundParameters& p)
{
  if (count == 0)
  {
    height_.assign(1, 0.f);
    return;
  }
  float minX = xyz[0], maxX = xyz[0], minY = xyz[1], maxY = xyz[1];
  for (std::size_t i = 1; i < count; ++i)
  {
    minX = std::min(minX, xyz[3 * i]);
    maxX = std::max(maxX, xyz[3 * i]);
    minY = std::min(minY, xyz[3 * i + 1]);
    maxY = std::max(maxY, xyz[3 * i + 1]);
  }
  constexpr int kMaxCells = 2048;
  const double extent = std::max(double(maxX) - minX, double(maxY) - minY);
  cell_ = std::max({ p.cellSize, extent / (kMaxCells - 1), 1e-6 });
  x0_ = minX;
  y0_ = minY;
  nx_ = std::min(kMaxCells, int((double(maxX) - minX) / cell_) + 1);
  ny_ = std::min(kMaxCells, int((double(maxY) - minY) / cell_) + 1);
  height_.assign(std::size_t(nx_) * ny_, kEmpty);
  method_ = p.method;
  std::vector<std::size_t> lowestPoint(method_ == GroundMethod::Ransac ? height_.size() : 0);
  for (std::size_t i = 0; i < count; ++i)
  {
    const int ix = std::clamp(int((xyz[3 * i] - x0_) / cell_), 0, nx_ - 1);
    const int iy = std::clamp(int((xyz[3 * i + 1] - y0_) / cell_), 0, ny_ - 1);
    const std::size_t c = std::size_t(iy) * nx_ + ix;
    float& h = height_[c];
    const float z = xyz[3 * i + 2];
    if (std::isnan(h) || z < h)
    {
      h = z;
      if (!lowestPoint.empty())
        lowestPoint[c] = i;
    }
  }

  if (method_ == GroundMethod::Ransac)
  {
    std::vector<float> candidates;
    for (std::size_t c = 0; c < height_.size(); ++c)
      if (!std::isnan(height_[c]))
        candidates.insert(candidates.end(), xyz + 3 * lowestPoint[c], xyz + 3 * lowestPoint[c] + 3);
    plane_ = fitRansacGroundPlane(candidates.data(), candidates.size() / 3, p.ransacThreshold);
    height_.assign(1, 0.f);
    return;
  }

  // Opening: what survives is ground that is at least a window wide.
  const int r = std::clamp(int(std::lround(p.openingRadius / cell_)), 0, 256);
  if (r > 0)
  {
    const std::vector<float> lowest = height_;
    filterWindow(height_, nx_, ny_, r, true);
    filterWindow(height_, nx_, ny_, r, false);
    // The opening flattens convex terrain (hill tops) by up to r^2 * curvature / 2; a cell whose
    // lowest point is close above the opened surface is ground itself and keeps its own height.
    for (std::size_t c = 0; c < height_.size(); ++c)
      if (!std::isnan(lowest[c]) && !std::isnan(height_[c]) &&
        lowest[c] - height_[c] < p.groundTolerance)
        height_[c] = lowest[c];
  }

  // Fill cells the opening could not reach from their filled neighbours, ring by ring.
  std::vector<std::size_t> frontier;
  for (std::size_t c = 0; c < height_.size(); ++c)
    if (!std::isnan(height_[c]))
      frontier.push_back(c);
  while (!frontier.empty())
  {
    std::vector<std::size_t> next;
    for (std::size_t c : frontier)
    {
      const int x = int(c % nx_), y = int(c / nx_);
      const int dx[4] = { 1, -1, 0, 0 }, dy[4] = { 0, 0, 1, -1 };
      for (int k = 0; k < 4; ++k)
      {
        const int xx = x + dx[k], yy = y + dy[k];
        if (xx < 0 || yy < 0 || xx >= nx_ || yy >= ny_)
          continue;
        float& h = height_[std::size_t(yy) * nx_ + xx];
        if (std::isnan(h))
        {
          h = height_[c];
          next.push_back(std::size_t(yy) * nx_ + xx);
        }
      }
    }
    frontier.swap(next);
  }
}

float GroundModel::cellValue(int ix, int iy) const noexcept
{
  ix = std::clamp(ix, 0, nx_ - 1);
  iy = std::clamp(iy, 0, ny_ - 1);
  return height_[std::size_t(iy) * nx_ + ix];
}

float GroundModel::heightAt(float x, float y) const noexcept
{
  if (method_ == GroundMethod::Ransac)
    return plane_.heightAt(x, y);
  // Cell values stand at cell centres.
  const double fx = (x - x0_) / cell_ - 0.5, fy = (y - y0_) / cell_ - 0.5;
  const int ix = int(std::floor(fx)), iy = int(std::floor(fy));
  const float tx = float(std::clamp(fx - ix, 0.0, 1.0)), ty = float(std::clamp(fy - iy, 0.0, 1.0));
  const float a = cellValue(ix, iy), b = cellValue(ix + 1, iy);
  const float c = cellValue(ix, iy + 1), d = cellValue(ix + 1, iy + 1);
  return (a * (1 - tx) + b * tx) * (1 - ty) + (c * (1 - tx) + d * tx) * ty;
}

} // namespace trestle
