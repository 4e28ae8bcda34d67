// The annotation session in the real window: jobs on worker threads (responsiveness, strokes
// refused while they run, Cancel), the review panel against a full recount, projects (save
// errors that keep the previous file, newer formats refused, a changed cloud offering to
// relocate) and the exports read back.

#include "JobProgressWidget.h"
#include "ProjectController.h"
#include "ReviewPanel.h"
#include "ReviewStatistics.h"
#include "WindowFixture.h"
#include "core/cloud/ClassSchema.h"
#include "core/eval/ConfusionMatrix.h"
#include "core/io/CloudIO.h"
#include "core/io/LasIO.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/project/ProjectFile.h"
#include "widgets/BrushTool.h"
#include "widgets/ColorMode.h"

#include <QAction>
#include <QElapsedTimer>
#include <QFile>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <csignal>
#include <fstream>
#include <iostream>
#include <sqlite3.h>
#include <sys/resource.h>

namespace trestle
{
namespace
{
using testing::WindowFixture;

constexpr std::size_t kPoints = WindowFixture::kBridgePoints;

class AnnotationSessionTest : public WindowFixture
{
protected:
  /// Opens the synthetic bridge from a PLY file and gives it the cached partition.
  void openPartitioned(const QString& name = "bridge.ply")
  {
    ply_ = openPartitionedBridge(name);
    ASSERT_FALSE(ply_.isEmpty());
  }

  void installPrediction() { installFakePrediction(); }

  QString ply_;
};

TEST_F(AnnotationSessionTest, PartitionJobKeepsTheWindowResponsiveAndRefusesStrokes)
{
  // TRESTLE_STALL_POINTS=N measures on a bigger cloud (the figure in the report); 60 k by default.
  const std::size_t points = qEnvironmentVariableIsSet("TRESTLE_STALL_POINTS")
                               ? qEnvironmentVariable("TRESTLE_STALL_POINTS").toULongLong()
                               : 60'000;
  const QString file = writeSyntheticPly("bridge.ply", points);
  ASSERT_TRUE(openAndWait(file));
  // A heartbeat every 5 ms: the longest gap between two beats while the worker runs is the
  // longest event-loop stall the job causes. Installing the result (one redraw of the view,
  // software GL here) is timed apart.
  QElapsedTimer clock;
  qint64 last = -1;
  qint64 longest = 0;
  int beats = 0;
  QTimer heartbeat;
  heartbeat.setInterval(5);
  QObject::connect(&heartbeat,
                   &QTimer::timeout,
                   [&]
                   {
                     const qint64 now = clock.elapsed();
                     if (!window_->jobs()->isWorking())
                       return;
                     if (last >= 0)
                       longest = std::max(longest, now - last);
                     last = now;
                     ++beats;
                   });
  qint64 installMs = -1;
  QObject::connect(
    document(), &gui::AnnotationDocument::aboutToReplace, [&] { installMs = clock.elapsed(); });
  QObject::connect(
    window_->jobs(), &gui::JobRunner::succeeded, [&] { installMs = clock.elapsed() - installMs; });
  clock.start();
  heartbeat.start();
  ASSERT_TRUE(window_->runPartition());
  EXPECT_TRUE(window_->jobProgress()->isVisible()) << "the job shows in the status bar";
  EXPECT_TRUE(document()->isLocked());

  // A stroke while the job runs is refused with a message, not lost silently or applied.
  QString refusal;
  QObject::connect(document(),
                   &gui::AnnotationDocument::editRefused,
                   [&](const QString& reason) { refusal = reason; });
  EXPECT_EQ(document()->paint({ 1, 2, 3 }, 1, 0), nullptr);
  EXPECT_TRUE(refusal.contains("Partition")) << refusal.toStdString();
  // The same through the brush, as a click on the view would.
  widgets::BrushTool* brush = window_->brushTool();
  brush->setEnabled(true);
  QString brushRefusal;
  QObject::connect(brush,
                   &widgets::BrushTool::strokeRefused,
                   [&](const QString& reason) { brushRefusal = reason; });
  EXPECT_FALSE(brush->paintAt(QPointF(320, 200)));
  EXPECT_TRUE(brushRefusal.contains("Partition")) << brushRefusal.toStdString();
  EXPECT_EQ(document()->history()->edits().size(), 0u) << "nothing half-applied";
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("Not painted"));

  ASSERT_TRUE(waitForJob());
  heartbeat.stop();
  std::cout << "[ figure ] " << points << " points: longest event-loop stall while the partition "
            << "worker ran: " << longest << " ms over " << beats << " beats, " << clock.elapsed()
            << " ms in all; installing "
            << "the partition (view and brush retargeted, one redraw): " << installMs << " ms\n";
  RecordProperty("max_stall_ms", static_cast<int>(longest));
  EXPECT_LT(longest, 100) << "the GUI thread must never block for 100 ms during a job";
  EXPECT_GT(beats, 10);
  ASSERT_TRUE(document()->hasPartition());
  EXPECT_GE(document()->index()->levelCount(), 1);
  EXPECT_FALSE(document()->isLocked());
  // The superpoint colour mode of the View menu is there once the partition is.
  bool superpointModeEnabled = false;
  for (QAction* action : window_->findChildren<QAction*>())
    if (action->objectName().startsWith("actionColour") &&
        action->data().toInt() == static_cast<int>(widgets::ColorMode::Superpoints))
      superpointModeEnabled = action->isEnabled();
  EXPECT_TRUE(superpointModeEnabled) << "View > Colour by > Superpoints after a partition";
  // Strokes work again.
  EXPECT_NE(document()->paintSuperpoints(1, { 0 }, 3), nullptr);
}

TEST_F(AnnotationSessionTest, CancelStopsThePartitionAndKeepsNothing)
{
  const QString file = writeSyntheticPly("bridge.ply", 300'000);
  ASSERT_TRUE(openAndWait(file));
  ASSERT_TRUE(window_->runPartition());
  QTest::qWait(300);
  QToolButton* cancel = window_->jobProgress()->cancelButton();
  ASSERT_TRUE(cancel->isVisible());
  QTest::mouseClick(cancel, Qt::LeftButton);
  EXPECT_FALSE(waitForJob()) << "a cancelled job does not succeed";
  EXPECT_FALSE(window_->jobs()->isRunning());
  EXPECT_FALSE(document()->hasPartition());
  EXPECT_FALSE(document()->isLocked());
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("cancelled"))
    << window_->statusBar()->currentMessage().toStdString();
}

TEST_F(AnnotationSessionTest, ReviewPanelFollowsEveryEditAndMatchesAFullRecount)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  installPrediction();
  const gui::ReviewStatistics& live = window_->reviewPanel()->statistics();
  ASSERT_TRUE(live.hasPrediction());
  const auto iouBefore = live.iou(2);
  ASSERT_TRUE(iouBefore.has_value());
  EXPECT_LT(*iouBefore, 1.0) << "the fake prediction has errors";

  // Paint a few superpoints at level 1 and 2, undo one, redo it, paint raw points.
  const PointCloud& cloud = *document()->cloud();
  ASSERT_NE(document()->paintSuperpoints(1, { 0, 5, 10 }, 2), nullptr);
  const std::uint32_t firstOfSecond = *document()->index()->pointsOf(2, 1).begin();
  const auto other = static_cast<std::uint8_t>((cloud.labels()[firstOfSecond] + 1) % 4);
  ASSERT_NE(document()->paintSuperpoints(2, { 1 }, other), nullptr);
  ASSERT_NE(document()->undo(), nullptr);
  ASSERT_NE(document()->redo(), nullptr);
  ASSERT_NE(document()->paint({ 3, 4, 5, 6, 7 }, 255, 0), nullptr);

  gui::ReviewStatistics recount(document()->schema());
  recount.reset(cloud.labels(), cloud.prediction(), document()->baseLabels().data(), cloud.size());
  for (std::size_t t = 0; t <= live.classCount(); ++t)
  {
    for (std::size_t p = 0; p <= live.classCount(); ++p)
      EXPECT_EQ(live.count(t, p), recount.count(t, p)) << "cell " << t << "," << p;
    EXPECT_EQ(live.changed(t), recount.changed(t)) << "changed of row " << t;
  }
  EXPECT_GT(live.changedTotal(), 0u);
  // And the same figures as core/eval computes from the arrays.
  ConfusionMatrix reference(document()->schema());
  reference.add(cloud.labels(), cloud.prediction(), cloud.size());
  const ConfusionMatrix fromPanel = live.toConfusionMatrix();
  for (std::size_t t = 0; t < reference.classCount(); ++t)
    for (std::size_t p = 0; p < reference.classCount(); ++p)
      EXPECT_EQ(fromPanel.count(t, p), reference.count(t, p));
  EXPECT_EQ(fromPanel.evaluatedPoints(), reference.evaluatedPoints());

  // The table shows it after the coalesced refresh.
  QTest::qWait(20);
  QTableWidget* table = window_->reviewPanel()->matrixTable();
  EXPECT_EQ(table->item(2, 2)->text(),
            QLocale().toString(static_cast<qulonglong>(live.count(2, 2))));

  // N: least confident first (superpoint 0 was painted, so reviewed: the next one is 1).
  QTest::keyClick(window_.get(), Qt::Key_N);
  EXPECT_TRUE(window_->reviewPanel()->queue().isReviewed(1));
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("Superpoint 1"))
    << window_->statusBar()->currentMessage().toStdString();
  EXPECT_EQ(window_->reviewPanel()->nextUncertain(), std::optional<std::uint32_t>(2));
}

TEST_F(AnnotationSessionTest, SaveIntoAFolderThatCannotExistKeepsTheProjectAndSaysSo)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  const QString project = dir_.filePath("session.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  ASSERT_NE(document()->paintSuperpoints(1, { 3 }, 1), nullptr);
  // CI runs as root, for whom a read-only folder is writable: a path whose parent is a regular
  // file fails for every user.
  QFile blocker(dir_.filePath("not-a-folder"));
  ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
  blocker.close();
  EXPECT_FALSE(window_->saveProjectAs(dir_.filePath("not-a-folder/copy.trestle")));
  QMessageBox* box = dialog("saveErrorDialog");
  ASSERT_TRUE(box);
  EXPECT_TRUE(box->informativeText().contains("unchanged")) << box->informativeText().toStdString();
  EXPECT_TRUE(box->informativeText().contains("session.trestle"));
  EXPECT_EQ(window_->projectController()->projectPath(), QFileInfo(project).absoluteFilePath());
  // The live project still journals.
  ASSERT_NE(document()->paintSuperpoints(1, { 4 }, 2), nullptr);
  const auto [edits, applied] = ProjectFile::open(project.toStdString()).loadHistory();
  EXPECT_EQ(edits.size(), 2u);
  EXPECT_EQ(applied, 2u);
}

TEST_F(AnnotationSessionTest, FullDiskDuringSaveLeavesTheEarlierFileIntact)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  const QString target = dir_.filePath("target.trestle");
  ASSERT_TRUE(window_->saveProjectAs(target));
  window_->projectController()->close();
  QFile original(target);
  ASSERT_TRUE(original.open(QIODevice::ReadOnly));
  const QByteArray before = original.readAll();
  original.close();
  ASSERT_GT(before.size(), 8192);
  // A file-size limit makes writes past it fail (EFBIG) as a full disk does (ENOSPC), and works
  // for root too. SIGXFSZ would kill the process: ignore it for the duration.
  ASSERT_NE(document()->paintSuperpoints(1, { 1, 2, 3 }, 3), nullptr);
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = static_cast<rlim_t>(before.size() / 4);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  const bool saved_ok = window_->saveProjectAs(target);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);
  EXPECT_FALSE(saved_ok);
  QMessageBox* box = dialog("saveErrorDialog");
  ASSERT_TRUE(box);
  EXPECT_TRUE(box->informativeText().contains("unchanged")) << box->informativeText().toStdString();
  ASSERT_TRUE(original.open(QIODevice::ReadOnly));
  EXPECT_EQ(original.readAll(), before) << "the earlier project is byte for byte as it was";
  EXPECT_EQ(QDir(dir_.path()).entryList({ "*.saving-*" }).size(), 0) << "no temporary left";
}

TEST_F(AnnotationSessionTest, AJournalWriteThatFailsSaysSoAndKeepsTheStroke)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  const QString project = dir_.filePath("journal.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  // Files may not grow past 1 KiB now: the next journal write fails as on a full disk.
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  auto* previousHandler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &limited), 0);
  const LabelEdit* edit = document()->paint(document()->index()->expand(2, { 0, 1 }), 3, 2);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, previousHandler);
  ASSERT_NE(edit, nullptr) << "the stroke is applied in memory";
  QMessageBox* box = dialog("journalErrorDialog");
  ASSERT_TRUE(box) << "the user hears that the project did not get the stroke";
  EXPECT_TRUE(box->text().contains("Save Project As")) << box->text().toStdString();
  EXPECT_EQ(document()->history()->appliedCount(), 1u);
}

TEST_F(AnnotationSessionTest, ProjectFromANewerTrestleIsRefusedClearly)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  const QString project = dir_.filePath("future.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  window_->projectController()->close();
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(project.toUtf8().constData(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "PRAGMA user_version=99", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  window_->openProject(project);
  QMessageBox* box = dialog("projectErrorDialog");
  ASSERT_TRUE(box);
  EXPECT_TRUE(box->informativeText().contains("newer Trestle"))
    << box->informativeText().toStdString();
  EXPECT_TRUE(box->informativeText().contains("99"));
  EXPECT_FALSE(window_->jobs()->isRunning()) << "nothing is loaded";
}

TEST_F(AnnotationSessionTest, ChangedCloudWarnsAndRelocationReopensTheLabels)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned("moved.ply"));
  const QString project = dir_.filePath("relocate.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  const LabelEdit* edit = document()->paintSuperpoints(1, { 7 }, 3);
  ASSERT_NE(edit, nullptr);
  const std::uint32_t painted = edit->points.front();
  // Keep a copy of the real cloud, then change the original on disk.
  const QString copy = dir_.filePath("copy-of-moved.ply");
  ASSERT_TRUE(QFile::copy(ply_, copy));
  writeCloud(testing::makeSyntheticBridge(kPoints, 99), ply_.toStdString());

  window_->openProject(project);
  ASSERT_TRUE(QTest::qWaitFor([&] { return dialog("cloudChangedDialog") != nullptr; }, 60000))
    << "a changed cloud is not opened silently";
  QMessageBox* box = dialog("cloudChangedDialog");
  EXPECT_TRUE(box->text().contains("changed on disk")) << box->text().toStdString();
  EXPECT_TRUE(box->findChild<QPushButton*>("relocateButton"));
  QTest::mouseClick(box->button(QMessageBox::Cancel), Qt::LeftButton);
  EXPECT_FALSE(window_->jobs()->isRunning());

  // Relocating (what the button's file dialog leads to) opens the copy with the labels.
  ASSERT_TRUE(openProjectAndWait(project, copy));
  ASSERT_TRUE(document()->hasCloud());
  EXPECT_EQ(document()->cloud()->labels()[painted], 3);
  EXPECT_TRUE(document()->hasPartition());
  EXPECT_EQ(QString::fromStdString(gui::ProjectController::peekCloud(project).path.string()),
            QFileInfo(copy).absoluteFilePath())
    << "the project now points at the relocated cloud";
}

TEST_F(AnnotationSessionTest, ProjectKeepsPartitionPredictionConfidenceAndUndoneEdits)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  installPrediction();
  ASSERT_NE(document()->paintSuperpoints(1, { 2 }, 3), nullptr);
  ASSERT_NE(document()->paintSuperpoints(1, { 9 }, 1), nullptr);
  ASSERT_NE(document()->undo(), nullptr); // on the redo stack, kept too
  const std::vector<std::uint8_t> labels(
    document()->cloud()->labels(), document()->cloud()->labels() + document()->cloud()->size());
  const std::vector<std::uint8_t> prediction(document()->cloud()->prediction(),
                                             document()->cloud()->prediction() +
                                               document()->cloud()->size());
  const std::vector<float> confidence = document()->superpointConfidence();
  const std::uint32_t superpoints = document()->index()->superpointCount(1);
  const QString project = dir_.filePath("full.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  EXPECT_FALSE(window_->isWindowModified());
  EXPECT_TRUE(window_->windowTitle().contains("full.trestle"));

  // A fresh window opens it as the user would, from the command line or File > Open.
  window_ = std::make_unique<gui::MainWindow>();
  window_->show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
  QApplication::setActiveWindow(window_.get());
  ASSERT_TRUE(openProjectAndWait(project, QString(), true))
    << "File > Open takes .trestle files too";
  const PointCloud& cloud = *document()->cloud();
  EXPECT_TRUE(std::equal(labels.begin(), labels.end(), cloud.labels()));
  ASSERT_TRUE(cloud.hasPrediction());
  EXPECT_TRUE(std::equal(prediction.begin(), prediction.end(), cloud.prediction()));
  EXPECT_EQ(document()->superpointConfidence(), confidence);
  ASSERT_TRUE(document()->hasPartition());
  EXPECT_EQ(document()->index()->superpointCount(1), superpoints);
  EXPECT_EQ(document()->history()->appliedCount(), 1u);
  ASSERT_TRUE(document()->history()->canRedo()) << "the undone edit can be redone";
  QTest::keyClick(window_.get(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
  EXPECT_EQ(document()->history()->appliedCount(), 2u);
  EXPECT_TRUE(window_->reviewPanel()->statistics().hasPrediction());
}

TEST_F(AnnotationSessionTest, CtrlSStoresAPredictionMadeAfterTheProjectWasSaved)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  const QString project = dir_.filePath("later.trestle");
  ASSERT_TRUE(window_->saveProjectAs(project));
  installPrediction();
  EXPECT_TRUE(window_->isWindowModified()) << "a new prediction is not on disk yet: [*]";
  QTest::keyClick(window_.get(), Qt::Key_S, Qt::ControlModifier);
  EXPECT_FALSE(window_->isWindowModified());
  const auto stored = ProjectFile::open(project.toStdString()).loadBlob("prediction");
  ASSERT_TRUE(stored.has_value());
  EXPECT_TRUE(std::equal(stored->begin(), stored->end(), document()->cloud()->prediction()));
}

TEST_F(AnnotationSessionTest, ExportsCarryTheCurrentLabels)
{
  ASSERT_NO_FATAL_FAILURE(openPartitioned());
  installPrediction();
  ASSERT_NE(document()->paintSuperpoints(1, { 0, 1, 2 }, 3), nullptr);
  const PointCloud& cloud = *document()->cloud();
  auto exportAndWait = [&](gui::ExportKind kind, const QString& name)
  {
    const QString file = dir_.filePath(name);
    EXPECT_TRUE(window_->exportTo(kind, file));
    EXPECT_TRUE(waitForJob()) << name.toStdString() << ": "
                              << (dialog("jobErrorDialog")
                                    ? dialog("jobErrorDialog")->informativeText().toStdString()
                                    : std::string("no error dialog"));
    if (QMessageBox* box = dialog("jobErrorDialog"))
      box->close();
    return file;
  };
  auto header = [](const QString& file)
  {
    std::ifstream in(file.toStdString(), std::ios::binary);
    std::string text, line;
    while (std::getline(in, line) && line != "end_header")
      text += line + "\n";
    return text;
  };

  const QString spt = exportAndWait(gui::ExportKind::SptPly, "spt.ply");
  const std::string sptHeader = header(spt);
  EXPECT_NE(sptHeader.find("format binary_little_endian"), std::string::npos);
  EXPECT_NE(sptHeader.find("property float intensity"), std::string::npos) << sptHeader;
  EXPECT_NE(sptHeader.find("property uchar class"), std::string::npos) << sptHeader;
  EXPECT_EQ(sptHeader.find("red"), std::string::npos) << "only x y z intensity class";
  const PointCloud back = readCloud(spt.toStdString());
  ASSERT_EQ(back.size(), cloud.size());
  ASSERT_TRUE(back.hasLabels());
  EXPECT_TRUE(std::equal(cloud.labels(), cloud.labels() + cloud.size(), back.labels()));

  const std::string ccHeader = header(exportAndWait(gui::ExportKind::CloudComparePly, "cc.ply"));
  EXPECT_NE(ccHeader.find("property float scalar_intensity"), std::string::npos) << ccHeader;
  EXPECT_NE(ccHeader.find("property uchar scalar_class"), std::string::npos) << ccHeader;

  const std::string lasFile = exportAndWait(gui::ExportKind::Las, "labels.las").toStdString();
  const PointCloud rawLas = readLas(lasFile);
  ASSERT_EQ(rawLas.size(), cloud.size());
  const ClassSchema& schema = document()->schema();
  // The classification field holds the schema's LAS codes, and readCloud maps them back to ids.
  const Column* codes = rawLas.findColumn("classification");
  ASSERT_NE(codes, nullptr);
  const PointCloud las = readCloud(lasFile);
  std::size_t matchingCodes = 0, matchingIds = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
  {
    matchingCodes += codes->get(i) == schema.lasCode(cloud.labels()[i]);
    matchingIds += las.labels()[i] == cloud.labels()[i];
  }
  EXPECT_EQ(matchingCodes, cloud.size());
  EXPECT_EQ(matchingIds, cloud.size());
  EXPECT_EQ(schema.lasCode(3), 65) << "parapet";

  std::ifstream list(exportAndWait(gui::ExportKind::LabelList, "labels.labels").toStdString());
  std::size_t lines = 0;
  bool same = true;
  for (int value; list >> value; ++lines)
    same = same && lines < cloud.size() && value == cloud.labels()[lines];
  EXPECT_EQ(lines, cloud.size());
  EXPECT_TRUE(same);

  for (const char* name : { "report.html", "report.json", "report.csv" })
  {
    QFile report(exportAndWait(gui::ExportKind::Report, name));
    ASSERT_TRUE(report.open(QIODevice::ReadOnly)) << name;
    const QByteArray text = report.readAll();
    EXPECT_TRUE(text.contains("superstructure")) << name;
  }
}

} // namespace
} // namespace trestle
