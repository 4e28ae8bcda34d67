#pragma once
// Screen-space selection of raw points for the brush: the points whose projection falls inside a
// circle or a lasso polygon, either every one of them (see-through) or only those visible at their
// pixel (what you see is what you paint), then grown to whole superpoints of a level.
//
// Visibility comes from the depth buffer of the frame on screen when the caller passes it, or
// else from a point-splat z-buffer computed here over the points near the brush. A point counts
// as visible when it lies within a tolerance behind the front-most surface at its pixel; the
// tolerance is measured in world units along the pixel's ray (so it means the same near and far,
// under perspective and orthographic cameras alike) and turned once per brush pixel into a
// window-depth threshold, so that the test per point is one comparison.
//
// Work per query: the boxes of PointBlocks are projected, and only the points of blocks reaching
// the brush are; in parallel (TBB) with buffers kept between queries (no per-point allocation).
// One object serves one query at a time (the GUI thread); it keeps pointers to the cloud and the
// index, which must outlive it.

#include "core/cloud/PointCloud.h"
#include "core/labels/ClipRegion.h"
#include "core/labels/PointBlocks.h"
#include "core/labels/SuperpointIndex.h"
#include "core/labels/ViewProjection.h"

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace trestle
{

enum class DepthMode
{
  Visible,   ///< only points visible at their pixel (the default)
  SeeThrough ///< every point inside the brush, however deep
};

struct BrushDepth
{
  DepthMode mode = DepthMode::Visible;
  /// Window depths of the frame on screen, width x height floats, row 0 at the bottom (as
  /// glReadPixels gives them); null: splat the points near the brush into a z-buffer here.
  const float* depthBuffer = nullptr;
  /// With depthWidth and depthHeight > 0, depthBuffer holds only that rectangle of the frame
  /// (lower-left pixel depthX, depthY; rows from the bottom), e.g. read around the brush alone;
  /// brush pixels outside it count as empty.
  int depthX = 0, depthY = 0, depthWidth = 0, depthHeight = 0;
  /// A point behind the front-most surface at its pixel still counts as visible when it is at
  /// most toleranceWorld + tolerancePixels * (its pixel footprint) behind it, in world units.
  double toleranceWorld = 0.05;
  double tolerancePixels = 1.5;
  /// Side in pixels of the squares points are drawn as, rounded to whole pixels (the computed
  /// z-buffer only).
  double splatSize = 2.0;
  /// Points outside this region (when set and active) take no part: they are neither selected
  /// nor hide the points behind them in the computed z-buffer (the view does not draw them).
  const ClipRegion* clip = nullptr;
};

/// A lasso: vertices in window coordinates, closed implicitly, even-odd rule (concave and
/// self-crossing outlines are fine).
using WindowPolygon = std::vector<std::array<double, 2>>;

/// The point under a cursor and its superpoint at the asked level.
struct PickedPoint
{
  std::uint32_t point = 0;
  std::uint32_t superpoint = 0; ///< = point at level 0
  WindowPoint window;
};

class BrushSelection
{
public:
  /// `index` may be null (no partition yet): level 0 only.
  explicit BrushSelection(const PointCloud& cloud, const SuperpointIndex* index = nullptr);
  ~BrushSelection();

  /// Raw points whose projection lies within `radius` window pixels of (x, y) (window
  /// coordinates, see ViewProjection), drawn (inside the clip volume) and, in Visible mode,
  /// visible. `out` is replaced; ordered as the blocks, no duplicates.
  void selectCircle(const ViewProjection& view,
                    double x,
                    double y,
                    double radius,
                    const BrushDepth& depth,
                    std::vector<std::uint32_t>& out);
  std::vector<std::uint32_t> selectCircle(const ViewProjection& view,
                                          double x,
                                          double y,
                                          double radius,
                                          const BrushDepth& depth);

  /// Raw points whose projection lies inside `polygon` (same rules as selectCircle).
  void selectPolygon(const ViewProjection& view,
                     const WindowPolygon& polygon,
                     const BrushDepth& depth,
                     std::vector<std::uint32_t>& out);
  std::vector<std::uint32_t> selectPolygon(const ViewProjection& view,
                                           const WindowPolygon& polygon,
                                           const BrushDepth& depth);

  /// All raw points of the superpoints at `level` that `points` touch (chosen by `pick`); level 0:
  /// the points themselves. Sorted within each superpoint, no duplicates.
  std::vector<std::uint32_t> expandToLevel(const std::vector<std::uint32_t>& points,
                                           int level,
                                           SuperpointPick pick = SuperpointPick::AnyHit) const;

  /// The drawn (and in Visible mode visible) point nearest to window (x, y) within `pickRadius`
  /// pixels, the front-most among equally near ones, with its superpoint at `level`: what the
  /// hover highlight shows. Empty when no point is there.
  std::optional<PickedPoint> superpointUnder(const ViewProjection& view,
                                             double x,
                                             double y,
                                             int level,
                                             const BrushDepth& depth,
                                             double pickRadius = 3.0);

  const PointBlocks& blocks() const noexcept { return blocks_; }
  const SuperpointIndex* index() const noexcept { return index_; }
  /// Points projected by the last query (blocks the brush reached), for the benchmark.
  std::size_t lastProjectedPoints() const noexcept { return lastProjected_; }

private:
  template<class Region>
  void select(const ViewProjection& view,
              const Region& region,
              const BrushDepth& depth,
              std::vector<std::uint32_t>& out);
  // The stages of select (BrushSelection.cpp): the candidate blocks, the visibility per brush
  // pixel (a splatted z-buffer of our own, or the frame's), and the points kept.
  struct PixelWindow;
  std::size_t cullBlocks(const ViewProjection& view, const double cull[4]);
  template<class Region>
  void splatOwnDepth(const ViewProjection& view, const Region& region, const ClipRegion* clip,
                     int splat, const PixelWindow& window);
  void copyFrameDepth(const ViewProjection& view, const BrushDepth& depth, const PixelWindow& window);
  void deepenByTolerance(const ViewProjection& view, const BrushDepth& depth, const PixelWindow& window);
  void keepVisibleSplatted();
  template<class Region>
  void selectProjected(const ViewProjection& view, const Region& region, const ClipRegion* clip,
                       bool visibleOnly, const PixelWindow& window);
  void gather(std::vector<std::uint32_t>& out) const;
  void checkLevel(int level) const;

  const float* xyz_;
  std::size_t pointCount_;
  const SuperpointIndex* index_;
  PointBlocks blocks_;
  // Buffers kept between queries (BrushSelection.cpp).
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
  std::size_t lastProjected_ = 0;
};

} // namespace trestle
