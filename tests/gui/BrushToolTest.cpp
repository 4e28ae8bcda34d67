// The brush on a real CloudView under X (Xvfb): synthesized mouse and key input on the render
// widget paints whole superpoints, depth-aware or see-through, lasso, the only-class filter,
// Escape, undo/redo, a locked tool, and a screenshot of a painted cloud against its baseline.
//
// The scene (LayeredScene.h) is seen from straight above, so the deck hides the ground.

#include "widgets/BrushTool.h"

#include "ImageCompare.h"
#include "LayeredScene.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/LabelHistory.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"
#include "widgets/CloudView.h"

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>
#include <bitset>
#include <cmath>
#include <cstdlib>
#include <gtest/gtest.h>
#include <memory>
#include <set>

namespace trestle
{
namespace
{
using widgets::BrushTool;
using widgets::CloudView;

using testing::isDeck;
using testing::kDeckClass;
using testing::kGroundClass;
using testing::kLayer;
using testing::kSide;
using testing::kTileCentre;
using testing::LayeredScene;
using testing::makeLayeredScene;

class BrushToolTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    if (!qApp)
      GTEST_SKIP() << "no X display (run under xvfb-run)";
    scene = makeLayeredScene();
    original.assign(scene->cloud->labels(), scene->cloud->labels() + scene->cloud->size());
    view = std::make_unique<CloudView>();
    view->resize(400, 400);
    view->setEyeDomeLighting(false);
    view->setCloud(scene->cloud);
    view->setStandardView(widgets::StandardView::Top);
    view->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(view.get()));
    // The deck closes: no ground point shows between its points (point sizes are device pixels).
    view->setPointSize(6 * view->devicePixelRatio());
    view->redraw();
    QApplication::processEvents();
    tool = std::make_unique<BrushTool>(view.get());
    tool->setTarget(scene->history.get(), scene->index.get());
    tool->setEnabled(true);
    tool->setClass(3);
    tool->setLevel(1);
    tool->setRadius(4);
  }

  void TearDown() override
  {
    tool.reset();
    view.reset();
  }

  /// Widget position of a local point.
  QPoint at(double x, double y, double z) const
  {
    const ViewProjection vp = view->viewProjection();
    const WindowPoint w = vp.project(x, y, z);
    const double dpr = view->devicePixelRatio();
    return QPoint(static_cast<int>(w.x / dpr), static_cast<int>((vp.height() - w.y) / dpr));
  }

  void mouse(QEvent::Type type,
             QPoint position,
             Qt::MouseButtons buttons,
             Qt::MouseButton button = Qt::LeftButton,
             Qt::KeyboardModifiers modifiers = Qt::NoModifier)
  {
    QWidget* target = view->renderWidget();
    QMouseEvent event(type, position, target->mapToGlobal(position), button, buttons, modifiers);
    QApplication::sendEvent(target, &event);
  }

  void drag(const std::vector<QPoint>& path)
  {
    mouse(QEvent::MouseButtonPress, path.front(), Qt::LeftButton);
    for (std::size_t k = 1; k < path.size(); ++k)
      mouse(QEvent::MouseMove, path[k], Qt::LeftButton, Qt::NoButton);
    mouse(QEvent::MouseButtonRelease, path.back(), Qt::NoButton);
  }

  std::vector<std::uint32_t> changedPoints() const
  {
    std::vector<std::uint32_t> changed;
    for (std::uint32_t i = 0; i < scene->cloud->size(); ++i)
      if (scene->cloud->labels()[i] != original[i])
        changed.push_back(i);
    return changed;
  }

  /// Level-1 superpoints of `points`, and whether each is painted whole.
  std::set<std::uint32_t> superpointsOf(const std::vector<std::uint32_t>& points) const
  {
    std::set<std::uint32_t> ids;
    for (std::uint32_t p : points)
      ids.insert(scene->index->superpointOf(p, 1));
    return ids;
  }

  void expectWholeSuperpoints(const std::vector<std::uint32_t>& changed, std::uint8_t classId)
  {
    for (std::uint32_t s : superpointsOf(changed))
      for (std::uint32_t p : scene->index->pointsOf(1, s))
        EXPECT_EQ(scene->cloud->labels()[p], classId) << "superpoint " << s << " point " << p;
  }

  std::unique_ptr<LayeredScene> scene;
  std::vector<std::uint8_t> original;
  std::unique_ptr<CloudView> view;
  std::unique_ptr<BrushTool> tool;
};

TEST_F(BrushToolTest, StrokePaintsWholeVisibleSuperpointsOnly)
{
  QSignalSpy committed(tool.get(), &BrushTool::strokeCommitted);
  // Inside the deck tile (5, 5): x, y in [5, 6) m, away from its edges.
  drag({ at(5.3, 5.5, 1), at(5.5, 5.5, 1), at(5.7, 5.5, 1) });
  ASSERT_EQ(committed.count(), 1);
  const auto changed = changedPoints();
  ASSERT_EQ(changed.size(), 100u) << "one whole 1 m tile of 100 points";
  for (std::uint32_t p : changed)
    EXPECT_TRUE(isDeck(p)) << "the hidden ground under the deck stays as it was";
  expectWholeSuperpoints(changed, 3);
  EXPECT_EQ(*superpointsOf(changed).begin(), scene->index->superpointOf(kTileCentre, 1));
  const auto edit = committed.front().front().value<LabelEdit>();
  EXPECT_EQ(edit.points, changed);
  EXPECT_EQ(edit.level, 1);
  EXPECT_TRUE(tool->status().frameDepth) << "visibility came from the frame's depth buffer";
  // What the screen shows is what the cloud holds.
  for (std::uint32_t p : changed)
    EXPECT_EQ(view->displayedLabel(p), 3);
}

TEST_F(BrushToolTest, DepthComesFromTheFrameWithEyeDomeLightingToo)
{
  view->setEyeDomeLighting(true);
  view->redraw();
  drag({ at(5.5, 5.5, 1) });
  EXPECT_TRUE(tool->status().frameDepth) << "the depth buffer of the EDL frame was read";
  const auto changed = changedPoints();
  ASSERT_EQ(changed.size(), 100u);
  for (std::uint32_t p : changed)
    EXPECT_TRUE(isDeck(p));
}

TEST_F(BrushToolTest, HiddenClassesAreNeverPainted)
{
  std::bitset<256> hidden;
  hidden[kDeckClass] = true;
  view->setHiddenClasses(hidden);
  // With the deck hidden the ground shows, and the brush paints the ground only.
  drag({ at(5.5, 5.5, 1) });
  auto changed = changedPoints();
  ASSERT_EQ(changed.size(), 100u);
  for (std::uint32_t p : changed)
    EXPECT_FALSE(isDeck(p));
  // See-through too leaves the hidden deck alone.
  tool->setSeeThrough(true);
  drag({ at(2.5, 2.5, 1) });
  changed = changedPoints();
  EXPECT_EQ(changed.size(), 200u);
  for (std::uint32_t p : changed)
    EXPECT_FALSE(isDeck(p));
}

TEST_F(BrushToolTest, AFastDragLeavesNoGaps)
{
  // Two mouse events 6 m apart along y = 5.5: every tile in between is painted.
  drag({ at(1.5, 5.5, 1), at(8.5, 5.5, 1) });
  const auto tiles = superpointsOf(changedPoints());
  for (int tx = 1; tx <= 8; ++tx)
    EXPECT_TRUE(
      tiles.count(scene->index->superpointOf(std::uint32_t((10 * tx + 5) * kSide + 55), 1)))
      << "tile x = " << tx;
  EXPECT_EQ(tiles.size(), 8u);
}

TEST_F(BrushToolTest, SeeThroughPaintsTheHiddenLayerToo)
{
  tool->setSeeThrough(true);
  drag({ at(5.5, 5.5, 1) });
  const auto changed = changedPoints();
  ASSERT_EQ(changed.size(), 200u) << "the deck tile and the ground tile under it";
  std::size_t ground = 0;
  for (std::uint32_t p : changed)
    ground += isDeck(p) ? 0 : 1;
  EXPECT_EQ(ground, 100u);
  expectWholeSuperpoints(changed, 3);
}

TEST_F(BrushToolTest, UndoAndRedoRestoreExactly)
{
  QSignalSpy labelsChanged(tool.get(), &BrushTool::labelsChanged);
  drag({ at(2.5, 2.5, 1), at(4.5, 2.5, 1) });
  const std::vector<std::uint8_t> painted(scene->cloud->labels(),
                                          scene->cloud->labels() + scene->cloud->size());
  ASSERT_GE(changedPoints().size(), 300u) << "a drag across three tiles";
  tool->undoAction()->trigger();
  EXPECT_TRUE(changedPoints().empty());
  for (std::uint32_t i = 0; i < scene->cloud->size(); ++i)
    ASSERT_EQ(view->displayedLabel(i), original[i]);
  tool->redoAction()->trigger();
  EXPECT_TRUE(std::equal(painted.begin(), painted.end(), scene->cloud->labels()));
  for (std::uint32_t i = 0; i < scene->cloud->size(); ++i)
    ASSERT_EQ(view->displayedLabel(i), painted[i]);
  EXPECT_EQ(labelsChanged.count(), 3);
}

TEST_F(BrushToolTest, OnlyClassFilterLeavesOtherClassesAlone)
{
  // Half the deck tile is parapet (3), half background (0); paint superstructure (2) over
  // background only.
  for (std::uint32_t p : scene->index->pointsOf(1, scene->index->superpointOf(kTileCentre, 1)))
    scene->cloud->labels()[p] = p % 2 ? 3 : 0;
  original.assign(scene->cloud->labels(), scene->cloud->labels() + scene->cloud->size());
  view->updateAllColors();
  tool->setClass(2);
  tool->setOnlyFrom(std::uint8_t{ 0 });
  drag({ at(5.5, 5.5, 1) });
  const auto changed = changedPoints();
  ASSERT_EQ(changed.size(), 50u);
  for (std::uint32_t p : changed)
  {
    EXPECT_EQ(original[p], 0);
    EXPECT_EQ(scene->cloud->labels()[p], 2);
  }
}

TEST_F(BrushToolTest, LassoFillsTheOutline)
{
  tool->setLassoMode(true);
  // A square around tiles x in [2, 4), y in [6, 8): 4 deck tiles, whole.
  drag({ at(2.2, 6.2, 1), at(3.8, 6.2, 1), at(3.8, 7.8, 1), at(2.2, 7.8, 1) });
  const auto changed = changedPoints();
  EXPECT_EQ(changed.size(), 400u);
  EXPECT_EQ(superpointsOf(changed).size(), 4u);
  for (std::uint32_t p : changed)
    EXPECT_TRUE(isDeck(p));
  expectWholeSuperpoints(changed, 3);
}

TEST_F(BrushToolTest, PaintAtIsOneCircleDabInEitherMode)
{
  QSignalSpy committed(tool.get(), &BrushTool::strokeCommitted);
  tool->setLassoMode(true);
  EXPECT_TRUE(tool->paintAt(at(5.5, 5.5, 1)));
  EXPECT_EQ(changedPoints().size(), 100u);
  EXPECT_EQ(committed.count(), 1);
  EXPECT_TRUE(tool->status().lasso);
  EXPECT_FALSE(tool->paintAt(at(5.5, 5.5, 1))) << "nothing left to change there";
}

TEST_F(BrushToolTest, EscapeDropsTheStroke)
{
  mouse(QEvent::MouseButtonPress, at(5.5, 5.5, 1), Qt::LeftButton);
  mouse(QEvent::MouseMove, at(6.5, 5.5, 1), Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(tool->status().stroking);
  EXPECT_EQ(view->displayedLabel(kTileCentre), 3) << "the stroke shows while it is drawn";
  // A window action on Escape does not take the key from a stroke in progress.
  QAction escapeAction(QStringLiteral("escape"));
  escapeAction.setShortcut(QKeySequence(Qt::Key_Escape));
  QSignalSpy escapeTriggered(&escapeAction, &QAction::triggered);
  view->addAction(&escapeAction);
  view->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(view.get()));
  view->renderWidget()->setFocus();
  QTest::keyClick(view->renderWidget(), Qt::Key_Escape);
  EXPECT_EQ(escapeTriggered.count(), 0);
  mouse(QEvent::MouseButtonRelease, at(6.5, 5.5, 1), Qt::NoButton);
  EXPECT_TRUE(changedPoints().empty());
  EXPECT_FALSE(scene->history->canUndo());
  EXPECT_EQ(view->displayedLabel(kTileCentre), kDeckClass);
}

TEST_F(BrushToolTest, LockedToolRefusesWithAMessage)
{
  QSignalSpy refused(tool.get(), &BrushTool::strokeRefused);
  tool->setLocked(true, QStringLiteral("Partition is running"));
  drag({ at(5.5, 5.5, 1), at(6.5, 5.5, 1) });
  ASSERT_EQ(refused.count(), 1);
  EXPECT_EQ(refused.front().front().toString(), QStringLiteral("Partition is running"));
  EXPECT_TRUE(changedPoints().empty());
  tool->setLocked(false);
  drag({ at(5.5, 5.5, 1) });
  EXPECT_EQ(changedPoints().size(), 100u);
}

TEST_F(BrushToolTest, UndoWhileLockedIsRefusedToo)
{
  drag({ at(5.5, 5.5, 1) });
  ASSERT_EQ(changedPoints().size(), 100u);
  QSignalSpy refused(tool.get(), &BrushTool::strokeRefused);
  tool->setLocked(true, QStringLiteral("Prediction is running"));
  tool->undo();
  EXPECT_EQ(refused.count(), 1);
  EXPECT_EQ(changedPoints().size(), 100u);
  tool->setLocked(false);
  tool->undo();
  EXPECT_TRUE(changedPoints().empty());
}

TEST_F(BrushToolTest, WithoutAPartitionTheBrushPaintsRawPoints)
{
  tool->setTarget(scene->history.get(), nullptr);
  EXPECT_EQ(tool->status().level, 0);
  tool->setLevel(2);
  EXPECT_EQ(tool->status().level, 0) << "no superpoint levels without a partition";
  drag({ at(5.5, 5.5, 1) });
  const auto changed = changedPoints();
  ASSERT_FALSE(changed.empty());
  EXPECT_LT(changed.size(), 30u) << "the points under a 4-pixel brush, not a whole tile";
  for (std::uint32_t p : changed)
  {
    EXPECT_TRUE(isDeck(p));
    const float* q = scene->cloud->xyz() + 3 * std::size_t(p);
    EXPECT_LT(std::hypot(q[0] - 5.5, q[1] - 5.5), 0.3);
  }
}

TEST_F(BrushToolTest, KeysSwitchClassLevelAndRadius)
{
  QWidget* w = view->renderWidget();
  for (QAction* a : tool->actions())
  {
    EXPECT_FALSE(a->text().isEmpty());
    EXPECT_FALSE(a->shortcut().isEmpty()) << a->text().toStdString();
    EXPECT_FALSE(a->toolTip().isEmpty()) << a->text().toStdString();
    w->addAction(a);
  }
  view->activateWindow();
  ASSERT_TRUE(QTest::qWaitForWindowActive(view.get()));
  w->setFocus();
  QTest::keyClick(w, Qt::Key_2);
  EXPECT_EQ(tool->status().classId, 1);
  QTest::keyClick(w, Qt::Key_0);
  EXPECT_EQ(tool->status().classId, kUnlabelled);
  QTest::keyClick(w, Qt::Key_2, Qt::AltModifier);
  EXPECT_EQ(tool->status().level, 2);
  QTest::keyClick(w, Qt::Key_3, Qt::AltModifier);
  EXPECT_EQ(tool->status().level, 2) << "the partition has two levels";
  const double r = tool->status().radius;
  QTest::keyClick(w, Qt::Key_BracketRight);
  EXPECT_GT(tool->status().radius, r);
  QTest::keyClick(w, Qt::Key_B);
  EXPECT_FALSE(tool->isEnabled());
}

TEST_F(BrushToolTest, CtrlWheelSetsTheRadiusAndThePlainWheelStillZooms)
{
  QWidget* target = view->renderWidget();
  const QPoint centre = at(5, 5, 1);
  auto wheel = [&](int delta, Qt::KeyboardModifiers modifiers)
  {
    QWheelEvent event(QPointF(centre),
                      QPointF(target->mapToGlobal(centre)),
                      QPoint(),
                      QPoint(0, delta),
                      Qt::NoButton,
                      modifiers,
                      Qt::NoScrollPhase,
                      false);
    QApplication::sendEvent(target, &event);
  };
  const double r = tool->status().radius;
  wheel(120, Qt::ControlModifier);
  EXPECT_GT(tool->status().radius, r);
  wheel(-240, Qt::ControlModifier);
  EXPECT_LT(tool->status().radius, r);
  const ViewProjection before = view->viewProjection();
  const double radius = tool->status().radius;
  wheel(120, Qt::NoModifier);
  EXPECT_EQ(tool->status().radius, radius);
  EXPECT_NE(view->viewProjection().matrix(), before.matrix()) << "the camera zoomed";
}

TEST_F(BrushToolTest, OtherButtonsAndTheBrushOffMoveTheCamera)
{
  const auto before = view->viewProjection().matrix();
  const QPoint a = at(3, 3, 1), b = at(7, 6, 1);
  // Right drag (VTK's zoom) with the brush on.
  mouse(QEvent::MouseButtonPress, a, Qt::RightButton, Qt::RightButton);
  mouse(QEvent::MouseMove, b, Qt::RightButton, Qt::NoButton);
  mouse(QEvent::MouseButtonRelease, b, Qt::NoButton, Qt::RightButton);
  EXPECT_NE(view->viewProjection().matrix(), before);
  EXPECT_TRUE(changedPoints().empty());
  // Left drag with the brush off rotates instead of painting.
  tool->setEnabled(false);
  const auto rotatedFrom = view->viewProjection().matrix();
  drag({ a, b });
  EXPECT_NE(view->viewProjection().matrix(), rotatedFrom);
  EXPECT_TRUE(changedPoints().empty());
}

TEST_F(BrushToolTest, HoverReportsTheSuperpointUnderTheCursor)
{
  mouse(QEvent::MouseMove, at(7.5, 3.5, 1), Qt::NoButton, Qt::NoButton);
  const auto status = tool->status();
  ASSERT_TRUE(status.hoveredSuperpoint.has_value());
  EXPECT_EQ(*status.hoveredSuperpoint, scene->index->superpointOf(75 * kSide + 35, 1));
  EXPECT_EQ(status.hoveredSize, 100u);
}

TEST_F(BrushToolTest, PaintedCloudMatchesItsScreenshot)
{
  if (view->devicePixelRatio() != 1.0)
    GTEST_SKIP() << "the baseline is drawn at a device pixel ratio of 1";
  tool->setRadius(12);
  drag({ at(1.5, 1.5, 1), at(8.5, 8.5, 1) });
  tool->setClass(1);
  tool->setLevel(2);
  drag({ at(8.5, 1.5, 1) });
  ASSERT_FALSE(changedPoints().empty());
  EXPECT_TRUE(testing::matchesBaseline(view->renderImage(), QStringLiteral("brush-painted")));
}

} // namespace
} // namespace trestle
