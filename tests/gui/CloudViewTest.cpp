// CloudView's view features of issue 6 §3 on a real window under X: hiding and soloing classes
// through ClassVisibilityActions, the error mode drawn by the shader palette, flying to a
// superpoint, and the superpoint colour level following the brush.

#include "widgets/CloudView.h"

#include "LayeredScene.h"
#include "widgets/BrushTool.h"
#include "widgets/ClassVisibilityActions.h"
#include "widgets/PointColorizer.h"

#include <QAction>
#include <QApplication>
#include <QTest>
#include <bitset>
#include <cmath>
#include <gtest/gtest.h>

namespace trestle
{
namespace
{
using namespace trestle::testing;
using widgets::CloudView;

class CloudViewTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    if (!qApp)
      GTEST_SKIP() << "no X display (run under xvfb-run)";
    scene = makeLayeredScene();
    view = std::make_unique<CloudView>();
    view->resize(300, 300);
    view->setEyeDomeLighting(false);
    view->setPointSize(6);
    view->setCloud(scene->cloud);
    view->setPartition(&scene->partition, scene->index.get());
    view->setStandardView(widgets::StandardView::Top);
    view->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(view.get()));
  }

  /// Colour on screen at a local point.
  QColor pixelAt(double x, double y, double z)
  {
    const QImage image = view->renderImage();
    const ViewProjection vp = view->viewProjection();
    const WindowPoint w = vp.project(x, y, z);
    const double scale = image.width() / double(vp.width());
    return image.pixelColor(static_cast<int>(w.x * scale),
                            static_cast<int>((vp.height() - w.y) * scale));
  }

  static bool near(const QColor& c, const std::array<std::uint8_t, 3>& rgb)
  {
    return std::abs(c.red() - rgb[0]) + std::abs(c.green() - rgb[1]) + std::abs(c.blue() - rgb[2]) <
           30;
  }

  std::unique_ptr<LayeredScene> scene;
  std::unique_ptr<CloudView> view;
};

TEST_F(CloudViewTest, HideAndSoloClassesThroughTheActions)
{
  widgets::ClassVisibilityActions visibility(view.get());
  const auto deck = view->classColor(kDeckClass), ground = view->classColor(kGroundClass);
  ASSERT_FALSE(near(QColor(deck[0], deck[1], deck[2]), ground));
  EXPECT_TRUE(near(pixelAt(5, 5, 1), deck));

  QAction* deckToggle = nullptr;
  QAction* groundSolo = nullptr;
  for (QAction* a : visibility.actions())
  {
    EXPECT_FALSE(a->shortcut().isEmpty());
    EXPECT_FALSE(a->toolTip().isEmpty());
    if (a->isCheckable() && a->data().toUInt() == kDeckClass)
      deckToggle = a;
    if (a->shortcut() == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F1)) // background
      groundSolo = a;
  }
  ASSERT_TRUE(deckToggle && groundSolo);
  EXPECT_TRUE(deckToggle->isChecked());
  deckToggle->trigger();
  EXPECT_TRUE(view->hiddenClasses()[kDeckClass]);
  EXPECT_TRUE(near(pixelAt(5, 5, 1), ground)) << "the ground shows where the deck was";
  deckToggle->trigger();
  EXPECT_TRUE(near(pixelAt(5, 5, 1), deck));

  groundSolo->trigger();
  EXPECT_TRUE(view->hiddenClasses()[kDeckClass]);
  EXPECT_FALSE(view->hiddenClasses()[kGroundClass]);
  EXPECT_FALSE(deckToggle->isChecked());
  EXPECT_TRUE(near(pixelAt(5, 5, 1), ground));
  groundSolo->trigger(); // solo again: everything back
  EXPECT_TRUE(deckToggle->isChecked());
  std::bitset<256> hideDeck;
  hideDeck[kDeckClass] = true;
  view->setHiddenClasses(hideDeck); // from elsewhere: the check marks follow
  EXPECT_FALSE(deckToggle->isChecked());
  view->setHiddenClasses({});
  EXPECT_TRUE(view->hiddenClasses().none());
  EXPECT_TRUE(near(pixelAt(5, 5, 1), deck));
}

TEST_F(CloudViewTest, ErrorModeMarksWrongPredictionsOnScreen)
{
  std::uint8_t* predicted = scene->cloud->allocatePrediction();
  std::copy(scene->cloud->labels(), scene->cloud->labels() + scene->cloud->size(), predicted);
  // The model got deck tile (2, 7) wrong.
  for (std::uint32_t p : scene->index->pointsOf(1, 27))
    predicted[p] = 3;
  view->updateAllColors();
  ASSERT_TRUE(view->isColorModeAvailable(widgets::ColorMode::Error));
  view->setColorMode(widgets::ColorMode::Error);
  const QColor wrong = pixelAt(2.5, 7.5, 1), right = pixelAt(6.5, 3.5, 1);
  EXPECT_GT(wrong.red(), wrong.green() + 100) << "wrong is red";
  EXPECT_LT(std::abs(right.red() - right.green()), 20) << "right is grey";
  // Painting the label to what the model said clears the error at once.
  for (std::uint32_t p : scene->index->pointsOf(1, 27))
    scene->cloud->labels()[p] = 3;
  const PointSpan tile = scene->index->pointsOf(1, 27);
  view->updateColors(tile.first, tile.count);
  const QColor fixed = pixelAt(2.5, 7.5, 1);
  EXPECT_LT(std::abs(fixed.red() - fixed.green()), 20);
}

TEST_F(CloudViewTest, FlyToSuperpointFramesIt)
{
  const std::uint32_t tile = 83; // deck tile x in [8, 9), y in [3, 4)
  ASSERT_TRUE(view->flyToSuperpoint(1, tile));
  const ViewProjection vp = view->viewProjection();
  const WindowPoint centre = vp.project(8.5, 3.5, 1);
  EXPECT_NEAR(centre.x, vp.width() / 2.0, 3);
  EXPECT_NEAR(centre.y, vp.height() / 2.0, 3);
  const WindowPoint corner = vp.project(9, 4, 1);
  const double halfSize = std::abs(corner.x - centre.x);
  EXPECT_GT(halfSize, vp.width() * 0.1) << "the tile fills a good part of the view";
  EXPECT_LT(halfSize, vp.width() * 0.5) << "with some context around it";
  EXPECT_FALSE(view->flyToSuperpoint(1, 100000));
  EXPECT_FALSE(view->flyToSuperpoint(5, 0));
}

TEST_F(CloudViewTest, SuperpointColoursFollowTheBrushLevel)
{
  widgets::BrushTool brush(view.get());
  brush.setTarget(scene->history.get(), scene->index.get());
  ASSERT_TRUE(view->isColorModeAvailable(widgets::ColorMode::Superpoints));
  view->setColorMode(widgets::ColorMode::Superpoints);
  brush.setLevel(2);
  EXPECT_EQ(view->superpointLevel(), 2);
  const auto expected = widgets::PointColorizer::superpointColor(scene->index->superpointOf(0, 2));
  EXPECT_TRUE(near(pixelAt(0.5, 0.5, 1), expected));
  brush.setLevel(1);
  EXPECT_EQ(view->superpointLevel(), 1);
  const auto level1 = widgets::PointColorizer::superpointColor(scene->index->superpointOf(0, 1));
  EXPECT_TRUE(near(pixelAt(0.5, 0.5, 1), level1));
}

} // namespace
} // namespace trestle
