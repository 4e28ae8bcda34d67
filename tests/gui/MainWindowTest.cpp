// The real main window under X (Xvfb in CI): loading through the worker thread, the error
// dialog, Cancel, drag and drop, keyboard shortcuts, the point budget during a mouse drag, and
// screenshots against baselines.

#include "ImageCompare.h"
#include "SyntheticBridge.h"

#include "MainWindow.h"
#include "RecentFiles.h"
#include "core/io/CloudIO.h"
#include "core/util/Progress.h"
#include "widgets/CloudView.h"

#include <QApplication>
#include <QDir>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QUrl>

#include <gtest/gtest.h>

#include <fstream>

namespace trestle
{
namespace
{
using gui::MainWindow;
using widgets::CloudView;
using widgets::ColorMode;

constexpr int kLoadTimeoutMs = 60000;

class MainWindowTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    if (!qApp)
      GTEST_SKIP() << "no X display (run the GUI tests under xvfb-run)";
    ASSERT_TRUE(dir_.isValid());
    QSettings().clear(); // defaults, whatever an earlier test set
    window_ = std::make_unique<MainWindow>();
    // A fixed view size, so screenshots compare pixel for pixel whatever the fonts and menus.
    window_->cloudView()->setFixedSize(640, 400);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    // Xvfb has no window manager to activate the window, and shortcuts need an active window.
    QApplication::setActiveWindow(window_.get());
    ASSERT_EQ(QApplication::activeWindow(), window_.get());
  }

  void TearDown() override
  {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w))
        box->close();
    window_.reset();
  }

  /// Loads through the same worker-thread path File > Open uses; waits for the outcome.
  bool showSynthetic(std::size_t points, std::uint64_t seed = 3)
  {
    window_->openJob(QStringLiteral("synthetic-bridge"), [points, seed](Progress* progress) {
      reportProgress(progress, 0.5);
      return testing::makeSyntheticBridge(points, seed);
    });
    return waitForLoad();
  }

  bool openAndWait(const QString& file)
  {
    window_->openFile(file);
    return waitForLoad();
  }

  bool waitForLoad()
  {
    return QTest::qWaitFor([&] { return !window_->loader()->isRunning(); }, kLoadTimeoutMs) &&
      (QTest::qWait(50), true);
  }

  QString writeSyntheticPly(const QString& name, std::size_t points)
  {
    const QString path = dir_.filePath(name);
    writeCloud(testing::makeSyntheticBridge(points, 5), path.toStdString());
    return path;
  }

  /// Drags `file` over the window and drops it, as a file manager does.
  void dropOnWindow(const QString& file)
  {
    QMimeData mime;
    mime.setUrls({ QUrl::fromLocalFile(file) });
    const QPoint at(100, 100);
    QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &enter);
    EXPECT_TRUE(enter.isAccepted());
    QDropEvent drop(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(window_.get(), &drop);
  }

  QMessageBox* errorDialog() const
  {
    return window_->findChild<QMessageBox*>(QStringLiteral("loadErrorDialog"));
  }

  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(MainWindowTest, InMemoryCloudLooksLikeBaseline)
{
  ASSERT_TRUE(showSynthetic(400'000));
  CloudView* view = window_->cloudView();
  ASSERT_TRUE(view->hasCloud());
  EXPECT_EQ(view->cloud()->size(), 400'000u);
  EXPECT_EQ(view->colorMode(), ColorMode::Class) << "a labelled cloud opens coloured by class";
  EXPECT_TRUE(view->eyeDomeLighting());
  const QImage image = view->renderImage();
  EXPECT_EQ(view->lastDrawnPointCount(), 400'000u) << "a resting view draws the whole cloud";
  EXPECT_TRUE(testing::matchesBaseline(image, "bridge-class-iso"));
}

TEST_F(MainWindowTest, PlyFileOpensWithCountInStatusBarAndInRecentFiles)
{
  const QString file = writeSyntheticPly("bridge.ply", 150'000);
  ASSERT_TRUE(openAndWait(file));
  ASSERT_FALSE(errorDialog()) << errorDialog()->informativeText().toStdString();
  ASSERT_TRUE(window_->cloudView()->hasCloud());
  EXPECT_EQ(window_->cloudView()->cloud()->size(), 150'000u);
  EXPECT_EQ(window_->currentSource(), file);
  EXPECT_TRUE(window_->windowTitle().contains("bridge.ply"));
  bool countShown = false;
  for (QLabel* label : window_->statusBar()->findChildren<QLabel*>())
    countShown = countShown || label->text().contains(QLocale().toString(150'000));
  EXPECT_TRUE(countShown) << "the status bar shows the point count";
  EXPECT_EQ(window_->recentFiles()->files().value(0), QFileInfo(file).absoluteFilePath());

  // Elevation from the top, chosen with the keyboard as a user would.
  QTest::keyClick(window_.get(), Qt::Key_3, Qt::ControlModifier);
  EXPECT_EQ(window_->cloudView()->colorMode(), ColorMode::Elevation);
  QTest::keyClick(window_.get(), Qt::Key_T, Qt::ShiftModifier);
  EXPECT_TRUE(testing::matchesBaseline(window_->cloudView()->renderImage(), "bridge-elevation-top"));

  // The whole window (menus, status bar, view) for people to look at; not compared, as fonts vary.
  QTest::keyClick(window_.get(), Qt::Key_I, Qt::ShiftModifier);
  QTest::keyClick(window_.get(), Qt::Key_4, Qt::ControlModifier);
  window_->cloudView()->setMinimumSize(0, 0);
  window_->cloudView()->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
  window_->resize(1000, 680);
  window_->statusBar()->clearMessage();
  QTest::qWait(200);
  window_->cloudView()->renderImage();
  QDir().mkpath(TRESTLE_BINARY_DIR "/tests/gui/images");
  EXPECT_TRUE(window_->grab().save(TRESTLE_BINARY_DIR "/tests/gui/images/main-window.png"));
}

TEST_F(MainWindowTest, ColourShortcutsSwitchOnlyToAvailableModes)
{
  ASSERT_TRUE(showSynthetic(50'000));
  CloudView* view = window_->cloudView();
  const QImage byClass = view->renderImage();
  QTest::keyClick(window_.get(), Qt::Key_1, Qt::ControlModifier);
  EXPECT_EQ(view->colorMode(), ColorMode::Rgb);
  const QImage byRgb = view->renderImage();
  EXPECT_GT(testing::compareImages(byRgb, byClass).fractionDiffering, 0.02)
    << "switching colour mode changes what is drawn";
  QTest::keyClick(window_.get(), Qt::Key_2, Qt::ControlModifier);
  EXPECT_EQ(view->colorMode(), ColorMode::Intensity);
  // The synthetic cloud has no prediction: Ctrl+5 must not switch to it.
  QTest::keyClick(window_.get(), Qt::Key_5, Qt::ControlModifier);
  EXPECT_EQ(view->colorMode(), ColorMode::Intensity);
  QTest::keyClick(window_.get(), Qt::Key_4, Qt::ControlModifier);
  EXPECT_EQ(view->colorMode(), ColorMode::Class);
}

TEST_F(MainWindowTest, StandardViewKeysPointTheCamera)
{
  ASSERT_TRUE(showSynthetic(20'000));
  auto near = [](std::array<double, 3> d, double x, double y, double z) {
    return std::abs(d[0] - x) < 1e-6 && std::abs(d[1] - y) < 1e-6 && std::abs(d[2] - z) < 1e-6;
  };
  // Shift+letter: the plain letters belong to the brush (T see-through, L lasso).
  QTest::keyClick(window_.get(), Qt::Key_T, Qt::ShiftModifier);
  EXPECT_TRUE(near(window_->cloudView()->viewDirection(), 0, 0, -1));
  QTest::keyClick(window_.get(), Qt::Key_F, Qt::ShiftModifier);
  EXPECT_TRUE(near(window_->cloudView()->viewDirection(), 0, 1, 0));
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ShiftModifier);
  EXPECT_TRUE(near(window_->cloudView()->viewDirection(), -1, 0, 0));
  QTest::keyClick(window_.get(), Qt::Key_E);
  EXPECT_FALSE(window_->cloudView()->eyeDomeLighting()) << "E toggles eye-dome lighting";
}

TEST_F(MainWindowTest, MouseDragDrawsTheBudgetThenTheWholeCloudAtRest)
{
  CloudView* view = window_->cloudView();
  view->setPointBudget(40'000);
  ASSERT_TRUE(showSynthetic(300'000));
  const auto before = view->viewDirection();
  QWidget* target = view->renderWidget();
  const QPoint start(320, 200);
  auto send = [&](QEvent::Type type, QPoint at, Qt::MouseButtons buttons) {
    QMouseEvent event(type, at, target->mapToGlobal(at), Qt::LeftButton, buttons, Qt::NoModifier);
    QApplication::sendEvent(target, &event);
  };
  send(QEvent::MouseButtonPress, start, Qt::LeftButton);
  for (int step = 1; step <= 5; ++step)
  {
    const std::uint64_t frames = view->frameCount();
    send(QEvent::MouseMove, start + QPoint(12 * step, 4 * step), Qt::LeftButton);
    EXPECT_EQ(view->frameCount(), frames + 1) << "one mouse move draws one frame";
  }
  EXPECT_TRUE(view->isDrawingBudget());
  EXPECT_EQ(view->lastDrawnPointCount(), 40'000u) << "a moving camera draws only the budget";
  send(QEvent::MouseButtonRelease, start + QPoint(60, 20), Qt::NoButton);
  const auto after = view->viewDirection();
  EXPECT_GT(std::abs(after[0] - before[0]) + std::abs(after[1] - before[1]) +
      std::abs(after[2] - before[2]),
    0.05)
    << "the drag rotated the camera";
  EXPECT_TRUE(QTest::qWaitFor([&] { return !view->isDrawingBudget(); }, 5000));
  EXPECT_EQ(view->lastDrawnPointCount(), 300'000u) << "at rest the whole cloud is drawn";
}

TEST_F(MainWindowTest, BadFileShowsErrorDialogNamingItAndNoCloud)
{
  // A header that promises 1000 vertices followed by only 10 bytes.
  const QString file = dir_.filePath("truncated.ply");
  {
    std::ofstream out(file.toStdString(), std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n0123456789";
  }
  window_->openFile(file);
  ASSERT_TRUE(QTest::qWaitFor([&] { return errorDialog() && errorDialog()->isVisible(); },
    kLoadTimeoutMs));
  QMessageBox* box = errorDialog();
  EXPECT_TRUE(box->text().contains("truncated.ply")) << box->text().toStdString();
  EXPECT_TRUE(box->informativeText().contains("truncated.ply"))
    << "the message is the reader's, naming the file: " << box->informativeText().toStdString();
  EXPECT_FALSE(window_->cloudView()->hasCloud()) << "no partial cloud is shown";
  EXPECT_TRUE(window_->currentSource().isEmpty());
  EXPECT_TRUE(window_->recentFiles()->files().isEmpty()) << "a failed file is not remembered";
  QTest::mouseClick(box->button(QMessageBox::Ok), Qt::LeftButton);
  EXPECT_TRUE(QTest::qWaitFor([&] { return errorDialog() == nullptr; }, 2000));
}

TEST_F(MainWindowTest, FailedLoadKeepsTheCloudAlreadyShown)
{
  ASSERT_TRUE(showSynthetic(10'000));
  const QString missing = dir_.filePath("does-not-exist.las");
  ASSERT_TRUE(openAndWait(missing));
  ASSERT_TRUE(errorDialog());
  EXPECT_TRUE(errorDialog()->informativeText().contains("does-not-exist.las"));
  ASSERT_TRUE(window_->cloudView()->hasCloud());
  EXPECT_EQ(window_->cloudView()->cloud()->size(), 10'000u);
  EXPECT_EQ(window_->currentSource(), QStringLiteral("synthetic-bridge"));
}

TEST_F(MainWindowTest, CancelInTheProgressDialogStopsTheLoadAndShowsNothing)
{
  window_->openJob(QStringLiteral("slow-source"), [](Progress* progress) {
    for (int i = 0; i < 3000; ++i) // 30 s unless cancelled
    {
      reportProgress(progress, i / 3000.0);
      QThread::msleep(10);
    }
    return testing::makeSyntheticBridge(1000);
  });
  QProgressDialog* dialog = nullptr;
  ASSERT_TRUE(QTest::qWaitFor([&] {
    dialog = window_->findChild<QProgressDialog*>(QStringLiteral("loadProgressDialog"));
    return dialog && dialog->isVisible() && dialog->value() > 0;
  }, 10000)) << "the progress dialog shows while a load runs";
  QPushButton* cancel = dialog->findChild<QPushButton*>();
  ASSERT_TRUE(cancel);
  QTest::mouseClick(cancel, Qt::LeftButton);
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window_->loader()->isRunning(); }, 5000))
    << "the worker stops at its next progress report";
  QTest::qWait(50);
  EXPECT_FALSE(window_->cloudView()->hasCloud());
  EXPECT_FALSE(errorDialog()) << "cancelling is not an error";
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("cancelled"));
}

TEST_F(MainWindowTest, DroppingAFileOpensIt)
{
  const QString file = writeSyntheticPly("dropped.ply", 5'000);
  dropOnWindow(file);
  ASSERT_TRUE(waitForLoad());
  ASSERT_TRUE(window_->cloudView()->hasCloud());
  EXPECT_EQ(window_->cloudView()->cloud()->size(), 5'000u);
  EXPECT_EQ(window_->currentSource(), file);
}

TEST_F(MainWindowTest, DroppingALazOpensIt)
{
  const QString file = dir_.filePath("dropped.laz");
  const PointCloud original = testing::makeSyntheticBridge(120'000, 5);
  writeCloud(original, file.toStdString());
  dropOnWindow(file);
  ASSERT_TRUE(waitForLoad());
  ASSERT_FALSE(errorDialog()) << errorDialog()->informativeText().toStdString();
  ASSERT_TRUE(window_->cloudView()->hasCloud());
  const auto& shown = *window_->cloudView()->cloud();
  ASSERT_EQ(shown.size(), original.size());
  EXPECT_EQ(window_->currentSource(), file);
  ASSERT_TRUE(shown.hasLabels());
  EXPECT_TRUE(std::equal(shown.labels(), shown.labels() + shown.size(), original.labels()))
    << "the classes come back from the LAZ";
}

TEST_F(MainWindowTest, HelpListsTheKeyboardShortcutsOfTheMenus)
{
  QTest::keyClick(window_.get(), Qt::Key_F1);
  QDialog* dialog = nullptr;
  ASSERT_TRUE(QTest::qWaitFor([&] {
    dialog = window_->findChild<QDialog*>(QStringLiteral("keyboardShortcutsDialog"));
    return dialog && dialog->isVisible();
  }, 2000));
  auto* table = dialog->findChild<QTableWidget*>();
  ASSERT_TRUE(table);
  QStringList rows;
  for (int r = 0; r < table->rowCount(); ++r)
    rows << table->item(r, 0)->text() + " = " + table->item(r, 1)->text();
  const QString all = rows.join('\n');
  EXPECT_TRUE(all.contains("Ctrl+O = File > Open...")) << all.toStdString();
  EXPECT_TRUE(all.contains("Ctrl+4 = View > Colour by > Class")) << all.toStdString();
  EXPECT_TRUE(all.contains("Shift+T = View > Top")) << all.toStdString();
  EXPECT_TRUE(all.contains("Ctrl+Z = Edit > Undo stroke")) << all.toStdString();
  EXPECT_TRUE(all.contains("Ctrl+Shift+Z or Ctrl+Y = Edit > Redo stroke")) << all.toStdString();
  EXPECT_TRUE(all.contains("F5 = Jobs > Partition")) << all.toStdString();
  EXPECT_TRUE(all.contains("N = Review > Next most uncertain")) << all.toStdString();
  EXPECT_TRUE(all.contains("Ctrl+S = File > Save Project")) << all.toStdString();
  dialog->close();
}

} // namespace
} // namespace trestle
