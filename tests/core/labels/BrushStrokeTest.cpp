#include "core/labels/BrushStroke.h"

#include "TestCameras.h"
#include "core/labels/BrushSelection.h"

#include <gtest/gtest.h>
#include <random>
#include <set>

using namespace trestle;
using namespace trestle::test;

namespace
{

/// A 100 x 40 grid of points (one per unit cell, at z = 0) with level 1 = 10 x 10 tiles and
/// level 2 = halves of the grid, seen by an orthographic camera whose window equals x and y.
struct GridScene
{
  static constexpr int w = 100, h = 40;
  PointCloud cloud;
  Partition partition;
  std::vector<std::uint8_t> labels;

  GridScene()
  {
    cloud.resize(w * h);
    partition.voxels.count = w * h;
    partition.voxels.pointToVoxel.resize(w * h);
    PartitionLevel l1, l2;
    l1.count = (w / 10) * (h / 10);
    l1.parent.resize(w * h);
    l2.count = 2;
    l2.parent.resize(l1.count);
    std::mt19937 rng(1);
    labels.resize(w * h);
    for (int i = 0; i < w * h; ++i)
    {
      const int x = i % w, y = i / w;
      cloud.xyz()[3 * i] = x + 0.5f;
      cloud.xyz()[3 * i + 1] = y + 0.5f;
      cloud.xyz()[3 * i + 2] = 0;
      partition.voxels.pointToVoxel[i] = i;
      l1.parent[i] = tile(i);
      l2.parent[tile(i)] = x < w / 2 ? 0 : 1;
      labels[i] = static_cast<std::uint8_t>(rng() % 4);
    }
    partition.levels = { l1, l2 };
  }
  static std::uint32_t tile(int i) { return (i / w / 10) * (w / 10) + (i % w) / 10; }
};

BrushDepth seeThrough()
{
  BrushDepth d;
  d.mode = DepthMode::SeeThrough;
  return d;
}

} // namespace

TEST(BrushStroke, OneStrokeIsOneEditAndUndoRestoresLabelsExactly)
{
  GridScene scene;
  const auto original = scene.labels;
  const SuperpointIndex index(scene.partition);
  BrushSelection brush(scene.cloud, &index);
  const ViewProjection view(
    ortho(0, GridScene::w, 0, GridScene::h, -1, 1), GridScene::w, GridScene::h);
  LabelHistory history(scene.labels.data(), scene.labels.size());

  BrushSettings settings;
  settings.classId = 2;
  settings.level = 1;
  BrushStroke stroke(&index, scene.cloud.size(), settings);
  // Three overlapping dabs along y = 15 from x = 12 to 32: tiles 11, 12, 13 of row 1.
  std::set<std::uint32_t> previewed;
  for (double x : { 12.0, 22.0, 32.0 })
  {
    const auto& joined = stroke.add(brush.selectCircle(view, x, 15, 2, seeThrough()));
    for (std::uint32_t p : joined)
      EXPECT_TRUE(previewed.insert(p).second) << "point " << p << " previewed twice";
  }
  EXPECT_EQ(stroke.size(), 3u);
  std::set<std::uint32_t> expected;
  for (std::uint32_t i = 0; i < scene.labels.size(); ++i)
    if (GridScene::tile(i) >= 11 && GridScene::tile(i) <= 13)
      expected.insert(i);
  EXPECT_EQ(previewed, expected);

  const LabelEdit* edit = stroke.commit(history);
  ASSERT_NE(edit, nullptr);
  EXPECT_TRUE(stroke.empty());
  EXPECT_EQ(history.edits().size(), 1u);
  EXPECT_EQ(edit->level, 1);
  for (std::uint32_t i = 0; i < scene.labels.size(); ++i)
    EXPECT_EQ(scene.labels[i], expected.count(i) ? 2 : original[i]) << "point " << i;
  const auto painted = scene.labels;

  ASSERT_NE(history.undo(), nullptr);
  EXPECT_EQ(scene.labels, original);
  ASSERT_NE(history.redo(), nullptr);
  EXPECT_EQ(scene.labels, painted);
}

TEST(BrushStroke, OnlyFromAndMajorityShapeWhatIsPainted)
{
  GridScene scene;
  const auto original = scene.labels;
  const SuperpointIndex index(scene.partition);
  BrushSelection brush(scene.cloud, &index);
  const ViewProjection view(
    ortho(0, GridScene::w, 0, GridScene::h, -1, 1), GridScene::w, GridScene::h);
  LabelHistory history(scene.labels.data(), scene.labels.size());

  // Majority over the whole stroke: tile 0 (x 0..10, y 0..10, 100 points) joins once more than
  // half of its points have been under the brush, whichever dabs brought them.
  BrushSettings settings;
  settings.classId = 3;
  settings.level = 1;
  settings.pick = SuperpointPick::Majority;
  settings.onlyFrom = std::uint8_t{ 1 };
  BrushStroke stroke(&index, scene.cloud.size(), settings);
  const WindowPolygon left{ { 0, 0 }, { 3, 0 }, { 3, 10 }, { 0, 10 } };    // columns 0..2
  const WindowPolygon right{ { 8, 0 }, { 10, 0 }, { 10, 10 }, { 8, 10 } }; // columns 8..9
  EXPECT_TRUE(stroke.add(brush.selectPolygon(view, left, seeThrough())).empty());
  EXPECT_TRUE(stroke.add(brush.selectPolygon(view, left, seeThrough())).empty()); // same points
  EXPECT_TRUE(stroke.empty());
  // 50 of 100 is not more than half.
  EXPECT_TRUE(stroke.add(brush.selectPolygon(view, right, seeThrough())).empty());
  const WindowPolygon middle{ { 3, 0 }, { 4, 0 }, { 4, 10 }, { 3, 10 } }; // column 3: 60 of 100
  EXPECT_EQ(stroke.add(brush.selectPolygon(view, middle, seeThrough())).size(), 100u);
  const LabelEdit* edit = stroke.commit(history);
  ASSERT_NE(edit, nullptr);
  for (std::uint32_t i = 0; i < scene.labels.size(); ++i)
  {
    const bool inTile = GridScene::tile(i) == 0;
    EXPECT_EQ(scene.labels[i], inTile && original[i] == 1 ? 3 : original[i]) << "point " << i;
  }
  history.undo();
  EXPECT_EQ(scene.labels, original);
}

TEST(BrushStroke, RawPointStrokeAndEmptyStroke)
{
  GridScene scene;
  LabelHistory history(scene.labels.data(), scene.labels.size());
  BrushSettings settings;
  settings.classId = 255;
  settings.level = 0;
  BrushStroke stroke(nullptr, scene.cloud.size(), settings);
  EXPECT_EQ(stroke.commit(history), nullptr); // nothing gathered: no history entry
  EXPECT_FALSE(history.canUndo());
  stroke.add({ 5, 7, 5 });
  EXPECT_EQ(stroke.points(), (std::vector<std::uint32_t>{ 5, 7 }));
  EXPECT_THROW(stroke.add({ 4000 }), std::out_of_range);
  const LabelEdit* edit = stroke.commit(history);
  ASSERT_NE(edit, nullptr);
  EXPECT_EQ(edit->points, (std::vector<std::uint32_t>{ 5, 7 }));
  EXPECT_EQ(scene.labels[5], 255);
  EXPECT_THROW(BrushStroke(nullptr, scene.cloud.size(), BrushSettings{}), std::out_of_range);
}
