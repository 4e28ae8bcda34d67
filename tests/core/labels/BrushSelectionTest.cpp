#include "core/labels/BrushSelection.h"

#include "TestCameras.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <set>

using namespace trestle;
using namespace trestle::test;

namespace
{

std::set<std::uint32_t> asSet(const std::vector<std::uint32_t>& v)
{
  return { v.begin(), v.end() };
}

PointCloud cloudOf(const std::vector<std::array<float, 3>>& points)
{
  PointCloud cloud;
  cloud.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    std::copy(points[i].begin(), points[i].end(), cloud.xyz() + 3 * i);
  return cloud;
}

/// Jittered points in [0, w) x [0, h) at z = 0, in row-major order (compact blocks); with an
/// orthographic camera over the same rectangle, window coordinates equal x and y.
std::vector<std::array<float, 3>> jitteredGrid(int w, int h, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> jitter(0.05f, 0.95f);
  std::vector<std::array<float, 3>> points;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      points.push_back({ x + jitter(rng), y + jitter(rng), 0.0f });
  return points;
}

/// A dense plane at z = 0 over [-2, 2]^2 (2 cm spacing, finer than the 2.5 cm pixels of the
/// camera lookDownZ(10) at 800 pixels high), then the extra points.
std::vector<std::array<float, 3>> planeAnd(const std::vector<std::array<float, 3>>& extra)
{
  std::vector<std::array<float, 3>> points;
  for (int y = -100; y <= 100; ++y)
    for (int x = -100; x <= 100; ++x)
      points.push_back({ 0.02f * x + 0.001f, 0.02f * y + 0.001f, 0.0f });
  points.insert(points.end(), extra.begin(), extra.end());
  return points;
}

BrushDepth seeThrough()
{
  BrushDepth d;
  d.mode = DepthMode::SeeThrough;
  return d;
}

} // namespace

TEST(ViewProjection, KnownPointLandsOnTheRightPixel)
{
  // 90 degree perspective from z = 10 over a 1280 x 800 viewport: at z = 0 the view is 32 m wide
  // and 20 m high, so window x = (x / 16 + 1) * 640, window y = (y / 10 + 1) * 400.
  const ViewProjection view(lookDownZ(10, 1280.0 / 800.0), 1280, 800);
  const WindowPoint centre = view.project(0, 0, 0);
  EXPECT_TRUE(centre.drawn);
  EXPECT_NEAR(centre.x, 640, 1e-9);
  EXPECT_NEAR(centre.y, 400, 1e-9);
  EXPECT_NEAR(centre.w, 10, 1e-9);
  // Depth of z_eye = -10 with near 1, far 100: (1 + (101/99 * 10 - 200/99) / 10) / 2.
  EXPECT_NEAR(centre.depth, 0.5 * (1 + (1010.0 - 200.0) / 990.0), 1e-12);

  const WindowPoint p = view.project(8.0125, 5.0125, 0); // centre of pixel (960, 600)
  EXPECT_EQ(static_cast<int>(p.x), 960);
  EXPECT_EQ(static_cast<int>(p.y), 600);
  EXPECT_NEAR(p.x, 960.5, 1e-9);
  EXPECT_NEAR(p.y, 600.5, 1e-9);
  // The same pixel named from the top-left corner, as a Qt widget does: row 800 - 1 - 600.
  const auto centreOfPixel = view.topLeftPixelCentre(960, 199);
  EXPECT_DOUBLE_EQ(centreOfPixel[0], 960.5);
  EXPECT_DOUBLE_EQ(centreOfPixel[1], 600.5);

  const auto back = view.unproject(p.x, p.y, p.depth);
  EXPECT_NEAR(back[0], 8.0125, 1e-9);
  EXPECT_NEAR(back[1], 5.0125, 1e-9);
  EXPECT_NEAR(back[2], 0, 1e-9);

  EXPECT_FALSE(view.project(0, 0, 20).drawn);   // behind the camera
  EXPECT_FALSE(view.project(0, 0, -95).drawn);  // beyond the far plane (z_eye -105)
  EXPECT_FALSE(view.project(16.5, 0, 0).drawn); // right of the viewport
  EXPECT_TRUE(view.project(15.5, 0, 0).drawn);
  // One pixel is 2.5 cm at w = 10.
  EXPECT_NEAR(view.pixelSizeAtUnitW() * 10, 10.0 / 400.0, 1e-9);
}

TEST(BrushSelection, CircleSelectsExactlyThePointsInside)
{
  const int w = 200, h = 100;
  const auto points = jitteredGrid(w, h, 3);
  const PointCloud cloud = cloudOf(points);
  BrushSelection brush(cloud);
  const ViewProjection view(ortho(0, w, 0, h, -10, 10), w, h);
  const double cx = 73.3, cy = 41.7, r = 17.5;
  std::set<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    const double dx = points[i][0] - cx, dy = points[i][1] - cy;
    if (dx * dx + dy * dy <= r * r)
      expected.insert(i);
  }
  ASSERT_GT(expected.size(), 900u); // ~ pi r^2
  const auto seen = brush.selectCircle(view, cx, cy, r, seeThrough());
  EXPECT_EQ(seen.size(), expected.size()); // no duplicates
  EXPECT_EQ(asSet(seen), expected);
  EXPECT_LT(brush.lastProjectedPoints(), points.size() / 2); // boxes culled most blocks
  // All points lie on one plane facing the camera: depth-aware selects the same points.
  EXPECT_EQ(asSet(brush.selectCircle(view, cx, cy, r, BrushDepth{})), expected);
  // A brush partly off the viewport selects what is on it; one wholly off selects nothing.
  EXPECT_FALSE(brush.selectCircle(view, 2, 2, 5, seeThrough()).empty());
  EXPECT_TRUE(brush.selectCircle(view, -50, 50, 10, seeThrough()).empty());
}

TEST(BrushSelection, HiddenPointIsPaintedOnlyWhenSeeingThrough)
{
  const std::array<float, 3> hidden{ 0.1f, 0.1f, -1.0f };       // 1 m behind the plane
  const std::array<float, 3> justBehind{ -0.3f, 0.2f, -0.03f }; // within the 5 cm tolerance
  const auto points = planeAnd({ hidden, justBehind });
  const std::uint32_t hiddenId = static_cast<std::uint32_t>(points.size() - 2);
  const std::uint32_t justBehindId = hiddenId + 1;
  const PointCloud cloud = cloudOf(points);
  BrushSelection brush(cloud);
  const ViewProjection view(lookDownZ(10, 1280.0 / 800.0), 1280, 800);
  const WindowPoint at = view.project(hidden[0], hidden[1], hidden[2]);
  ASSERT_TRUE(at.drawn);

  const auto computed = asSet(brush.selectCircle(view, at.x, at.y, 30, BrushDepth{}));
  EXPECT_EQ(computed.count(hiddenId), 0u);
  EXPECT_GT(computed.size(), 1000u); // the plane under the brush is selected
  EXPECT_EQ(asSet(brush.selectCircle(view, at.x, at.y, 30, seeThrough())).count(hiddenId), 1u);

  // The same with the frame's depth buffer: the plane faces the camera, one depth everywhere.
  const float planeDepth = static_cast<float>(view.project(0, 0, 0).depth);
  std::vector<float> buffer(1280 * 800, planeDepth);
  BrushDepth fromBuffer;
  fromBuffer.depthBuffer = buffer.data();
  const auto buffered = asSet(brush.selectCircle(view, at.x, at.y, 30, fromBuffer));
  EXPECT_EQ(buffered.count(hiddenId), 0u);
  EXPECT_EQ(buffered.size(), computed.size());
  // Only the rectangle around the brush read back, as a GUI would: the same selection.
  const int bx = static_cast<int>(at.x) - 40, by = static_cast<int>(at.y) - 40;
  std::vector<float> window(81 * 81, planeDepth);
  BrushDepth fromWindow;
  fromWindow.depthBuffer = window.data();
  fromWindow.depthX = bx;
  fromWindow.depthY = by;
  fromWindow.depthWidth = fromWindow.depthHeight = 81;
  EXPECT_EQ(asSet(brush.selectCircle(view, at.x, at.y, 30, fromWindow)), buffered);
  // A window that misses the brush hides nothing.
  fromWindow.depthX = 0;
  fromWindow.depthY = 0;
  EXPECT_EQ(asSet(brush.selectCircle(view, at.x, at.y, 30, fromWindow)).count(hiddenId), 1u);
  // An empty frame (far plane everywhere) hides nothing.
  std::fill(buffer.begin(), buffer.end(), 1.0f);
  EXPECT_EQ(asSet(brush.selectCircle(view, at.x, at.y, 30, fromBuffer)).count(hiddenId), 1u);

  // 3 cm behind the surface is within the tolerance; with none it is hidden.
  const WindowPoint near = view.project(justBehind[0], justBehind[1], justBehind[2]);
  EXPECT_EQ(asSet(brush.selectCircle(view, near.x, near.y, 4, BrushDepth{})).count(justBehindId),
            1u);
  BrushDepth strict;
  strict.toleranceWorld = 0.001;
  strict.tolerancePixels = 0;
  EXPECT_EQ(asSet(brush.selectCircle(view, near.x, near.y, 4, strict)).count(justBehindId), 0u);
}

TEST(BrushSelection, PointsBehindTheCameraAreNeverSelected)
{
  auto points = planeAnd({});
  for (int i = 0; i < 50; ++i)
    points.push_back({ 0.01f * i, 0.0f, 12.0f + 0.1f * i }); // behind the eye at z = 10
  const PointCloud cloud = cloudOf(points);
  BrushSelection brush(cloud);
  const ViewProjection view(lookDownZ(10, 1.6), 1280, 800);
  for (std::uint32_t p : brush.selectCircle(view, 640, 400, 400, seeThrough()))
    EXPECT_EQ(cloud.xyz()[3 * p + 2], 0.0f);
}

TEST(BrushSelection, ConcaveLassoSelectsExactlyThePointsInside)
{
  const int w = 120, h = 80;
  const auto points = jitteredGrid(w, h, 11);
  const PointCloud cloud = cloudOf(points);
  BrushSelection brush(cloud);
  const ViewProjection view(ortho(0, w, 0, h, -10, 10), w, h);

  // A U: two uprights and a base; the notch between the uprights is outside.
  const WindowPolygon u{ { 10, 10 }, { 50, 10 }, { 50, 50 }, { 40, 50 },
                         { 40, 20 }, { 20, 20 }, { 20, 50 }, { 10, 50 } };
  const auto inRect = [](const std::array<float, 3>& p, double x0, double y0, double x1, double y1)
  { return p[0] > x0 && p[0] < x1 && p[1] > y0 && p[1] < y1; };
  std::set<std::uint32_t> expectedU;
  for (std::uint32_t i = 0; i < points.size(); ++i)
    if (inRect(points[i], 10, 10, 20, 50) || inRect(points[i], 10, 10, 50, 20) ||
        inRect(points[i], 40, 10, 50, 50))
      expectedU.insert(i);
  EXPECT_EQ(asSet(brush.selectPolygon(view, u, seeThrough())), expectedU);

  // A chevron with slanted edges: the triangle (60,10) (110,40) (60,70) minus (60,10) (80,40)
  // (60,70), checked with half-plane tests.
  const WindowPolygon chevron{ { 60, 10 }, { 110, 40 }, { 60, 70 }, { 80, 40 } };
  const auto left = [](double ax, double ay, double bx, double by, double px, double py)
  { return (bx - ax) * (py - ay) - (by - ay) * (px - ax); };
  std::set<std::uint32_t> expectedChevron;
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    const double x = points[i][0], y = points[i][1];
    const bool inOuter = left(60, 10, 110, 40, x, y) > 0 && left(110, 40, 60, 70, x, y) > 0 &&
                         left(60, 70, 60, 10, x, y) > 0;
    const bool inNotch = left(60, 10, 80, 40, x, y) > 0 && left(80, 40, 60, 70, x, y) > 0 &&
                         left(60, 70, 60, 10, x, y) > 0;
    if (inOuter && !inNotch)
      expectedChevron.insert(i);
  }
  ASSERT_GT(expectedChevron.size(), 500u);
  EXPECT_EQ(asSet(brush.selectPolygon(view, chevron, seeThrough())), expectedChevron);
  EXPECT_TRUE(brush.selectPolygon(view, { { 1, 1 }, { 5, 5 } }, seeThrough()).empty());
  // A lasso dragged far beyond the window still selects everything inside it, cheaply.
  const WindowPolygon huge{ { -1e9, -1e9 }, { 1e9, -1e9 }, { 0, 1e9 } };
  EXPECT_EQ(brush.selectPolygon(view, huge, seeThrough()).size(), points.size());
}

TEST(BrushSelection, ExpandsToWholeSuperpointsAndPicksTheOneUnderTheCursor)
{
  // 200 x 100 grid; level 1 = 10 x 10 tiles, level 2 = 50 x 50 tiles; voxels = grid cells.
  const int w = 200, h = 100;
  const auto points = jitteredGrid(w, h, 5);
  const PointCloud cloud = cloudOf(points);
  Partition partition;
  partition.voxels.count = w * h;
  partition.voxels.pointToVoxel.resize(points.size());
  PartitionLevel l1, l2;
  l1.count = (w / 10) * (h / 10);
  l2.count = (w / 50) * (h / 50);
  l1.parent.resize(partition.voxels.count);
  l2.parent.resize(l1.count);
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    const int x = i % w, y = i / w;
    partition.voxels.pointToVoxel[i] = i;
    l1.parent[i] = (y / 10) * (w / 10) + x / 10;
    l2.parent[(y / 10) * (w / 10) + x / 10] = (y / 50) * (w / 50) + x / 50;
  }
  partition.levels = { l1, l2 };
  const SuperpointIndex index(partition);
  BrushSelection brush(cloud, &index);
  const ViewProjection view(ortho(0, w, 0, h, -10, 10), w, h);

  // A 3-pixel brush at (105, 45) touches tiles x 10..10 (cells 102..107) and y 4..4.
  const auto hit = brush.selectCircle(view, 105, 45, 3, seeThrough());
  ASSERT_FALSE(hit.empty());
  const auto tileOf = [&](std::uint32_t p) { return (p / w / 10) * (w / 10) + (p % w) / 10; };
  std::set<std::uint32_t> tiles;
  for (std::uint32_t p : hit)
    tiles.insert(tileOf(p));
  EXPECT_EQ(tiles, (std::set<std::uint32_t>{ 4 * 20 + 10 }));
  EXPECT_EQ(asSet(brush.expandToLevel(hit, 0)), asSet(hit));
  const auto level1 = brush.expandToLevel(hit, 1);
  EXPECT_EQ(level1.size(), 100u);
  for (std::uint32_t p : level1)
    EXPECT_EQ(tileOf(p), 4u * 20 + 10);
  const auto level2 = brush.expandToLevel(hit, 2);
  EXPECT_EQ(level2.size(), 2500u);
  for (std::uint32_t p : level2)
    EXPECT_TRUE((p % w) / 50 == 2 && (p / w) / 50 == 0);
  // Majority: 28 of 100 points hit is not enough.
  EXPECT_TRUE(brush.expandToLevel(hit, 1, SuperpointPick::Majority).empty());
  EXPECT_EQ(brush
              .expandToLevel(
                brush.selectCircle(view, 105, 45, 7, seeThrough()), 1, SuperpointPick::Majority)
              .size(),
            100u);

  const auto picked = brush.superpointUnder(view, 37.5, 62.5, 1, BrushDepth{});
  ASSERT_TRUE(picked.has_value());
  EXPECT_EQ(picked->superpoint, 6u * 20 + 3);
  std::uint32_t nearest = 0;
  double best = 1e9;
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    const double d = std::hypot(points[i][0] - 37.5, points[i][1] - 62.5);
    if (d < best)
      best = d, nearest = i;
  }
  EXPECT_EQ(picked->point, nearest);
  EXPECT_FALSE(brush.superpointUnder(view, 500, 500, 1, BrushDepth{}).has_value());
  EXPECT_THROW(brush.expandToLevel(hit, 3), std::out_of_range);
}

TEST(BrushSelection, CullingNeverDropsAPointUnderAnObliquePerspective)
{
  // Two layers (z = 0 and z = 5) of a jittered 200 x 100 grid, level 1 = 10 x 10 tiles per layer,
  // seen at an angle with the camera close enough that some tiles straddle the eye's plane.
  const int w = 200, h = 100;
  auto points = jitteredGrid(w, h, 9);
  const std::size_t layer = points.size();
  for (std::size_t i = 0; i < layer; ++i)
    points.push_back({ points[i][0], points[i][1], 5.0f });
  const PointCloud cloud = cloudOf(points);
  Partition partition;
  partition.voxels.count = static_cast<std::uint32_t>(points.size());
  partition.voxels.pointToVoxel.resize(points.size());
  PartitionLevel l1;
  l1.count = 2 * (w / 10) * (h / 10);
  l1.parent.resize(points.size());
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    const std::uint32_t cell = i % layer, x = cell % w, y = cell / w;
    partition.voxels.pointToVoxel[i] = i;
    l1.parent[i] = (i >= layer ? l1.count / 2 : 0) + (y / 10) * (w / 10) + x / 10;
  }
  partition.levels = { l1 };
  const SuperpointIndex index(partition);
  BrushSelection brush(cloud, &index);
  const ViewProjection view(
    multiply(perspective(60, 1.6, 0.5, 500), lookAt({ 100, 30, 12 }, { 100, 60, 0 })), 1280, 800);
  for (const auto& [x, y, r] : std::vector<std::array<double, 3>>{
         { 640, 400, 40 }, { 100, 200, 80 }, { 1200, 50, 60 }, { 640, 790, 300 } })
  {
    std::set<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < points.size(); ++i)
    {
      const WindowPoint p = view.project(points[i][0], points[i][1], points[i][2]);
      if (p.drawn && (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) <= r * r)
        expected.insert(i);
    }
    const auto seen = brush.selectCircle(view, x, y, r, seeThrough());
    EXPECT_EQ(seen.size(), expected.size());
    EXPECT_EQ(asSet(seen), expected) << "brush at " << x << ", " << y;
    EXPECT_FALSE(expected.empty()) << "brush at " << x << ", " << y;
  }
}

TEST(BrushSelection, ClippedPointsAreNeitherSelectedNorHideWhatIsBehind)
{
  // A deck plane at z = 0 over a point 1 m below it: with the deck clipped away (a slab below
  // z = -0.5), the point under it is visible and the deck is not selected.
  const std::array<float, 3> under{ 0.1f, 0.1f, -1.0f };
  const auto points = planeAnd({ under });
  const std::uint32_t underId = static_cast<std::uint32_t>(points.size() - 1);
  const PointCloud cloud = cloudOf(points);
  BrushSelection brush(cloud);
  const ViewProjection view(lookDownZ(10, 1280.0 / 800.0), 1280, 800);
  const WindowPoint at = view.project(under[0], under[1], under[2]);
  ASSERT_TRUE(at.drawn);
  ClipRegion slab;
  slab.shape = ClipRegion::Shape::Slab;
  slab.slabMin = -2;
  slab.slabMax = -0.5;
  BrushDepth clipped;
  clipped.clip = &slab;
  EXPECT_EQ(asSet(brush.selectCircle(view, at.x, at.y, 30, clipped)),
            (std::set<std::uint32_t>{ underId }));
  // See-through: still only what is inside the clip.
  BrushDepth clippedThrough = seeThrough();
  clippedThrough.clip = &slab;
  EXPECT_EQ(asSet(brush.selectCircle(view, at.x, at.y, 30, clippedThrough)),
            (std::set<std::uint32_t>{ underId }));
  // Inverted: the deck only, and the point under it is hidden by the deck again.
  slab.invert = true;
  const auto deck = asSet(brush.selectCircle(view, at.x, at.y, 30, clipped));
  EXPECT_GT(deck.size(), 1000u);
  EXPECT_EQ(deck.count(underId), 0u);
  // An inactive region clips nothing.
  const ClipRegion none;
  BrushDepth unclipped;
  unclipped.clip = &none;
  EXPECT_EQ(asSet(brush.selectCircle(view, at.x, at.y, 30, unclipped)),
            asSet(brush.selectCircle(view, at.x, at.y, 30, BrushDepth{})));
}
