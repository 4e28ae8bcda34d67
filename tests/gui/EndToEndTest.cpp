// The whole session in the real window with synthesized input, as a user runs it: load ->
// partition (F5) -> predict (F6, when a model file exists) -> brush stroke with the mouse ->
// undo (Ctrl+Z) -> stroke again -> save the project -> a second `trestle` process journals
// strokes into it and is killed with SIGKILL -> reopen -> every stroke it reported is there ->
// export. Screenshots of the view after loading and after the stroke are compared with
// baselines in tests/data/gui.

#include "AnnotationJobs.h"
#include "ImageCompare.h"
#include "ProjectController.h"
#include "WindowFixture.h"
#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "core/model/SuperpointTransformer.h"
#include "core/project/ProjectFile.h"
#include "widgets/BrushTool.h"

#include <QMouseEvent>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <algorithm>
#include <iostream>
#include <map>

namespace trestle
{
namespace
{
using testing::WindowFixture;

class EndToEndTest : public WindowFixture
{
protected:
  /// A left-button drag across the render widget, as the mouse sends it.
  void drag(const QPoint& from, const QPoint& to)
  {
    QWidget* target = window_->cloudView()->renderWidget();
    auto send = [&](QEvent::Type type, QPoint at, Qt::MouseButton button, Qt::MouseButtons held)
    {
      QMouseEvent event(type, at, target->mapToGlobal(at), button, held, Qt::NoModifier);
      QApplication::sendEvent(target, &event);
    };
    send(QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton);
    send(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    for (int step = 1; step <= 8; ++step)
      send(QEvent::MouseMove, from + (to - from) * step / 8, Qt::NoButton, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  }

  QImage view() { return window_->cloudView()->renderImage(); }
};

TEST_F(EndToEndTest, LoadPartitionPredictBrushUndoSaveKillReopenExport)
{
  // Cut pursuit depends on the thread count: one thread gives the same superpoints everywhere.
  QSettings().setValue("jobs/partitionThreads", 1);
  const QString model = dir_.filePath("e2e.tmodel");
  SuperpointTransformer(ClassSchema::bridge4(), {}, 5).save(model.toStdString());
  const QByteArray savedModel = qgetenv("TRESTLE_MODEL");
  const bool hadModel = qEnvironmentVariableIsSet("TRESTLE_MODEL");
  qputenv("TRESTLE_MODEL", model.toLocal8Bit());
  struct RestoreModel
  {
    QByteArray value;
    bool had;
    ~RestoreModel()
    {
      had ? (void)qputenv("TRESTLE_MODEL", value) : (void)qunsetenv("TRESTLE_MODEL");
    }
  } restoreModel{ savedModel, hadModel };
  const QString ply = writeSyntheticPly("e2e-bridge.ply", 40'000);
  ASSERT_TRUE(openAndWait(ply));
  QTest::keyClick(window_.get(), Qt::Key_4, Qt::ControlModifier); // colour by class
  const QImage loaded = view();
  EXPECT_TRUE(testing::matchesBaseline(loaded, "e2e-loaded"));

  // Partition with its key.
  QTest::keyClick(window_.get(), Qt::Key_F5);
  ASSERT_TRUE(window_->jobs()->isRunning()) << "F5 starts the partition";
  ASSERT_TRUE(waitForJob());
  ASSERT_TRUE(document()->hasPartition());

  // Predict with its key. The model is a fresh one from a fixed seed, not the shipped one: this
  // test is about the session, and a shipped model's own partition recipe would move the
  // superpoints under the stroke below (ModelJobsTest covers the shipped model).
  QTest::keyClick(window_.get(), Qt::Key_F6);
  ASSERT_TRUE(waitForJob()) << "predict";
  EXPECT_TRUE(document()->hasPrediction());
  QTest::keyClick(window_.get(), Qt::Key_5, Qt::ControlModifier); // colour by prediction
  view().save(TRESTLE_BINARY_DIR "/tests/gui/images/e2e-prediction.png");
  QTest::keyClick(window_.get(), Qt::Key_4, Qt::ControlModifier);

  // Brush: B on, class 4 (parapet), level 1, one drag across the middle of the deck.
  widgets::BrushTool* brush = window_->brushTool();
  QTest::keyClick(window_.get(), Qt::Key_B);
  ASSERT_TRUE(brush->isEnabled());
  QTest::keyClick(window_.get(), Qt::Key_4);
  QTest::keyClick(window_.get(), Qt::Key_1, Qt::AltModifier);
  EXPECT_EQ(brush->status().classId, 3);
  EXPECT_EQ(brush->status().level, 1);
  QSignalSpy strokes(brush, &widgets::BrushTool::strokeCommitted);
  view();
  drag(QPoint(250, 190), QPoint(390, 200));
  ASSERT_EQ(strokes.count(), 1) << "the drag is one stroke";
  const auto stroke = strokes.front().front().value<LabelEdit>();
  ASSERT_FALSE(stroke.points.empty());
  EXPECT_EQ(document()->cloud()->labels()[stroke.points.front()], 3);
  const QImage painted = view();
  EXPECT_GT(testing::compareImages(painted, loaded).fractionDiffering, 0.002) << "the stroke shows";
  EXPECT_TRUE(testing::matchesBaseline(painted, "e2e-stroke"));

  // Undo with the keyboard: the view is as before the stroke.
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier);
  EXPECT_EQ(document()->history()->appliedCount(), 0u);
  EXPECT_EQ(document()->cloud()->labels()[stroke.points.front()], stroke.previous.front());
  EXPECT_LT(testing::compareImages(view(), loaded).fractionDiffering, 0.002)
    << "undo restores the picture";

  // Stroke again (a redo would do too), then save.
  drag(QPoint(250, 190), QPoint(390, 200));
  ASSERT_EQ(strokes.count(), 2);
  const QString project = dir_.filePath("e2e.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  window_->projectController()->close();

  // A second trestle journals strokes into the project; kill -9 it mid-run.
  QProcess child;
  QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
  environment.insert("XDG_CONFIG_HOME", dir_.filePath("child-config"));
  child.setProcessEnvironment(environment);
  child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
  child.start(TRESTLE_BINARY_DIR "/bin/trestle",
              { "--test-strokes", "200", "--test-stroke-interval", "15", project });
  ASSERT_TRUE(child.waitForStarted(10000));
  std::map<std::uint64_t, std::size_t> committed; // id -> points
  std::vector<double> journalMs;
  QByteArray pending;
  QElapsedTimer clock;
  clock.start();
  while (committed.size() < 25 && clock.elapsed() < 120000 && child.state() == QProcess::Running)
  {
    child.waitForReadyRead(200);
    pending += child.readAllStandardOutput();
    int newline;
    while ((newline = pending.indexOf('\n')) >= 0)
    {
      const QList<QByteArray> words = pending.left(newline).split(' ');
      pending.remove(0, newline + 1);
      if (words.size() == 4 && words[0] == "committed")
      {
        committed[words[1].toULongLong()] = words[2].toULongLong();
        journalMs.push_back(words[3].toDouble());
      }
    }
  }
  ASSERT_GE(committed.size(), 25u) << "the child journals strokes";
  child.kill(); // SIGKILL: no chance to flush or close anything
  ASSERT_TRUE(child.waitForFinished(10000));
  EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);
  std::sort(journalMs.begin(), journalMs.end());
  std::cout << "[ figure ] journal write per stroke: median " << journalMs[journalMs.size() / 2]
            << " ms, max " << journalMs.back() << " ms over " << journalMs.size() << " strokes\n";
  EXPECT_LT(journalMs.back(), 1000.0) << "every stroke is on disk within a second";

  // Reopen in this window: every stroke the child reported, and ours, are there.
  ASSERT_TRUE(openProjectAndWait(project));
  const LabelHistory& history = *document()->history();
  std::map<std::uint64_t, std::size_t> reopened;
  for (std::size_t i = 0; i < history.appliedCount(); ++i)
    reopened[history.edits()[i].id] = history.edits()[i].points.size();
  for (const auto& [id, points] : committed)
  {
    ASSERT_TRUE(reopened.count(id)) << "stroke " << id << " was reported committed but is lost";
    EXPECT_EQ(reopened[id], points) << "stroke " << id;
  }
  EXPECT_GE(reopened.size(), committed.size() + 1) << "plus the stroke made before saving";
  EXPECT_TRUE(document()->hasPartition()) << "the partition comes back with the project";
  // How many strokes land before the kill varies from run to run, so this one is for people to
  // look at, not a baseline.
  view().save(TRESTLE_BINARY_DIR "/tests/gui/images/e2e-reopened.png");

  // Export what was reopened.
  const QString exported = dir_.filePath("e2e-labelled.ply");
  ASSERT_TRUE(window_->exportTo(gui::ExportKind::SptPly, exported));
  ASSERT_TRUE(waitForJob());
  const PointCloud back = readCloud(exported.toStdString());
  ASSERT_EQ(back.size(), document()->cloud()->size());
  EXPECT_TRUE(
    std::equal(back.labels(), back.labels() + back.size(), document()->cloud()->labels()));
}

} // namespace
} // namespace trestle
