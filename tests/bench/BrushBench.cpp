// trestle-bench brush: the core side of the brush of issue 6 on a generated cloud (20 M points;
// --quick 1 M) with a synthetic 3-level partition: building the SuperpointIndex, one circle
// selection (radius 40 px, 1280 x 800) with the frame's depth buffer, with the computed z-buffer
// and see-through, one dab through BrushStroke, expanding a 100-superpoint level-1 stroke, and
// applying it through LabelHistory and undoing it. Rendering and events are not in these figures.
//
// The scene: a ground layer (rolling, z ~ 0) under a deck layer (z = 8) of the same footprint,
// 2 points per 5 cm voxel, seen whole from above at an angle, so the deck hides the ground and
// depth-aware selection has something to reject. Level 1 = 0.7 m tiles (~400 points), level 2 =
// 4.2 m, level 3 = 21 m, per layer.

#include "BenchCommand.h"
#include "BenchUtil.h"
#ifdef TRESTLE_BENCH_GUI
#include "BrushViewBench.h"
#endif
#include "core/labels/BrushSelection.h"
#include "core/labels/BrushStroke.h"
#include "core/labels/LabelHistory.h"
#include "core/labels/SuperpointIndex.h"
#include "core/util/Parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace trestle::bench
{
namespace
{

constexpr std::uint32_t kVoxelsAcross = 625;                 // 31.25 m of 5 cm voxels
constexpr std::uint32_t kTile1 = 14, kTile2 = 6, kTile3 = 5; // children per side at each level
constexpr int kWidth = 1280, kHeight = 800;

std::uint32_t mix(std::uint64_t x)
{
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  x ^= x >> 33;
  return static_cast<std::uint32_t>(x);
}

struct Scene
{
  std::uint32_t along = 0; ///< voxels along x per layer
  std::uint32_t n1x = 0, n1y = 0, n2x = 0, n2y = 0, n3x = 0, n3y = 0;
  PointCloud cloud;
  Partition partition;
};

std::uint32_t ceilDiv(std::uint32_t a, std::uint32_t b)
{
  return (a + b - 1) / b;
}

/// 2 layers x along x kVoxelsAcross voxels x 2 points. Point p and p + N/2 share voxel p, as two
/// flight passes over the same ground would.
Scene makeScene(std::size_t points)
{
  Scene s;
  s.along =
    std::max<std::uint32_t>(kTile1, static_cast<std::uint32_t>(points / (4 * kVoxelsAcross)));
  const std::uint32_t perLayer = s.along * kVoxelsAcross, voxels = 2 * perLayer;
  const std::size_t n = 2 * std::size_t(voxels);
  s.n1x = ceilDiv(s.along, kTile1);
  s.n1y = ceilDiv(kVoxelsAcross, kTile1);
  s.n2x = ceilDiv(s.n1x, kTile2);
  s.n2y = ceilDiv(s.n1y, kTile2);
  s.n3x = ceilDiv(s.n2x, kTile3);
  s.n3y = ceilDiv(s.n2y, kTile3);

  s.cloud.resize(n);
  std::uint8_t* labels = s.cloud.allocateLabels();
  Partition& p = s.partition;
  p.cloudPointCount = n;
  p.voxels.voxelSize = 0.05;
  p.voxels.count = voxels;
  p.voxels.pointToVoxel.resize(n);
  float* xyz = s.cloud.xyz();
  parallelForBlocks(n,
                    [&](std::size_t b, std::size_t e)
                    {
                      for (std::size_t i = b; i < e; ++i)
                      {
                        const std::uint32_t v = static_cast<std::uint32_t>(i % voxels);
                        const std::uint32_t layer = v / perLayer,
                                            ix = (v % perLayer) / kVoxelsAcross,
                                            iy = v % kVoxelsAcross;
                        const std::uint32_t h = mix(i);
                        const float x = 0.05f * (ix + (h & 0xffff) / 65536.0f);
                        const float y = 0.05f * (iy + (h >> 16) / 65536.0f);
                        xyz[3 * i] = x;
                        xyz[3 * i + 1] = y;
                        xyz[3 * i + 2] = layer ? 8.0f : 0.5f * std::sin(x / 10.0f);
                        labels[i] = layer ? 2 : 0;
                        p.voxels.pointToVoxel[i] = v;
                      }
                    });
  PartitionLevel l1, l2, l3;
  l1.count = 2 * s.n1x * s.n1y;
  l2.count = 2 * s.n2x * s.n2y;
  l3.count = 2 * s.n3x * s.n3y;
  l1.parent.resize(voxels);
  parallelForBlocks(voxels,
                    [&](std::size_t b, std::size_t e)
                    {
                      for (std::size_t v = b; v < e; ++v)
                      {
                        const std::uint32_t layer = std::uint32_t(v) / perLayer,
                                            ix = (std::uint32_t(v) % perLayer) / kVoxelsAcross,
                                            iy = std::uint32_t(v) % kVoxelsAcross;
                        l1.parent[v] = (layer * s.n1x + ix / kTile1) * s.n1y + iy / kTile1;
                      }
                    });
  l2.parent.resize(l1.count);
  for (std::uint32_t t = 0; t < l1.count; ++t)
  {
    const std::uint32_t layer = t / (s.n1x * s.n1y), tx = (t / s.n1y) % s.n1x, ty = t % s.n1y;
    l2.parent[t] = (layer * s.n2x + tx / kTile2) * s.n2y + ty / kTile2;
  }
  l3.parent.resize(l2.count);
  for (std::uint32_t t = 0; t < l2.count; ++t)
  {
    const std::uint32_t layer = t / (s.n2x * s.n2y), tx = (t / s.n2y) % s.n2x, ty = t % s.n2y;
    l3.parent[t] = (layer * s.n3x + tx / kTile3) * s.n3y + ty / kTile3;
  }
  p.levels = { std::move(l1), std::move(l2), std::move(l3) };
  return s;
}

/// OpenGL lookAt * perspective, column-major.
std::array<double, 16> camera(const std::array<double, 3>& eye,
                              const std::array<double, 3>& at,
                              double fovyDegrees,
                              double zNear,
                              double zFar)
{
  const auto normalise = [](std::array<double, 3> v)
  {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<double, 3>{ v[0] / l, v[1] / l, v[2] / l };
  };
  const auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    return std::array<double, 3>{ a[1] * b[2] - a[2] * b[1],
                                  a[2] * b[0] - a[0] * b[2],
                                  a[0] * b[1] - a[1] * b[0] };
  };
  const auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b)
  { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const auto f = normalise({ at[0] - eye[0], at[1] - eye[1], at[2] - eye[2] });
  const auto side = normalise(cross(f, { 0, 0, 1 }));
  const auto up = cross(side, f);
  std::array<double, 16> view{};
  for (int c = 0; c < 3; ++c)
  {
    view[c * 4 + 0] = side[c];
    view[c * 4 + 1] = up[c];
    view[c * 4 + 2] = -f[c];
  }
  view[12] = -dot(side, eye);
  view[13] = -dot(up, eye);
  view[14] = dot(f, eye);
  view[15] = 1;
  const double t = 1.0 / std::tan(fovyDegrees * M_PI / 360.0);
  std::array<double, 16> proj{};
  proj[0] = t * kHeight / kWidth;
  proj[5] = t;
  proj[10] = (zFar + zNear) / (zNear - zFar);
  proj[11] = -1;
  proj[14] = 2 * zFar * zNear / (zNear - zFar);
  std::array<double, 16> m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k)
        m[c * 4 + r] += proj[k * 4 + r] * view[c * 4 + k];
  return m;
}

/// The depth buffer a GL frame of 2-pixel point splats would hold (1 = nothing drawn).
std::vector<float> renderDepth(const PointCloud& cloud, const ViewProjection& view)
{
  std::unique_ptr<std::atomic<std::uint32_t>[]> cells(
    new std::atomic<std::uint32_t>[std::size_t(kWidth) * kHeight]);
  const float one = 1.0f;
  std::uint32_t oneBits;
  std::memcpy(&oneBits, &one, 4);
  for (std::size_t c = 0; c < std::size_t(kWidth) * kHeight; ++c)
    cells[c].store(oneBits, std::memory_order_relaxed);
  parallelForBlocks(
    cloud.size(),
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
      {
        const float* q = cloud.xyz() + 3 * i;
        const WindowPoint p = view.project(q[0], q[1], q[2]);
        if (!p.drawn)
          continue;
        const float d = static_cast<float>(p.depth);
        std::uint32_t bits;
        std::memcpy(&bits, &d, 4);
        for (int row = int(std::ceil(p.y - 1.5)); row <= int(std::ceil(p.y + 0.5)) - 1; ++row)
          for (int col = int(std::ceil(p.x - 1.5)); col <= int(std::ceil(p.x + 0.5)) - 1; ++col)
          {
            if (row < 0 || col < 0 || row >= kHeight || col >= kWidth)
              continue;
            auto& cell = cells[std::size_t(row) * kWidth + col];
            std::uint32_t cur = cell.load(std::memory_order_relaxed);
            while (bits < cur && !cell.compare_exchange_weak(cur, bits, std::memory_order_relaxed))
            {
            }
          }
      }
    });
  std::vector<float> depth(std::size_t(kWidth) * kHeight);
  for (std::size_t c = 0; c < depth.size(); ++c)
  {
    const std::uint32_t bits = cells[c].load(std::memory_order_relaxed);
    std::memcpy(&depth[c], &bits, 4);
  }
  return depth;
}

class BrushBench final : public BenchCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--points", points_, "Points of the generated cloud (default 2e7; quick 1e6)");
    app.add_option("--radius", radius_, "Brush radius, pixels");
    app.add_flag("--no-edl", noEyeDome_, "End-to-end figures without eye-dome lighting");
  }

  int run(const BenchContext& context) override
  {
    const std::size_t points =
      points_ > 0 ? static_cast<std::size_t>(points_) : (context.quick ? 1000000 : 20000000);
    const int repeats = std::max(1, context.repeats);
    Scene scene = makeScene(points);
    const PointCloud& cloud = scene.cloud;
    report("brush.points", double(cloud.size()), "points");
    for (int l = 0; l < 3; ++l)
      report("brush.level" + std::to_string(l + 1) + ".superpoints",
             scene.partition.levels[l].count,
             "superpoints");

    std::unique_ptr<SuperpointIndex> index;
    report("brush.index_build",
           1e3 * medianSeconds(repeats,
                               [&]
                               {
                                 index.reset();
                                 index = std::make_unique<SuperpointIndex>(scene.partition);
                               }),
           "ms");
    report("brush.index_bytes_per_point", double(index->memoryBytes()) / double(cloud.size()), "B");
    std::unique_ptr<BrushSelection> brush;
    report("brush.blocks_build",
           1e3 * medianSeconds(repeats,
                               [&]
                               {
                                 brush.reset();
                                 brush = std::make_unique<BrushSelection>(cloud, index.get());
                               }),
           "ms");
    report("brush.blocks", double(brush->blocks().blockCount()), "blocks");

    // The whole bridge in view from above and to the side; the brush at the viewport centre.
    const double length = 0.05 * scene.along, width = 0.05 * kVoxelsAcross;
    const ViewProjection view(camera({ 0.5 * length, 0.5 * width - 0.6 * length, 0.75 * length },
                                     { 0.5 * length, 0.5 * width, 4 },
                                     30,
                                     1,
                                     4 * length),
                              kWidth,
                              kHeight);
    const std::vector<float> depthBuffer = renderDepth(cloud, view);
    const double cx = 0.5 * kWidth, cy = 0.5 * kHeight;

    BrushDepth withBuffer;
    withBuffer.depthBuffer = depthBuffer.data();
    BrushDepth computed;
    BrushDepth seeThrough;
    seeThrough.mode = DepthMode::SeeThrough;
    std::vector<std::uint32_t> selected;
    int failures = 0;
    const auto measureCircle = [&](const std::string& name, const BrushDepth& depth)
    {
      const double seconds = medianSeconds(
        repeats, [&] { brush->selectCircle(view, cx, cy, radius_, depth, selected); });
      report("brush.circle_" + name, 1e3 * seconds, "ms");
      report("brush.circle_" + name + ".selected", double(selected.size()), "points");
      if (selected.empty())
        ++failures;
    };
    // How well the depth test separates the layers: deck points it keeps out of those inside the
    // brush (1 = none lost at this viewing angle) and ground points it lets through.
    const auto deckPoints = [&](const std::vector<std::uint32_t>& chosen)
    {
      std::size_t n = 0;
      for (std::uint32_t p : chosen)
        n += cloud.xyz()[3 * std::size_t(p) + 2] > 4.0f;
      return n;
    };
    measureCircle("depth_buffer", withBuffer);
    const std::size_t visibleCount = selected.size();
    const std::size_t visibleDeck = deckPoints(selected);
    measureCircle("computed_zbuffer", computed);
    const std::size_t computedDeck = deckPoints(selected);
    const std::size_t computedCount = selected.size();
    measureCircle("see_through", seeThrough);
    const double deckInside = double(std::max<std::size_t>(1, deckPoints(selected)));
    report("brush.circle_depth_buffer.deck_kept", double(visibleDeck) / deckInside, "");
    report("brush.circle_depth_buffer.ground_kept", double(visibleCount - visibleDeck), "points");
    report("brush.circle_computed_zbuffer.deck_kept", double(computedDeck) / deckInside, "");
    report(
      "brush.circle_computed_zbuffer.ground_kept", double(computedCount - computedDeck), "points");
    report("brush.circle.projected", double(brush->lastProjectedPoints()), "points");
    if (selected.size() <= visibleCount) // the deck must hide some ground
      ++failures;
    report("brush.hover_pick",
           1e3 *
             medianSeconds(repeats, [&] { brush->superpointUnder(view, cx, cy, 1, withBuffer); }),
           "ms");

    // One dab through a level-1 stroke: selection (depth buffer) + growing to superpoints.
    std::size_t joined = 0;
    report("brush.dab_level1",
           1e3 * medianSeconds(
                   repeats,
                   [&]
                   {
                     BrushStroke stroke(index.get(), cloud.size(), BrushSettings{ 3, 1, {}, {} });
                     brush->selectCircle(view, cx, cy, radius_, withBuffer, selected);
                     joined = stroke.add(selected).size();
                   }),
           "ms");
    report("brush.dab_level1.points", double(joined), "points");

    // A 100-superpoint stroke at level 1: a 10 x 10 block of deck tiles near the middle.
    std::vector<std::uint32_t> tiles;
    const std::uint32_t tx0 = scene.n1x / 2 - 5, ty0 = scene.n1y / 2 - 5;
    for (std::uint32_t i = 0; i < 10; ++i)
      for (std::uint32_t j = 0; j < 10; ++j)
        tiles.push_back((1 * scene.n1x + tx0 + i) * scene.n1y + ty0 + j);
    std::vector<std::uint32_t> strokePoints;
    report("brush.expand_100_level1",
           1e3 * medianSeconds(repeats, [&] { index->expand(1, tiles, strokePoints); }),
           "ms");
    report("brush.expand_100_level1.points", double(strokePoints.size()), "points");

    PointCloud& labelled = scene.cloud;
    LabelHistory history(labelled.labels(), labelled.size());
    std::vector<double> paintSeconds, undoSeconds;
    for (int r = 0; r < repeats; ++r)
    {
      const LabelEdit* edit = nullptr;
      paintSeconds.push_back(timeSeconds([&] { edit = history.paint(strokePoints, 3, 1); }));
      if (!edit || edit->points.size() != strokePoints.size())
        ++failures;
      undoSeconds.push_back(timeSeconds([&] { history.undo(); }));
    }
    report("brush.paint_100_level1", 1e3 * median(paintSeconds), "ms");
    report("brush.undo_100_level1", 1e3 * median(undoSeconds), "ms");
    for (std::uint32_t p : strokePoints)
      if (labelled.labels()[p] != 2)
        ++failures;
#ifdef TRESTLE_BENCH_GUI
    // End to end through the BrushTool on a CloudView (GUI builds, X display).
    brush.reset();
    BrushViewOptions viewOptions;
    viewOptions.radius = radius_;
    viewOptions.eyeDome = !noEyeDome_;
    viewOptions.dabs = context.quick ? 10 : 30;
    viewOptions.undos = context.quick ? 3 : 7;
    failures += runBrushViewBench(context, std::make_shared<PointCloud>(std::move(scene.cloud)),
      scene.partition, *index, tiles, viewOptions);
#endif
    return failures;
  }

private:
  double points_ = 0;
  double radius_ = 40;
  bool noEyeDome_ = false;
};

} // namespace

TRESTLE_REGISTER_BENCH(
  BrushBench,
  "brush",
  60,
  "SuperpointIndex build, circle selection, expansion and paint/undo on a 20 M-point cloud");

} // namespace trestle::bench
