#include "core/labels/BrushSelection.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace trestle
{
namespace
{

/// Blocks per TBB task in the per-point passes (a block holds up to 1024 points).
constexpr std::size_t kBlockGrain = 8;

/// ceil and floor without a libm call (x86-64 without SSE 4.1 has no rounding instruction) for
/// values well inside the int range, as window coordinates are.
inline int ceilToInt(double v) noexcept
{
  const int i = static_cast<int>(v);
  return i + (v > i);
}
inline int floorToInt(double v) noexcept
{
  const int i = static_cast<int>(v);
  return i - (v < i);
}

struct WindowBox
{
  double x0, y0, x1, y1;
};

class CircleRegion
{
public:
  CircleRegion(double x, double y, double radius)
    : x_(x)
    , y_(y)
    , r2_(radius * radius)
    , box_{ x - radius, y - radius, x + radius, y + radius }
  {
  }
  const WindowBox& box() const noexcept { return box_; }
  bool contains(double x, double y) const noexcept
  {
    const double dx = x - x_, dy = y - y_;
    return dx * dx + dy * dy <= r2_;
  }

private:
  double x_, y_, r2_;
  WindowBox box_;
};

/// Even-odd polygon test with the edges bucketed by pixel row: a point only looks at the edges
/// that span its row, so a lasso of hundreds of vertices costs a few edge tests per point.
class PolygonRegion
{
public:
  PolygonRegion(const WindowPolygon& polygon, int viewportHeight)
    : vertices_(polygon)
  {
    box_ = { std::numeric_limits<double>::max(),
             std::numeric_limits<double>::max(),
             std::numeric_limits<double>::lowest(),
             std::numeric_limits<double>::lowest() };
    for (const auto& v : vertices_)
    {
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]))
        throw std::invalid_argument("lasso vertex is not a finite window position");
      box_.x0 = std::min(box_.x0, v[0]);
      box_.y0 = std::min(box_.y0, v[1]);
      box_.x1 = std::max(box_.x1, v[0]);
      box_.y1 = std::max(box_.y1, v[1]);
    }
    if (vertices_.size() < 3)
    {
      box_ = { 0, 0, -1, -1 }; // selects nothing
      return;
    }
    // Rows only where the viewport is: a lasso dragged far outside the window costs nothing.
    rowMin_ = std::max(0.0, std::floor(box_.y0));
    const double rowMax = std::min(double(viewportHeight - 1), std::floor(box_.y1));
    if (rowMax < rowMin_)
    {
      box_ = { 0, 0, -1, -1 };
      return;
    }
    const std::size_t rows = static_cast<std::size_t>(rowMax - rowMin_) + 1;
    rowFirst_.assign(rows + 1, 0);
    // Edges wholly above or below the viewport rows get an empty range (r0 > r1).
    const auto rowsOf = [&](std::size_t e, std::size_t& r0, std::size_t& r1)
    {
      const auto& a = vertices_[e];
      const auto& b = vertices_[(e + 1) % vertices_.size()];
      const double lo = std::max(rowMin_, std::floor(std::min(a[1], b[1])));
      const double hi = std::min(rowMax, std::floor(std::max(a[1], b[1])));
      r0 = lo <= hi ? static_cast<std::size_t>(lo - rowMin_) : 1;
      r1 = lo <= hi ? static_cast<std::size_t>(hi - rowMin_) : 0;
    };
    for (std::size_t e = 0; e < vertices_.size(); ++e)
    {
      std::size_t r0, r1;
      rowsOf(e, r0, r1);
      for (std::size_t r = r0; r <= r1; ++r)
        ++rowFirst_[r + 1];
    }
    for (std::size_t r = 0; r < rows; ++r)
      rowFirst_[r + 1] += rowFirst_[r];
    rowEdges_.resize(rowFirst_.back());
    std::vector<std::uint32_t> cursor(rowFirst_.begin(), rowFirst_.end() - 1);
    for (std::size_t e = 0; e < vertices_.size(); ++e)
    {
      std::size_t r0, r1;
      rowsOf(e, r0, r1);
      for (std::size_t r = r0; r <= r1; ++r)
        rowEdges_[cursor[r]++] = static_cast<std::uint32_t>(e);
    }
  }
  const WindowBox& box() const noexcept { return box_; }
  bool contains(double x, double y) const noexcept
  {
    if (!(y >= rowMin_) || y >= rowMin_ + double(rowFirst_.size() - 1))
      return false;
    const std::size_t r = static_cast<std::size_t>(floorToInt(y - rowMin_));
    bool inside = false;
    for (std::uint32_t k = rowFirst_[r]; k < rowFirst_[r + 1]; ++k)
    {
      const std::size_t e = rowEdges_[k];
      const auto& a = vertices_[e];
      const auto& b = vertices_[(e + 1) % vertices_.size()];
      if ((a[1] > y) != (b[1] > y))
      {
        const double xCross = a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
        if (x < xCross)
          inside = !inside;
      }
    }
    return inside;
  }

private:
  WindowPolygon vertices_;
  WindowBox box_;
  double rowMin_ = 0;
  std::vector<std::uint32_t> rowFirst_{ 0 };
  std::vector<std::uint32_t> rowEdges_;
};

/// True when no point of the box can be drawn inside `cull` (window box): the box lies wholly
/// outside one clip plane, or wholly before the eye's plane, or projects beside the brush. Clip
/// coordinates are affine in the point, so testing the eight corners is conservative.
bool boxMisses(const ViewProjection& view, const float* box, const WindowBox& cull) noexcept
{
  const auto& m = view.matrix();
  int outside[6] = { 0, 0, 0, 0, 0, 0 };
  int behind = 0;
  double x0 = std::numeric_limits<double>::max(), y0 = x0;
  double x1 = std::numeric_limits<double>::lowest(), y1 = x1;
  for (int c = 0; c < 8; ++c)
  {
    const double x = box[(c & 1) ? 3 : 0], y = box[(c & 2) ? 4 : 1], z = box[(c & 4) ? 5 : 2];
    const double cx = m[0] * x + m[4] * y + m[8] * z + m[12];
    const double cy = m[1] * x + m[5] * y + m[9] * z + m[13];
    const double cz = m[2] * x + m[6] * y + m[10] * z + m[14];
    const double cw = m[3] * x + m[7] * y + m[11] * z + m[15];
    outside[0] += cx < -cw;
    outside[1] += cx > cw;
    outside[2] += cy < -cw;
    outside[3] += cy > cw;
    outside[4] += cz < -cw;
    outside[5] += cz > cw;
    if (cw > 0)
    {
      const double wx = (cx / cw + 1.0) * 0.5 * view.width();
      const double wy = (cy / cw + 1.0) * 0.5 * view.height();
      x0 = std::min(x0, wx);
      x1 = std::max(x1, wx);
      y0 = std::min(y0, wy);
      y1 = std::max(y1, wy);
    }
    else
      ++behind;
  }
  for (int k : outside)
    if (k == 8)
      return true;
  if (behind == 8)
    return true;
  if (behind > 0)
    return false; // straddles the eye's plane: its window extent is unbounded
  return x1 < cull.x0 || x0 > cull.x1 || y1 < cull.y0 || y0 > cull.y1;
}

} // namespace

/// Buffers kept between queries, so a query allocates nothing once the brush has been used.
struct BrushSelection::Scratch
{
  std::vector<std::uint8_t> reached;
  std::vector<std::uint32_t> candidates;
  std::vector<std::size_t> offsets;
  std::vector<std::uint32_t> counts;
  Array<std::uint32_t> selected;
  Array<std::uint32_t> hitCell; ///< computed z-buffer: the pixel of each kept point
  Array<float> hitDepth;        ///< and its depth
  /// Per brush pixel: the surface depth, then the deepest visible window depth.
  std::vector<float> threshold;
  /// Per-thread z-buffers of the splat pass; `query` says whether this query has reset it.
  struct LocalDepth
  {
    std::vector<float> depth;
    std::uint64_t query = 0;
  };
  tbb::enumerable_thread_specific<LocalDepth> local;
  std::uint64_t query = 0;
  std::vector<std::uint32_t> pick;
};

BrushSelection::BrushSelection(const PointCloud& cloud, const SuperpointIndex* index)
  : xyz_(cloud.xyz())
  , pointCount_(cloud.size())
  , index_(index)
  , blocks_(cloud.xyz(), cloud.size(), index)
  , scratch_(std::make_unique<Scratch>())
{
}

BrushSelection::~BrushSelection() = default;

/// The brush's pixels: the frame's pixels the brush's box covers, as a zw x zh window at (i0, j0).
struct BrushSelection::PixelWindow
{
  int i0 = 0, j0 = 0, i1 = 0, j1 = 0, zw = 0, zh = 0;
  std::size_t cells = 0;
};

namespace
{
constexpr float kFar = std::numeric_limits<float>::infinity();

/// The point's window position, when the clip keeps it and it is in front of the camera.
inline bool projectKept(const float* xyz, std::uint32_t point, const ClipRegion* clip,
                        const ViewProjection& view, WindowPoint& p)
{
  const float* q = xyz + 3 * std::size_t(point);
  if (clip && !clip->contains(q[0], q[1], q[2]))
    return false;
  p = view.project(q[0], q[1], q[2]);
  return p.drawn;
}
} // namespace

std::size_t BrushSelection::cullBlocks(const ViewProjection& view, const double cullBox[4])
{
  Scratch& sc = *scratch_;
  const WindowBox cull{ cullBox[0], cullBox[1], cullBox[2], cullBox[3] };
  const std::size_t blockCount = blocks_.blockCount();
  sc.reached.resize(blockCount);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks_.groupCount(), 16),
                    [&](const tbb::blocked_range<std::size_t>& r)
                    {
                      for (std::size_t g = r.begin(); g < r.end(); ++g)
                      {
                        const std::size_t first = g * PointBlocks::kGroupSize;
                        const std::size_t last =
                          std::min(blockCount, first + PointBlocks::kGroupSize);
                        const bool groupMisses = boxMisses(view, blocks_.groupBox(g), cull);
                        for (std::size_t b = first; b < last; ++b)
                          sc.reached[b] = !groupMisses && !boxMisses(view, blocks_.box(b), cull);
                      }
                    });
  sc.candidates.clear();
  sc.offsets.assign(1, 0);
  for (std::size_t b = 0; b < blockCount; ++b)
    if (sc.reached[b])
    {
      sc.candidates.push_back(static_cast<std::uint32_t>(b));
      sc.offsets.push_back(sc.offsets.back() + (blocks_.first(b + 1) - blocks_.first(b)));
    }
  return sc.candidates.size();
}

/// Each thread splats into its own z-buffer (no atomics); the minimum of them is the frame's.
/// The points inside the brush are kept with their pixel and depth on the way, so that after
/// the z-buffer is complete they are only compared, not projected again.
template<class Region>
void BrushSelection::splatOwnDepth(const ViewProjection& view, const Region& region,
                                   const ClipRegion* clip, int splat, const PixelWindow& w)
{
  Scratch& sc = *scratch_;
  const std::size_t candidateCount = sc.candidates.size();
  const std::uint64_t query = ++sc.query;
  const double half = 0.5 * splat;
  sc.selected.resize(sc.offsets.back());
  sc.hitCell.resize(sc.offsets.back());
  sc.hitDepth.resize(sc.offsets.back());
  sc.counts.resize(candidateCount);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, candidateCount, kBlockGrain),
                    [&](const tbb::blocked_range<std::size_t>& r)
                    {
                      Scratch::LocalDepth& local = sc.local.local();
                      if (local.query != query)
                      {
                        local.depth.assign(w.cells, kFar);
                        local.query = query;
                      }
                      float* z = local.depth.data();
                      for (std::size_t k = r.begin(); k < r.end(); ++k)
                      {
                        const std::size_t b = sc.candidates[k];
                        std::uint32_t* write = sc.selected.data() + sc.offsets[k];
                        std::uint32_t* cellOut = sc.hitCell.data() + sc.offsets[k];
                        float* depthOut = sc.hitDepth.data() + sc.offsets[k];
                        std::uint32_t n = 0;
                        for (std::uint32_t i = blocks_.first(b); i < blocks_.first(b + 1); ++i)
                        {
                          const std::uint32_t point = blocks_.pointAt(i);
                          WindowPoint p;
                          if (!projectKept(xyz_, point, clip, view, p))
                            continue;
                          // Pixels whose centres fall inside the point's square: `splat` of them
                          // each way.
                          const int ax = ceilToInt(p.x - half - 0.5), ay = ceilToInt(p.y - half - 0.5);
                          const int a0 = std::max(w.i0, ax), a1 = std::min(w.i1, ax + splat - 1);
                          const int c0 = std::max(w.j0, ay), c1 = std::min(w.j1, ay + splat - 1);
                          const float d = static_cast<float>(p.depth);
                          for (int row = c0; row <= c1; ++row)
                          {
                            float* line = z + std::size_t(row - w.j0) * std::size_t(w.zw);
                            for (int col = a0; col <= a1; ++col)
                              line[col - w.i0] = std::min(line[col - w.i0], d);
                          }
                          if (!region.contains(p.x, p.y))
                            continue;
                          const int col = static_cast<int>(p.x) - w.i0, row = static_cast<int>(p.y) - w.j0;
                          if (col < 0 || col >= w.zw || row < 0 || row >= w.zh)
                            continue;
                          write[n] = point;
                          cellOut[n] = static_cast<std::uint32_t>(row * w.zw + col);
                          depthOut[n] = d;
                          ++n;
                        }
                        sc.counts[k] = n;
                      }
                    });
  sc.threshold.assign(w.cells, kFar);
  for (Scratch::LocalDepth& local : sc.local)
    if (local.query == query)
      for (std::size_t c = 0; c < w.cells; ++c)
        sc.threshold[c] = std::min(sc.threshold[c], local.depth[c]);
}

/// The frame's depth buffer over the brush. It may be a window of the frame read around the
/// brush; pixels it lacks count as empty (nothing hides a point there).
void BrushSelection::copyFrameDepth(const ViewProjection& view, const BrushDepth& depth,
                                    const PixelWindow& w)
{
  Scratch& sc = *scratch_;
  const bool whole = depth.depthWidth <= 0 || depth.depthHeight <= 0;
  const int bx = whole ? 0 : depth.depthX, by = whole ? 0 : depth.depthY;
  const int bw = whole ? view.width() : depth.depthWidth;
  const int bh = whole ? view.height() : depth.depthHeight;
  sc.threshold.assign(w.cells, kFar);
  for (int row = std::max(w.j0, by); row <= std::min(w.j1, by + bh - 1); ++row)
    for (int col = std::max(w.i0, bx); col <= std::min(w.i1, bx + bw - 1); ++col)
      sc.threshold[std::size_t(row - w.j0) * std::size_t(w.zw) + std::size_t(col - w.i0)] =
        depth.depthBuffer[std::size_t(row - by) * std::size_t(bw) + std::size_t(col - bx)];
}

/// Surface depth -> the window depth `tolerance` further along the pixel's ray. Background
/// (nothing drawn, depth 1 or more) hides nothing.
void BrushSelection::deepenByTolerance(const ViewProjection& view, const BrushDepth& depth,
                                       const PixelWindow& w)
{
  Scratch& sc = *scratch_;
  const double perW = depth.tolerancePixels * view.pixelSizeAtUnitW();
  const auto& m = view.matrix();
  for (int row = w.j0; row <= w.j1; ++row)
    for (int col = w.i0; col <= w.i1; ++col)
    {
      float& t = sc.threshold[std::size_t(row - w.j0) * std::size_t(w.zw) + std::size_t(col - w.i0)];
      if (!(t < 1.0f))
      {
        t = kFar;
        continue;
      }
      const double x = col + 0.5, y = row + 0.5;
      const auto s = view.unproject(x, y, t);
      const auto e = view.unproject(x, y, 0.0);
      double dir[3] = { s[0] - e[0], s[1] - e[1], s[2] - e[2] };
      const double length = std::sqrt(dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]);
      const double wv = m[3] * s[0] + m[7] * s[1] + m[11] * s[2] + m[15];
      const double tolerance = depth.toleranceWorld + perW * std::max(wv, 0.0);
      const double k = length > 0 ? tolerance / length : 0.0;
      const double px = s[0] + k * dir[0], py = s[1] + k * dir[1], pz = s[2] + k * dir[2];
      const double cz = m[2] * px + m[6] * py + m[10] * pz + m[14];
      const double cw = m[3] * px + m[7] * py + m[11] * pz + m[15];
      const float deeper = cw > 0 ? static_cast<float>((cz / cw + 1.0) * 0.5) : kFar;
      t = std::max(deeper, t);
    }
}

/// Of the points the splat pass kept inside the brush, those that are visible.
void BrushSelection::keepVisibleSplatted()
{
  Scratch& sc = *scratch_;
  const float* threshold = sc.threshold.data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sc.candidates.size(), kBlockGrain),
                    [&](const tbb::blocked_range<std::size_t>& r)
                    {
                      for (std::size_t k = r.begin(); k < r.end(); ++k)
                      {
                        std::uint32_t* points = sc.selected.data() + sc.offsets[k];
                        const std::uint32_t* cell = sc.hitCell.data() + sc.offsets[k];
                        const float* d = sc.hitDepth.data() + sc.offsets[k];
                        std::uint32_t n = 0;
                        for (std::uint32_t j = 0; j < sc.counts[k]; ++j)
                          if (d[j] <= threshold[cell[j]])
                            points[n++] = points[j];
                        sc.counts[k] = n;
                      }
                    });
}

/// The candidate blocks' points inside the brush (and, visibleOnly, not behind the frame's
/// depth): see-through, or depth from the frame.
template<class Region>
void BrushSelection::selectProjected(const ViewProjection& view, const Region& region,
                                     const ClipRegion* clip, bool visibleOnly, const PixelWindow& w)
{
  Scratch& sc = *scratch_;
  const std::size_t candidateCount = sc.candidates.size();
  const float* threshold = sc.threshold.data();
  sc.selected.resize(sc.offsets.back());
  sc.counts.resize(candidateCount);
  tbb::parallel_for(
    tbb::blocked_range<std::size_t>(0, candidateCount, kBlockGrain),
    [&](const tbb::blocked_range<std::size_t>& r)
    {
      for (std::size_t k = r.begin(); k < r.end(); ++k)
      {
        const std::size_t b = sc.candidates[k];
        std::uint32_t* write = sc.selected.data() + sc.offsets[k];
        std::uint32_t n = 0;
        for (std::uint32_t i = blocks_.first(b); i < blocks_.first(b + 1); ++i)
        {
          const std::uint32_t point = blocks_.pointAt(i);
          WindowPoint p;
          if (!projectKept(xyz_, point, clip, view, p) || !region.contains(p.x, p.y))
            continue;
          if (visibleOnly)
          {
            const int col = static_cast<int>(p.x) - w.i0, row = static_cast<int>(p.y) - w.j0;
            if (col < 0 || col >= w.zw || row < 0 || row >= w.zh ||
                !(static_cast<float>(p.depth) <= threshold[std::size_t(row) * w.zw + col]))
              continue;
          }
          write[n++] = point;
        }
        sc.counts[k] = n;
      }
    });
}

/// The kept points of every candidate block, packed in block order: deterministic output
/// without locks.
void BrushSelection::gather(std::vector<std::uint32_t>& out) const
{
  const Scratch& sc = *scratch_;
  std::size_t total = 0;
  for (std::uint32_t n : sc.counts)
    total += n;
  out.reserve(total);
  for (std::size_t k = 0; k < sc.candidates.size(); ++k)
    out.insert(out.end(), sc.selected.data() + sc.offsets[k],
               sc.selected.data() + sc.offsets[k] + sc.counts[k]);
}

template<class Region>
void BrushSelection::select(const ViewProjection& view,
                            const Region& region,
                            const BrushDepth& depth,
                            std::vector<std::uint32_t>& out)
{
  out.clear();
  lastProjected_ = 0;
  WindowBox box = region.box();
  box.x0 = std::max(box.x0, 0.0);
  box.y0 = std::max(box.y0, 0.0);
  box.x1 = std::min(box.x1, double(view.width()));
  box.y1 = std::min(box.y1, double(view.height()));
  if (!(box.x0 <= box.x1 && box.y0 <= box.y1))
    return;
  const ClipRegion* clip = depth.clip && depth.clip->active() ? depth.clip : nullptr;
  const bool visibleOnly = depth.mode == DepthMode::Visible;
  const bool ownZ = visibleOnly && depth.depthBuffer == nullptr;
  // Whole pixels, as GL draws point sprites.
  const int splat = std::max(1, static_cast<int>(std::lround(depth.splatSize)));
  // Points outside the brush can hide points inside it through their splats.
  const double margin = ownZ ? 0.5 * splat + 1.0 : 0.0;
  const double cull[4] = { box.x0 - margin, box.y0 - margin, box.x1 + margin, box.y1 + margin };
  const std::size_t candidateCount = cullBlocks(view, cull);
  lastProjected_ = scratch_->offsets.back();
  if (candidateCount == 0)
    return;

  PixelWindow w;
  w.i0 = static_cast<int>(std::floor(box.x0)), w.j0 = static_cast<int>(std::floor(box.y0));
  w.i1 = std::min(view.width() - 1, static_cast<int>(std::floor(box.x1)));
  w.j1 = std::min(view.height() - 1, static_cast<int>(std::floor(box.y1)));
  w.zw = w.i1 - w.i0 + 1, w.zh = w.j1 - w.j0 + 1;
  w.cells = std::size_t(w.zw) * std::size_t(w.zh);
  if (ownZ)
    splatOwnDepth(view, region, clip, splat, w);
  else if (visibleOnly)
    copyFrameDepth(view, depth, w);
  if (visibleOnly)
    deepenByTolerance(view, depth, w);
  if (ownZ)
    keepVisibleSplatted();
  else
    selectProjected(view, region, clip, visibleOnly, w);
  gather(out);
}

void BrushSelection::selectCircle(const ViewProjection& view,
                                  double x,
                                  double y,
                                  double radius,
                                  const BrushDepth& depth,
                                  std::vector<std::uint32_t>& out)
{
  if (!(radius >= 0) || !std::isfinite(x) || !std::isfinite(y))
  {
    out.clear();
    return;
  }
  select(view, CircleRegion(x, y, radius), depth, out);
}

std::vector<std::uint32_t> BrushSelection::selectCircle(const ViewProjection& view,
                                                        double x,
                                                        double y,
                                                        double radius,
                                                        const BrushDepth& depth)
{
  std::vector<std::uint32_t> out;
  selectCircle(view, x, y, radius, depth, out);
  return out;
}

void BrushSelection::selectPolygon(const ViewProjection& view,
                                   const WindowPolygon& polygon,
                                   const BrushDepth& depth,
                                   std::vector<std::uint32_t>& out)
{
  select(view, PolygonRegion(polygon, view.height()), depth, out);
}

std::vector<std::uint32_t> BrushSelection::selectPolygon(const ViewProjection& view,
                                                         const WindowPolygon& polygon,
                                                         const BrushDepth& depth)
{
  std::vector<std::uint32_t> out;
  selectPolygon(view, polygon, depth, out);
  return out;
}

void BrushSelection::checkLevel(int level) const
{
  const int levels = index_ ? index_->levelCount() : 0;
  if (level < 0 || level > levels)
    throw std::out_of_range("brush level " + std::to_string(level) + " outside 0.." +
                            std::to_string(levels) + (index_ ? "" : " (no partition)"));
}

std::vector<std::uint32_t> BrushSelection::expandToLevel(const std::vector<std::uint32_t>& points,
                                                         int level,
                                                         SuperpointPick pick) const
{
  checkLevel(level);
  if (level == 0)
  {
    std::vector<std::uint32_t> unique(points);
    std::sort(unique.begin(), unique.end());
    unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
    if (!unique.empty() && unique.back() >= pointCount_)
      throw std::out_of_range("point " + std::to_string(unique.back()) + " of " +
                              std::to_string(pointCount_));
    return unique;
  }
  return index_->expand(level, index_->superpointsHit(points, level, pick));
}

std::optional<PickedPoint> BrushSelection::superpointUnder(const ViewProjection& view,
                                                           double x,
                                                           double y,
                                                           int level,
                                                           const BrushDepth& depth,
                                                           double pickRadius)
{
  checkLevel(level);
  selectCircle(view, x, y, pickRadius, depth, scratch_->pick);
  std::optional<PickedPoint> best;
  double bestDistance = 0;
  for (std::uint32_t point : scratch_->pick)
  {
    const float* q = xyz_ + 3 * std::size_t(point);
    const WindowPoint p = view.project(q[0], q[1], q[2]);
    const double d = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
    if (!best || d < bestDistance || (d == bestDistance && p.depth < best->window.depth))
    {
      best = PickedPoint{ point, point, p };
      bestDistance = d;
    }
  }
  if (best && level > 0)
    best->superpoint = index_->superpointOf(best->point, level);
  return best;
}

} // namespace trestle
