// The window an annotator works in, driven through the real MainWindow: the class palette
// (click paints, Shift+click hides, Ctrl+click solos, live counts) and the brush bar, clipping
// (hidden points neither drawn nor painted, nudges, kept with the project), the review panel
// (fits its dock, a cell click filters the view, the walk with N / Shift+N), the legend and the
// orientation gizmo (a click on an axis looks along it, the brush leaves it be), and
// screenshots of each against baselines at 1600x1000 and 1280x800.

#include "ImageCompare.h"
#include "ProjectController.h"
#include "RecentFiles.h"
#include "ReviewPanel.h"
#include "StartScreen.h"
#include "WindowFixture.h"
#include "core/cloud/ClassSchema.h"
#include "core/labels/ClipRegion.h"
#include "core/labels/LabelHistory.h"
#include "widgets/BrushTool.h"
#include "widgets/ClassPalette.h"
#include "widgets/ClipActions.h"
#include "widgets/ColorMode.h"
#include "widgets/ViewLegend.h"

#include <QAction>
#include <cmath>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QHeaderView>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QToolButton>

namespace trestle
{
namespace
{
using testing::WindowFixture;
using widgets::CloudView;
using widgets::ColorMode;

class AnnotatorWindowTest : public WindowFixture
{
protected:
  CloudView* view() const { return window_->cloudView(); }

  /// Pixels of the frame in exactly this colour (eye-dome lighting off: points keep their
  /// palette colour).
  static int pixelsOf(const QImage& image, const std::array<std::uint8_t, 3>& color)
  {
    const QRgb wanted = qRgb(color[0], color[1], color[2]);
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        n += (image.pixel(x, y) & 0xffffff) == (wanted & 0xffffff);
    return n;
  }

  /// Lets the window take `size` (the fixture fixes the view's size otherwise).
  void resizeWindow(const QSize& size)
  {
    view()->setMinimumSize(160, 120);
    view()->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
    window_->resize(size);
    QTest::qWait(100);
    QApplication::processEvents();
  }

  /// A mouse event delivered as the window system would (through the widget's handlers).
  static void send(QWidget* target, QEvent::Type type, const QPoint& at, Qt::MouseButton button,
                   Qt::MouseButtons held)
  {
    QMouseEvent event(type, at, target->mapToGlobal(at), button, held, Qt::NoModifier);
    QApplication::sendEvent(target, &event);
  }

  const LabelEdit* lastEdit() const
  {
    const LabelHistory* h = document()->history();
    return h && h->appliedCount() ? &h->edits()[h->appliedCount() - 1] : nullptr;
  }
};

TEST_F(AnnotatorWindowTest, PaletteClickPaintsShiftClickHidesCtrlClickSolos)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  widgets::ClassPalette* palette = window_->classPalette();
  widgets::BrushTool* brush = window_->brushTool();
  const PointCloud& cloud = *document()->cloud();
  const auto& classes = document()->schema().classes();
  ASSERT_GE(classes.size(), 4u);

  // Live counts: the labels of the cloud, class by class.
  std::array<std::uint64_t, 256> expected{};
  for (std::size_t i = 0; i < cloud.size(); ++i)
    ++expected[cloud.labels()[i]];
  for (const ClassInfo& c : classes)
  {
    EXPECT_EQ(palette->count(c.id), expected[c.id]) << c.name;
    ASSERT_NE(palette->button(c.id), nullptr);
    EXPECT_TRUE(palette->button(c.id)->text().contains(QLocale().toString(qulonglong(expected[c.id]))))
      << palette->button(c.id)->text().toStdString();
  }
  ASSERT_NE(palette->button(kUnlabelled), nullptr);

  // Click: paint with that class, the brush on.
  const std::uint8_t parapet = classes[3].id;
  QTest::mouseClick(palette->button(parapet), Qt::LeftButton);
  EXPECT_EQ(brush->status().classId, parapet);
  EXPECT_TRUE(brush->isEnabled());
  EXPECT_TRUE(palette->button(parapet)->isChecked());
  brush->setLevel(0);
  brush->setRadius(60);
  ASSERT_TRUE(brush->paintAt(QPointF(320, 200)));
  const LabelEdit* edit = lastEdit();
  ASSERT_NE(edit, nullptr);
  for (std::uint32_t p : edit->points)
    EXPECT_EQ(cloud.labels()[p], parapet);
  std::uint64_t moved = 0;
  for (std::size_t k = 0; k < edit->points.size(); ++k)
    moved += edit->previous[k] != parapet;
  EXPECT_EQ(palette->count(parapet), expected[parapet] + moved) << "the count follows the stroke";
  brush->undo();
  EXPECT_EQ(palette->count(parapet), expected[parapet]) << "and the undo";

  // The key still does it: 2 is the schema's second class.
  QTest::keyClick(window_.get(), Qt::Key_2);
  EXPECT_EQ(brush->status().classId, classes[1].id);
  EXPECT_TRUE(palette->button(classes[1].id)->isChecked());

  // Shift+click hides; the hidden class is never painted.
  const std::uint8_t background = classes[0].id;
  QTest::mouseClick(palette->button(background), Qt::LeftButton, Qt::ShiftModifier);
  EXPECT_TRUE(view()->hiddenClasses()[background]);
  EXPECT_EQ(brush->status().classId, classes[1].id) << "Shift+click does not change the class";
  brush->setSeeThrough(true);
  brush->setRadius(400);
  if (brush->paintAt(QPointF(320, 200)))
  {
    for (std::size_t k = 0; k < lastEdit()->points.size(); ++k)
      EXPECT_NE(lastEdit()->previous[k], background);
  }
  QTest::mouseClick(palette->button(background), Qt::LeftButton, Qt::ShiftModifier);
  EXPECT_FALSE(view()->hiddenClasses()[background]);

  // Ctrl+click solos; again shows every class.
  const std::uint8_t substructure = classes[1].id;
  QTest::mouseClick(palette->button(substructure), Qt::LeftButton, Qt::ControlModifier);
  const std::bitset<256> hidden = view()->hiddenClasses();
  EXPECT_FALSE(hidden[substructure]);
  for (const ClassInfo& c : classes)
  {
    if (c.id != substructure)
    {
      EXPECT_TRUE(hidden[c.id]) << c.name;
    }
  }
  QTest::mouseClick(palette->button(substructure), Qt::LeftButton, Qt::ControlModifier);
  EXPECT_TRUE(view()->hiddenClasses().none());
}

TEST_F(AnnotatorWindowTest, BrushBarShowsLevelModeAndRadiusInStepWithTheKeys)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  widgets::BrushBar* bar = window_->brushBar();
  widgets::BrushTool* brush = window_->brushTool();
  QTest::keyClick(window_.get(), Qt::Key_0, Qt::AltModifier);
  EXPECT_EQ(brush->status().level, 0);
  EXPECT_TRUE(brush->levelActions()[0]->isChecked());
  // The level buttons are the brush's own actions, shown in the bar.
  auto* level2 = qobject_cast<QToolButton*>(bar->widgetForAction(brush->levelActions()[2]));
  ASSERT_NE(level2, nullptr);
  EXPECT_TRUE(level2->isVisible());
  QTest::mouseClick(level2, Qt::LeftButton);
  EXPECT_EQ(brush->status().level, 2);

  // Radius: the spin box sets it, the keys move the spin box.
  bar->radiusBox()->setValue(50);
  EXPECT_DOUBLE_EQ(brush->status().radius, 50);
  QTest::keyClick(window_.get(), Qt::Key_BracketRight);
  EXPECT_GT(bar->radiusBox()->value(), 50);
  EXPECT_EQ(bar->radiusBox()->value(), static_cast<int>(std::lround(brush->status().radius)));

  // Mode: circle / lasso / see-through buttons and the repaint-only choice.
  QTest::keyClick(window_.get(), Qt::Key_L);
  EXPECT_TRUE(brush->status().lasso);
  EXPECT_FALSE(bar->circleAction()->isChecked());
  bar->circleAction()->trigger();
  EXPECT_FALSE(brush->status().lasso);
  QTest::keyClick(window_.get(), Qt::Key_T);
  EXPECT_TRUE(brush->status().seeThrough);
  EXPECT_TRUE(brush->seeThroughAction()->isChecked());
  QTest::keyClick(window_.get(), Qt::Key_2, Qt::ControlModifier | Qt::AltModifier);
  ASSERT_TRUE(brush->status().onlyFrom.has_value());
  EXPECT_EQ(bar->filterBox()->currentIndex(), 2) << "any, then the classes in order";
  bar->filterBox()->setCurrentIndex(0);
  Q_EMIT bar->filterBox()->activated(0);
  EXPECT_FALSE(brush->status().onlyFrom.has_value());
}

TEST_F(AnnotatorWindowTest, ClipHidesPointsFromViewAndBrushNudgesAndIsSavedWithTheProject)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  view()->setEyeDomeLighting(false);
  view()->setColorMode(ColorMode::Class);
  view()->setStandardView(widgets::StandardView::Top);
  const auto deckColor = view()->classColor(document()->schema().classes()[2].id);
  const int deckBefore = pixelsOf(view()->renderImage(), deckColor);
  EXPECT_GT(deckBefore, 2000) << "from above the deck covers the middle";

  // Shift+C: the slab over the lower half of the height; the deck (5-6 m of 0-7 m) goes.
  QTest::keyClick(window_.get(), Qt::Key_C, Qt::ShiftModifier);
  const ClipRegion slab = view()->clipRegion();
  ASSERT_EQ(slab.shape, ClipRegion::Shape::Slab);
  EXPECT_TRUE(window_->clipActions()->slabAction()->isChecked());
  EXPECT_EQ(pixelsOf(view()->renderImage(), deckColor), 0) << "clipped points are not drawn";

  // The brush paints only what the clip keeps, however deep it looks.
  widgets::BrushTool* brush = window_->brushTool();
  brush->setEnabled(true);
  brush->setLevel(1);
  brush->setClass(document()->schema().classes()[3].id);
  brush->setSeeThrough(true);
  brush->setRadius(150);
  const float* xyz = document()->cloud()->xyz();
  ASSERT_TRUE(brush->paintAt(QPointF(320, 200)));
  for (std::uint32_t p : lastEdit()->points)
    ASSERT_TRUE(slab.contains(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]))
      << "point " << p << " at z " << xyz[3 * p + 2] << " is outside the clip";
  brush->undo();

  // Nudges: Alt+PgUp raises the upper plane by 2 % of the height, Alt+Shift+PgUp the lower one.
  const auto b = view()->localBounds();
  QTest::keyClick(window_.get(), Qt::Key_PageUp, Qt::AltModifier);
  EXPECT_NEAR(view()->clipRegion().slabMax, slab.slabMax + 0.02 * (b[5] - b[4]), 1e-9);
  QTest::keyClick(window_.get(), Qt::Key_PageUp, Qt::AltModifier | Qt::ShiftModifier);
  EXPECT_NEAR(view()->clipRegion().slabMin, slab.slabMin + 0.02 * (b[5] - b[4]), 1e-9);
  // Alt+C inverts: now the deck is what is kept.
  QTest::keyClick(window_.get(), Qt::Key_C, Qt::AltModifier);
  EXPECT_TRUE(view()->clipRegion().invert);
  EXPECT_GT(pixelsOf(view()->renderImage(), deckColor), deckBefore / 2);
  // Ctrl+Alt+C: the outside drawn dimmed, still not painted.
  QTest::keyClick(window_.get(), Qt::Key_C, Qt::ControlModifier | Qt::AltModifier);
  EXPECT_TRUE(view()->clipRegion().dimOutside);
  EXPECT_TRUE(window_->clipActions()->dimAction()->isChecked());

  // C: the box instead of the slab; kept with the project and restored when it opens.
  QTest::keyClick(window_.get(), Qt::Key_C);
  const ClipRegion box = view()->clipRegion();
  ASSERT_EQ(box.shape, ClipRegion::Shape::Box);
  EXPECT_TRUE(box.invert) << "invert and dim carry over";
  QTest::keyClick(window_.get(), Qt::Key_Right, Qt::AltModifier);
  const ClipRegion moved = view()->clipRegion();
  EXPECT_NEAR(moved.boxMin[0], box.boxMin[0] + 0.02 * (b[1] - b[0]), 1e-9);
  const QString project = dir_.filePath("clipped.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  QTest::keyClick(window_.get(), Qt::Key_PageDown, Qt::AltModifier); // on disk at once
  const ClipRegion saved = view()->clipRegion();
  view()->setClipRegion(ClipRegion());
  view()->setClipRegion(saved);
  window_->openFile(writeSyntheticPly("other.ply", 5000, 9));
  ASSERT_TRUE(
    QTest::qWaitFor([&] { return window_->currentSource().endsWith("other.ply"); }, 60000));
  EXPECT_FALSE(view()->clipRegion().active()) << "another cloud starts unclipped";
  ASSERT_TRUE(openProjectAndWait(project));
  const ClipRegion restored = view()->clipRegion();
  ASSERT_EQ(restored.shape, ClipRegion::Shape::Box);
  EXPECT_TRUE(restored.invert);
  EXPECT_TRUE(restored.dimOutside);
  for (int a = 0; a < 3; ++a)
  {
    EXPECT_NEAR(restored.boxMin[a], saved.boxMin[a], 1e-6);
    EXPECT_NEAR(restored.boxMax[a], saved.boxMax[a], 1e-6);
  }
}

TEST_F(AnnotatorWindowTest, ClipHandlesDragTheBoxFacesAndTheSlabPlanesWithoutPainting)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  view()->setStandardView(widgets::StandardView::Front); // z up the screen, x across
  widgets::BrushTool* brush = window_->brushTool();
  brush->setEnabled(true);
  QWidget* surface = view()->renderWidget();
  const std::size_t editsBefore = document()->history()->appliedCount();
  int changes = 0;
  QObject::connect(view(), &CloudView::clipRegionChanged, [&] { ++changes; });
  auto drag = [&](int handle, const QPoint& by)
  {
    view()->renderImage();
    const QPoint from = view()->clipHandlePosition(handle);
    EXPECT_TRUE(surface->rect().contains(from)) << "handle " << handle;
    EXPECT_TRUE(view()->takesPress(from)) << "handle " << handle << " is the handles', not the brush's";
    send(surface, QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton);
    send(surface, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    for (int step = 1; step <= 4; ++step)
      send(surface, QEvent::MouseMove, from + by * step / 4, Qt::NoButton, Qt::LeftButton);
    send(surface, QEvent::MouseButtonRelease, from + by, Qt::LeftButton, Qt::NoButton);
    QTest::qWait(20);
  };

  // C: the box. Dragging its +z face up raises its top and nothing else.
  QTest::keyClick(window_.get(), Qt::Key_C);
  const ClipRegion box = view()->clipRegion();
  ASSERT_EQ(box.shape, ClipRegion::Shape::Box);
  EXPECT_FALSE(view()->takesPress(surface->rect().topLeft() + QPoint(5, 5)))
    << "away from the handles the brush paints";
  drag(5, QPoint(0, -30));
  const ClipRegion raised = view()->clipRegion();
  EXPECT_GT(raised.boxMax[2], box.boxMax[2] + 0.1);
  EXPECT_NEAR(raised.boxMin[2], box.boxMin[2], 1e-6);
  for (int a = 0; a < 2; ++a)
  {
    EXPECT_NEAR(raised.boxMin[a], box.boxMin[a], 1e-6);
    EXPECT_NEAR(raised.boxMax[a], box.boxMax[a], 1e-6);
  }
  // The middle handle moves the whole box (from an oblique view: seen along an axis, the
  // middle handle hides behind two face handles).
  view()->setStandardView(widgets::StandardView::Iso);
  drag(6, QPoint(40, 0));
  const ClipRegion moved = view()->clipRegion();
  EXPECT_GT(std::abs(moved.boxMin[0] - raised.boxMin[0]) + std::abs(moved.boxMin[1] - raised.boxMin[1]), 0.1);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(moved.boxMax[a] - moved.boxMin[a], raised.boxMax[a] - raised.boxMin[a], 1e-6)
      << "moved, not resized";
  EXPECT_GE(changes, 2);

  // Shift+C: the slab. Its upper plane's handle, dragged down, lowers that plane only; the
  // handles stay across the whole cloud.
  view()->setStandardView(widgets::StandardView::Front);
  QTest::keyClick(window_.get(), Qt::Key_C, Qt::ShiftModifier);
  const ClipRegion slab = view()->clipRegion();
  ASSERT_EQ(slab.shape, ClipRegion::Shape::Slab);
  const int gap = view()->clipHandlePosition(0).y() - view()->clipHandlePosition(1).y();
  ASSERT_GT(gap, 10) << "the planes apart on screen";
  drag(1, QPoint(0, gap / 2));
  const ClipRegion lowered = view()->clipRegion();
  EXPECT_NEAR(lowered.slabMax, (slab.slabMin + slab.slabMax) / 2, 0.1 * (slab.slabMax - slab.slabMin))
    << "the plane followed the mouse half way down";
  EXPECT_GT(lowered.slabMax, lowered.slabMin);
  EXPECT_NEAR(lowered.slabMin, slab.slabMin, 1e-6);
  EXPECT_EQ(lowered.normal, slab.normal);
  EXPECT_EQ(document()->history()->appliedCount(), editsBefore) << "a handle drag paints nothing";
  QTest::keyClick(window_.get(), Qt::Key_C, Qt::ShiftModifier);
  EXPECT_EQ(view()->clipHandlePosition(6), QPoint(-1, -1)) << "no clip, no handles";
}

TEST_F(AnnotatorWindowTest, ReviewMatrixFitsItsDockAndACellClickFiltersTheView)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  installFakePrediction();
  gui::ReviewPanel* review = window_->reviewPanel();
  QTableWidget* matrix = review->matrixTable();
  for (const QSize size : { QSize(1600, 1000), QSize(1280, 800) })
  {
    QSettings().clear();
    resizeWindow(size);
    ASSERT_TRUE(review->isVisible());
    const int last = matrix->columnCount() - 1;
    const int right = matrix->horizontalHeader()->sectionViewportPosition(last) +
                      matrix->horizontalHeader()->sectionSize(last);
    EXPECT_LE(right, matrix->viewport()->width()) << size.width() << "x" << size.height();
    const QPoint inDock = matrix->viewport()->mapTo(review, QPoint(right - 1, 0));
    EXPECT_LT(inDock.x(), review->width()) << "the last column is inside the dock";
    EXPECT_GE(matrix->viewport()->mapTo(review, QPoint(0, 0)).x(), 0);
    const int bottom = matrix->verticalHeader()->sectionViewportPosition(matrix->rowCount() - 1) +
                       matrix->verticalHeader()->sectionSize(matrix->rowCount() - 1);
    EXPECT_LE(bottom, matrix->viewport()->height()) << "and the last row";
    // Every cell text fits its column.
    for (int r = 0; r < matrix->rowCount(); ++r)
      for (int c = 0; c <= last; ++c)
      {
        QTableWidgetItem* item = matrix->item(r, c);
        ASSERT_NE(item, nullptr);
        EXPECT_LE(matrix->fontMetrics().horizontalAdvance(item->text()), matrix->columnWidth(c))
          << "cell " << r << "," << c;
      }
  }

  // Heat: a mistake cell is coloured, an empty one not; row % sums to 100 per row.
  const auto& stats = review->statistics();
  QTableWidgetItem* mistake = matrix->item(2, 3);
  ASSERT_NE(mistake, nullptr);
  ASSERT_GT(stats.count(2, 3), 0u) << "the fake prediction shifts superstructure to parapet";
  EXPECT_NE(mistake->background().color(), QColor(Qt::white));
  EXPECT_EQ(mistake->background().style(), Qt::SolidPattern);
  review->setRowPercent(true);
  double sum = 0;
  for (int c = 0; c < matrix->columnCount(); ++c)
    sum += QLocale().toDouble(matrix->item(2, c)->text());
  EXPECT_NEAR(sum, 100.0, 0.3);
  review->setRowPercent(false);
  ASSERT_EQ(review->classBars()->rows().size(), matrix->rowCount());
  EXPECT_NEAR(*review->classBars()->rows()[2].iou, *stats.iou(2), 1e-12);

  // A cell click shows only its points: labelled superstructure, predicted parapet.
  const auto& classes = document()->schema().classes();
  // (The refresh made new items.)
  const QPoint mistakeAt = matrix->visualItemRect(matrix->item(2, 3)).center();
  QTest::mouseClick(matrix->viewport(), Qt::LeftButton, {}, mistakeAt);
  const auto cell = view()->cellFilter();
  ASSERT_TRUE(cell.has_value());
  EXPECT_EQ(cell->truth, classes[2].id);
  EXPECT_EQ(cell->predicted, classes[3].id);
  view()->setEyeDomeLighting(false);
  view()->setColorMode(ColorMode::Prediction);
  const QImage shown = view()->renderImage();
  EXPECT_GT(pixelsOf(shown, view()->classColor(classes[3].id)), 0);
  EXPECT_EQ(pixelsOf(shown, view()->classColor(classes[2].id)), 0)
    << "points predicted superstructure are not drawn";
  // The brush paints only the shown points.
  widgets::BrushTool* brush = window_->brushTool();
  brush->setEnabled(true);
  brush->setLevel(0);
  brush->setClass(classes[0].id);
  brush->setSeeThrough(true);
  brush->setRadius(400);
  const PointCloud& cloud = *document()->cloud();
  if (brush->paintAt(QPointF(320, 200)))
  {
    const LabelEdit* edit = lastEdit();
    for (std::size_t k = 0; k < edit->points.size(); ++k)
    {
      EXPECT_EQ(edit->previous[k], classes[2].id);
      EXPECT_EQ(cloud.prediction()[edit->points[k]], classes[3].id);
    }
    brush->undo();
  }
  // The same cell again, or "Show all points": every point.
  QTest::mouseClick(matrix->viewport(), Qt::LeftButton, {}, mistakeAt);
  EXPECT_FALSE(view()->cellFilter().has_value());
  QTest::mouseClick(matrix->viewport(), Qt::LeftButton, {}, mistakeAt);
  ASSERT_TRUE(view()->cellFilter().has_value());
  auto* showAll = review->findChild<QPushButton*>("showAllCellsButton");
  ASSERT_NE(showAll, nullptr);
  EXPECT_TRUE(showAll->isEnabled());
  QTest::mouseClick(showAll, Qt::LeftButton);
  EXPECT_FALSE(view()->cellFilter().has_value());
}

TEST_F(AnnotatorWindowTest, UncertainWalkGoesForwardWithNAndBackWithShiftNInContext)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  installFakePrediction();
  gui::ReviewPanel* review = window_->reviewPanel();
  QTest::qWait(20);
  ASSERT_GT(review->uncertainList()->count(), 3);
  EXPECT_TRUE(review->uncertainList()->item(0)->text().contains("Superpoint 0"))
    << "least confident first";
  for (int k = 0; k < 3; ++k)
    QTest::keyClick(window_.get(), Qt::Key_N);
  ASSERT_EQ(review->walked(), (std::vector<std::uint32_t>{ 0, 1, 2 }));
  EXPECT_EQ(review->walkPosition(), 2);
  QTest::keyClick(window_.get(), Qt::Key_N, Qt::ShiftModifier);
  EXPECT_EQ(review->walkPosition(), 1);
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("Superpoint 1"))
    << window_->statusBar()->currentMessage().toStdString();
  // Framed in context: the superpoint in view with much of the cloud around it.
  const auto span = document()->index()->pointsOf(1, 1);
  const ViewProjection projection = view()->viewProjection();
  const float* xyz = document()->cloud()->xyz();
  auto inWindow = [&](std::uint32_t p)
  {
    const WindowPoint w = projection.project(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]);
    return w.drawn && w.x >= 0 && w.y >= 0 && w.x < projection.width() && w.y < projection.height();
  };
  std::size_t superpointIn = 0, cloudIn = 0;
  for (std::size_t k = 0; k < span.size(); ++k)
    superpointIn += inWindow(span.first[k]);
  for (std::uint32_t p = 0; p < document()->cloud()->size(); ++p)
    cloudIn += inWindow(p);
  EXPECT_EQ(superpointIn, span.size());
  EXPECT_GT(cloudIn, 5 * span.size());
  QTest::keyClick(window_.get(), Qt::Key_N);
  EXPECT_EQ(review->walkPosition(), 2);
  EXPECT_EQ(review->walked().size(), 3u) << "forward along the walk before taking a new one";
  QTest::keyClick(window_.get(), Qt::Key_N);
  EXPECT_EQ(review->walked().size(), 4u);
}

TEST_F(AnnotatorWindowTest, LegendFollowsTheColourModeAndTheAxesMarkerToggles)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  auto* legend = qobject_cast<widgets::ViewLegend*>(view()->legendWidget());
  ASSERT_NE(legend, nullptr);
  view()->setColorMode(ColorMode::Class);
  EXPECT_TRUE(legend->isVisible());
  EXPECT_EQ(legend->title(), "Class");
  const QStringList entries = legend->entryTexts();
  ASSERT_EQ(entries.size(), 5) << entries.join('|').toStdString();
  EXPECT_TRUE(entries[2].contains("superstructure")) << entries.join('|').toStdString();
  QTest::mouseClick(window_->classPalette()->button(document()->schema().classes()[0].id),
                    Qt::LeftButton,
                    Qt::ShiftModifier);
  EXPECT_TRUE(legend->entryTexts()[0].endsWith("(hidden)"));
  view()->setColorMode(ColorMode::Elevation);
  EXPECT_EQ(legend->title(), "Elevation");
  EXPECT_TRUE(legend->entryTexts().last().endsWith(" m")) << legend->entryTexts().join('|').toStdString();
  view()->setColorMode(ColorMode::Rgb);
  EXPECT_FALSE(legend->isVisible()) << "true colours need no key";
  view()->setColorMode(ColorMode::Class);
  QTest::keyClick(window_.get(), Qt::Key_F9);
  EXPECT_FALSE(legend->isVisible());
  EXPECT_TRUE(view()->isOrientationMarkerVisible());
  QTest::keyClick(window_.get(), Qt::Key_F9, Qt::ShiftModifier);
  EXPECT_FALSE(view()->isOrientationMarkerVisible());
}

TEST_F(AnnotatorWindowTest, GizmoClickLooksAlongThatAxisFramesTheCloudAndPaintsNothing)
{
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  view()->setOrientationMarkerVisible(true);
  widgets::BrushTool* brush = window_->brushTool();
  brush->setEnabled(true);
  view()->renderImage();
  QWidget* surface = view()->renderWidget();
  const QRect gizmo = view()->orientationMarkerRect();
  ASSERT_FALSE(gizmo.isEmpty());
  EXPECT_TRUE(surface->rect().contains(gizmo)) << "inside the view";
  const std::size_t editsBefore = document()->history()->appliedCount();

  auto click = [&](int axis, bool positive)
  {
    const QPoint at = view()->orientationHandlePosition(axis, positive);
    EXPECT_TRUE(gizmo.contains(at)) << "handle " << axis << " at " << at.x() << "," << at.y();
    send(surface, QEvent::MouseMove, at, Qt::NoButton, Qt::NoButton);
    send(surface, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
    send(surface, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
    QTest::qWait(20);
  };
  auto alongAxis = [&](int axis)
  {
    const std::array<double, 3> d = view()->viewDirection();
    return std::abs(std::abs(d[axis]) - 1.0) < 1e-9;
  };
  // Framed: every point of the cloud inside the window.
  auto wholeCloudInView = [&]
  {
    const ViewProjection projection = view()->viewProjection();
    const float* xyz = document()->cloud()->xyz();
    for (std::uint32_t p = 0; p < document()->cloud()->size(); ++p)
    {
      const WindowPoint w = projection.project(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]);
      if (!(w.x >= 0 && w.y >= 0 && w.x < projection.width() && w.y < projection.height()))
        return false;
    }
    return true;
  };

  view()->setStandardView(widgets::StandardView::Iso);
  ASSERT_FALSE(alongAxis(2));
  click(2, true);
  EXPECT_TRUE(alongAxis(2)) << "looking down the z axis";
  EXPECT_TRUE(wholeCloudInView());
  click(0, true);
  EXPECT_TRUE(alongAxis(0)) << "looking along the x axis";
  EXPECT_TRUE(wholeCloudInView());
  click(1, false);
  EXPECT_TRUE(alongAxis(1)) << "looking along the y axis";
  EXPECT_EQ(document()->history()->appliedCount(), editsBefore)
    << "a click on the gizmo is not a brush stroke";

  // Away from the gizmo the same press paints.
  const QPoint centre = surface->rect().center();
  send(surface, QEvent::MouseMove, centre, Qt::NoButton, Qt::NoButton);
  send(surface, QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  send(surface, QEvent::MouseButtonRelease, centre, Qt::LeftButton, Qt::NoButton);
  QTest::qWait(20);
  EXPECT_EQ(document()->history()->appliedCount(), editsBefore + 1);

  view()->setOrientationMarkerVisible(false);
  EXPECT_TRUE(view()->orientationMarkerRect().isEmpty());
}

TEST_F(AnnotatorWindowTest, StartScreenListsRecentFilesWithPicturesAndOpensTheDemo)
{
  gui::StartScreen* start = window_->startScreen();
  ASSERT_NE(start, nullptr);
  EXPECT_TRUE(start->isVisible()) << "no file open";
  EXPECT_EQ(start->geometry(), view()->rect()) << "it covers the view";
  const QString first = writeSyntheticPly("first.ply", 3000);
  ASSERT_TRUE(openAndWait(first));
  EXPECT_FALSE(start->isVisible());
  const QString second = writeSyntheticPly("second.ply", 3000, 7);
  ASSERT_TRUE(openAndWait(second));
  EXPECT_TRUE(QFileInfo::exists(gui::RecentFiles::thumbnailPath(first)))
    << "the view of the file left behind was kept";

  // A new window (the next start of the app) lists both, most recent first, with the picture.
  window_.reset();
  window_ = std::make_unique<gui::MainWindow>();
  window_->cloudView()->setFixedSize(640, 400);
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  QApplication::setActiveWindow(window_.get());
  start = window_->startScreen();
  ASSERT_TRUE(start->isVisible());
  QDir().mkpath(QStringLiteral(TRESTLE_BINARY_DIR "/tests/gui/images"));
  window_->grab().save(QStringLiteral(TRESTLE_BINARY_DIR "/tests/gui/images/start-screen.png"));
  QListWidget* recent = start->recentList();
  ASSERT_EQ(recent->count(), 2);
  EXPECT_EQ(recent->item(0)->text(), "second.ply");
  EXPECT_EQ(recent->item(1)->text(), "first.ply");
  EXPECT_FALSE(recent->item(1)->icon().isNull());
  QTest::mouseClick(recent->viewport(), Qt::LeftButton, {},
                    recent->visualItemRect(recent->item(1)).center());
  ASSERT_TRUE(QTest::qWaitFor([&] { return window_->currentSource() == first; }, kJobTimeoutMs));
  window_->cloudView()->clearCloud();

  // The demo bridge, from the source tree's resources here.
  const QString demo = gui::StartScreen::demoFile();
  ASSERT_FALSE(demo.isEmpty());
  window_.reset();
  window_ = std::make_unique<gui::MainWindow>();
  window_->cloudView()->setFixedSize(640, 400);
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  start = window_->startScreen();
  ASSERT_TRUE(start->demoButton()->isEnabled());
  bool loaded = false;
  QObject::connect(window_.get(), &gui::MainWindow::loadFinished, [&] { loaded = true; });
  QTest::mouseClick(start->demoButton(), Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return loaded; }, kJobTimeoutMs));
  EXPECT_EQ(window_->currentSource(), demo);
  EXPECT_TRUE(window_->cloudView()->hasCloud());
  EXPECT_FALSE(start->isVisible());
}

class AnnotatorScreenshots : public AnnotatorWindowTest,
                             public ::testing::WithParamInterface<QSize>
{
};

TEST_P(AnnotatorScreenshots, PaletteLegendClipBoxAndReviewPanelMatchTheirBaselines)
{
  const QSize size = GetParam();
  const QString suffix = QStringLiteral("-%1x%2").arg(size.width()).arg(size.height());
  QDir().mkpath(QStringLiteral(TRESTLE_SOURCE_DIR "/tests/data/gui/window"));
  resizeWindow(size);
  ASSERT_FALSE(openPartitionedBridge().isEmpty());
  installFakePrediction();
  view()->setColorMode(ColorMode::Class);
  view()->setStandardView(widgets::StandardView::Iso);
  QTest::qWait(50);
  // The whole window, for a person to look at (not compared: menus and title follow the
  // desktop's fonts).
  QDir().mkpath(QStringLiteral(TRESTLE_BINARY_DIR "/tests/gui/images"));
  window_->grab().save(QStringLiteral(TRESTLE_BINARY_DIR "/tests/gui/images/window") + suffix +
                       ".png");
  EXPECT_TRUE(testing::matchesBaseline(window_->classPalette()->grab().toImage(),
                                       "window/palette" + suffix));
  EXPECT_TRUE(testing::matchesBaseline(view()->grab().toImage(), "window/legend" + suffix));
  QTest::keyClick(window_.get(), Qt::Key_C);
  QTest::qWait(50);
  EXPECT_TRUE(testing::matchesBaseline(view()->grab().toImage(), "window/clip-box" + suffix));
  QTest::qWait(20);
  EXPECT_TRUE(testing::matchesBaseline(window_->reviewPanel()->grab().toImage(),
                                       "window/review" + suffix));
}

INSTANTIATE_TEST_SUITE_P(WindowSizes,
                         AnnotatorScreenshots,
                         ::testing::Values(QSize(1600, 1000), QSize(1280, 800)),
                         [](const ::testing::TestParamInfo<QSize>& param)
                         {
                           return std::to_string(param.param.width()) + "x" +
                                  std::to_string(param.param.height());
                         });

} // namespace
} // namespace trestle
