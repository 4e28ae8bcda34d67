#pragma once
// The fixture of the app-level GUI tests: a real MainWindow on the X display with a fixed-size
// view, helpers to load synthetic bridges through the window's own loading path, to wait for
// jobs, and to close the non-blocking dialogs a test left open.

#include "AnnotationDocument.h"
#include "JobRunner.h"
#include "MainWindow.h"
#include "SyntheticBridge.h"
#include "core/io/CloudIO.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/util/Progress.h"
#include "widgets/CloudView.h"

#include <QApplication>
#include <QMessageBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <gtest/gtest.h>
#include <memory>

namespace trestle::testing
{

class WindowFixture : public ::testing::Test
{
public:
  /// Points of the synthetic bridge the session tests open (seed 5).
  static constexpr std::size_t kBridgePoints = 40'000;

protected:
  static constexpr int kJobTimeoutMs = 240000;

  void SetUp() override
  {
    if (!qApp)
      GTEST_SKIP() << "no X display (run the GUI tests under xvfb-run)";
    ASSERT_TRUE(dir_.isValid());
    // Every test starts from default settings (point size, docks, brush radius ...).
    QSettings().clear();
    window_ = std::make_unique<gui::MainWindow>();
    window_->cloudView()->setFixedSize(640, 400);
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    QApplication::setActiveWindow(window_.get());
  }

  void TearDown() override
  {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w))
        box->close();
    window_.reset();
  }

  gui::AnnotationDocument* document() const { return window_->document(); }

  QString writeSyntheticPly(const QString& name, std::size_t points, std::uint64_t seed = 5)
  {
    const QString path = dir_.filePath(name);
    writeCloud(makeSyntheticBridge(points, seed), path.toStdString());
    return path;
  }

  bool openAndWait(const QString& file)
  {
    bool ended = false;
    auto connection =
      QObject::connect(window_.get(), &gui::MainWindow::loadFinished, [&] { ended = true; });
    window_->openFile(file);
    const bool inTime = QTest::qWaitFor([&] { return ended; }, kJobTimeoutMs);
    QObject::disconnect(connection);
    return inTime && window_->cloudView()->hasCloud() && window_->currentSource() == file;
  }

  /// Waits for the running job; true when it succeeded.
  bool waitForJob()
  {
    bool ended = false;
    bool succeeded = false;
    auto connection = QObject::connect(window_.get(),
                                       &gui::MainWindow::jobFinished,
                                       [&](const QString&, bool ok)
                                       {
                                         ended = true;
                                         succeeded = ok;
                                       });
    if (!window_->jobs()->isRunning())
    {
      QObject::disconnect(connection);
      return false;
    }
    const bool inTime = QTest::qWaitFor([&] { return ended; }, kJobTimeoutMs);
    QObject::disconnect(connection);
    return inTime && succeeded;
  }

  /// Opens a project (the cloud check, then the load, both in the background) and waits.
  /// `throughOpenFile`: as File > Open (or the command line) does it, by the file's suffix.
  bool openProjectAndWait(const QString& project,
                          const QString& cloudOverride = QString(),
                          bool throughOpenFile = false)
  {
    bool opened = false;
    auto connection =
      QObject::connect(window_.get(), &gui::MainWindow::projectOpened, [&] { opened = true; });
    if (throughOpenFile)
      window_->openFile(project);
    else
      window_->openProject(project, cloudOverride);
    const bool inTime = QTest::qWaitFor(
      [&]
      {
        return opened || (!window_->jobs()->isRunning() && !QApplication::activeModalWidget() &&
                          dialog("jobErrorDialog"));
      },
      kJobTimeoutMs);
    QObject::disconnect(connection);
    return inTime && opened;
  }

  /// One partition of the kBridgePoints synthetic bridge (seed 5) for the tests that need
  /// superpoints but do not test the partition job.
  static const Partition& cachedPartition()
  {
    static const Partition partition = []
    {
      PartitionParameters parameters;
      parameters.threads = 1;
      return computePartition(makeSyntheticBridge(kBridgePoints, 5), parameters);
    }();
    return partition;
  }

  /// Opens the synthetic bridge from a PLY file and gives it the cached partition; returns the
  /// file (empty on failure).
  QString openPartitionedBridge(const QString& name = "bridge.ply")
  {
    const QString ply = writeSyntheticPly(name, kBridgePoints);
    if (!openAndWait(ply))
      return QString();
    auto partition = std::make_shared<Partition>(cachedPartition());
    auto index = std::make_shared<SuperpointIndex>(*partition);
    document()->setPartition(partition, index);
    return ply;
  }

  /// A fake prediction: the true labels with every 5th level-1 superpoint shifted by one class,
  /// confidence rising with the superpoint id (so the least confident is superpoint 0).
  void installFakePrediction()
  {
    const auto& index = *document()->index();
    const std::uint32_t count = index.superpointCount(1);
    gui::PredictionData prediction;
    const std::size_t n = document()->cloud()->size();
    prediction.pointClass.resize(n);
    prediction.pointConfidence.resize(n);
    prediction.superpointConfidence.resize(count);
    for (std::uint32_t s = 0; s < count; ++s)
      prediction.superpointConfidence[s] = 0.3f + 0.6f * s / count;
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::uint32_t s = index.superpointOf(static_cast<std::uint32_t>(i), 1);
      const std::uint8_t label = document()->cloud()->labels()[i];
      prediction.pointClass[i] = s % 5 == 0 ? static_cast<std::uint8_t>((label + 1) % 4) : label;
      prediction.pointConfidence[i] = prediction.superpointConfidence[s];
    }
    document()->setPrediction(std::move(prediction));
  }

  QMessageBox* dialog(const char* objectName) const
  {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w);
          box && box->objectName() == objectName && box->isVisible())
        return box;
    return window_->findChild<QMessageBox*>(QString::fromLatin1(objectName));
  }

  QTemporaryDir dir_;
  std::unique_ptr<gui::MainWindow> window_;
};

} // namespace trestle::testing
