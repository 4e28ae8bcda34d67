// MainWindow, the session half: jobs, projects, export, review navigation and the brush wiring.
// Assembly only: the logic is in AnnotationJobs, ProjectController, ExportActions, ReviewPanel.

#include "AnnotationDocument.h"
#include "AnnotationJobs.h"
#include "MainWindow.h"
#include "ProjectController.h"
#include "RecentFiles.h"
#include "ReviewPanel.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"
#include "core/project/ProjectFile.h"
#include "widgets/BrushTool.h"
#include "widgets/CloudView.h"
#include "translations/ClassNameTranslation.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

namespace trestle::gui
{

void MainWindow::createBrush()
{
  brush_ = new widgets::BrushTool(view_, this);
  brush_->setSchema(document_->schema());
  brush_->setRadius(QSettings().value("brush/radius", 30.0).toDouble());
  connect(brush_, &widgets::BrushTool::stateChanged, this, &MainWindow::updateBrushStatus);
  connect(brush_,
          &widgets::BrushTool::strokeRefused,
          this,
          [this](const QString& reason)
          { statusBar()->showMessage(tr("Not painted: %1").arg(reason), 5000); });
}

void MainWindow::retargetBrush()
{
  // The brush and the view's superpoint modes need the document's cloud to be the one shown.
  if (!document_->hasCloud() || view_->cloud() != document_->cloud())
  {
    brush_->setTarget(nullptr, nullptr);
    if (shownPartition_)
    {
      view_->setPartition(nullptr, nullptr);
      updateColorActions();
    }
    shownPartition_.reset();
    shownIndex_.reset();
    return;
  }
  if (shownPartition_ != document_->partition())
  {
    // A first partition: superpoints are what the brush is for (it fell back to raw points).
    const bool first = !shownPartition_ && document_->partition();
    // Redraws the frame (software GL: the one slow step of installing a partition).
    view_->setPartition(document_->partition().get(), document_->index().get());
    shownPartition_ = document_->partition();
    shownIndex_ = document_->index();
    brush_->setTarget(document_->history(), document_->index().get());
    if (first)
      brush_->setLevel(1);
    // Superpoint and feature colour modes exist only with a partition.
    updateColorActions();
  }
  else
    brush_->setTarget(document_->history(), document_->index().get());
  brush_->setLocked(document_->isLocked(), document_->lockReason());
  updateBrushStatus();
}

void MainWindow::updateBrushStatus()
{
  const widgets::BrushStatus status = brush_->status();
  // The superpoint colour mode shows the level the brush paints.
  if (status.level >= 1 && view_->superpointLevel() != status.level)
    view_->setSuperpointLevel(status.level);
  const QString level = status.level == 0 ? tr("raw points") : tr("level %1").arg(status.level);
  QString text = tr("Class: %1, %2, radius %3 px")
                   .arg(translatedClassName(document_->schema().label(status.classId)), level)
                   .arg(status.radius, 0, 'f', 0);
  if (!status.enabled)
    text = tr("Brush off (B) - %1").arg(text);
  if (status.locked)
    text += tr(" [locked]");
  brushLabel_->setText(text);
  if (status.stroking)
    hoverLabel_->setText(tr("Stroke: %1 points")
                           .arg(QLocale().toString(static_cast<qulonglong>(status.strokePoints))));
  else if (status.hoveredSuperpoint)
    hoverLabel_->setText(status.level == 0 ? tr("Point %1").arg(*status.hoveredSuperpoint)
                                           : tr("Superpoint %1: %2 points")
                                               .arg(*status.hoveredSuperpoint)
                                               .arg(QLocale().toString(status.hoveredSize)));
  else
    hoverLabel_->clear();
}

void MainWindow::createAnnotateMenu()
{
  QMenu* annotate = menuBar()->addMenu(tr("&Annotate"));
  annotate->setObjectName("annotateMenu");
  QMenu* classes = nullptr;
  QMenu* filters = nullptr;
  for (QAction* a : brush_->actions())
  {
    if (a == brush_->undoAction() || a == brush_->redoAction())
      continue; // in the Edit menu
    a->setShortcutContext(Qt::WindowShortcut);
    // Group the long lists into submenus: classes (plain digits) and the repaint-only filters
    // (Ctrl+Alt+digit, Ctrl+Alt+A).
    const int key = a->shortcut().isEmpty() ? 0 : a->shortcut()[0];
    const int modifiers = key & static_cast<int>(Qt::KeyboardModifierMask);
    const int bare = key & ~static_cast<int>(Qt::KeyboardModifierMask);
    const bool digit = bare >= Qt::Key_0 && bare <= Qt::Key_9;
    if (modifiers == static_cast<int>(Qt::CTRL | Qt::ALT) && (digit || bare == Qt::Key_A))
    {
      if (!filters)
        filters = annotate->addMenu(tr("Repaint &only"));
      filters->addAction(a);
      continue;
    }
    if (modifiers == 0 && digit)
    {
      if (!classes)
        classes = annotate->addMenu(tr("&Class"));
      classes->addAction(a);
      continue;
    }
    annotate->addAction(a);
  }
}

void MainWindow::updateActions()
{
  const bool busy = jobs_->isRunning();
  const bool cloud = document_->hasCloud();
  const LabelHistory* history = document_->history();
  undoAction_->setEnabled(!busy && history && history->canUndo());
  redoAction_->setEnabled(!busy && history && history->canRedo());
  action("actionPartition")->setEnabled(!busy && cloud);
  const bool model = findModelFile().has_value() || document_->tunedModel();
  action("actionPredict")->setEnabled(!busy && document_->hasPartition() && model);
  action("actionTrain")->setEnabled(!busy && document_->hasPartition() && model);
  action("actionCancelJob")->setEnabled(busy);
  action("actionSaveProject")->setEnabled(!busy && cloud);
  action("actionSaveProjectAs")->setEnabled(!busy && cloud);
  for (const char* name : { "actionExportSptPly",
                            "actionExportCloudComparePly",
                            "actionExportLas",
                            "actionExportLabelList" })
    action(name)->setEnabled(!busy && cloud);
  action("actionExportReport")->setEnabled(!busy && document_->hasPrediction());
  action("actionNextUncertain")->setEnabled(!document_->superpointConfidence().empty());
}

bool MainWindow::startJob(const QString& title, const std::function<JobRunner::Work()>& make)
{
  if (jobs_->isRunning() || loader_->isRunning())
  {
    statusBar()->showMessage(tr("Busy: %1 is running").arg(jobs_->title()), 5000);
    return false;
  }
  JobRunner::Work work;
  try
  {
    work = make();
  }
  catch (const std::exception& e)
  {
    showError(
      "jobErrorDialog", title, tr("%1 cannot start.").arg(title), QString::fromUtf8(e.what()));
    return false;
  }
  jobSucceeded_ = false;
  return jobs_->start(title, std::move(work));
}

void MainWindow::onJobStarted(const QString& title)
{
  // Strokes are refused, with this message, rather than racing the worker for the labels.
  const QString reason = tr("%1 is running; wait for it or cancel it (Shift+Esc)").arg(title);
  document_->setLocked(true, reason);
  brush_->setLocked(true, reason);
  updateActions();
}

void MainWindow::onJobEnded()
{
  document_->setLocked(false);
  brush_->setLocked(false);
  updateActions();
  updateStatus();
  Q_EMIT jobFinished(jobs_->title(), jobSucceeded_);
}

bool MainWindow::runPartition()
{
  const int threads = QSettings().value("jobs/partitionThreads", 0).toInt();
  return startJob(tr("Partition"),
                  [this, threads]
                  { return makePartitionJob(*document_, findModelFile(), threads); });
}

bool MainWindow::runPredict()
{
  const auto model = findModelFile();
  if (!model && !document_->tunedModel())
  {
    showError("jobErrorDialog",
              tr("Predict"),
              tr("No model file was found."),
              tr("Put a model at share/trestle/models/bridge-spt.tmodel or set TRESTLE_MODEL."));
    return false;
  }
  return startJob(tr("Predict"),
                  [this, model] { return makePredictJob(*document_, model.value_or(QString())); });
}

bool MainWindow::runTrain()
{
  const auto model = findModelFile();
  if (!model && !document_->tunedModel())
  {
    showError("jobErrorDialog",
              tr("Fine-tune"),
              tr("No model file was found."),
              tr("Put a model at share/trestle/models/bridge-spt.tmodel or set TRESTLE_MODEL."));
    return false;
  }
  const int epochs = QSettings().value("jobs/fineTuneEpochs", 20).toInt();
  return startJob(tr("Fine-tune"),
                  [this, model, epochs]
                  { return makeTrainJob(*document_, model.value_or(QString()), epochs); });
}

void MainWindow::askExport(ExportKind kind)
{
  QString base = QFileInfo(document_->source()).completeBaseName();
  if (base.isEmpty())
    base = tr("labels");
  const QString suggestion =
    QDir(lastFolder()).filePath(base + QStringLiteral("-labelled.") + exportSuffix(kind));
  const QString file =
    QFileDialog::getSaveFileName(this, tr("Export"), suggestion, exportFilter(kind));
  if (file.isEmpty())
    return;
  rememberFolder(file);
  exportTo(kind, file);
}

bool MainWindow::exportTo(ExportKind kind, const QString& file)
{
  return startJob(tr("Export to %1").arg(QFileInfo(file).fileName()),
                  [this, kind, file] { return makeExportJob(*document_, kind, file); });
}

void MainWindow::nextUncertain()
{
  const auto superpoint = review_->nextUncertain();
  if (!superpoint)
  {
    statusBar()->showMessage(tr("Every superpoint with a prediction has been reviewed"), 5000);
    return;
  }
}

void MainWindow::showOpenProjectDialog()
{
  const QString file = QFileDialog::getOpenFileName(
    this, tr("Open project"), lastFolder(), tr("Trestle projects (*.trestle);;All files (*)"));
  if (file.isEmpty())
    return;
  rememberFolder(file);
  openProject(file);
}

void MainWindow::openProject(const QString& file, const QString& cloudOverride)
{
  if (jobs_->isRunning() || loader_->isRunning())
  {
    statusBar()->showMessage(tr("Busy: wait for the running job or load to end"), 4000);
    return;
  }
  CloudReference reference;
  try
  {
    reference = ProjectController::peekCloud(file);
  }
  catch (const std::exception& e)
  {
    showError("projectErrorDialog",
              tr("Cannot open project"),
              tr("Could not open %1.").arg(QFileInfo(file).fileName()),
              QString::fromUtf8(e.what()));
    return;
  }
  if (!cloudOverride.isEmpty())
  {
    loadProject(file, cloudOverride);
    return;
  }
  // Checksumming the cloud reads all of it: on the worker, then the dialog or the load.
  const QString projectFile = file;
  startJob(tr("Checking the cloud of %1").arg(QFileInfo(file).fileName()),
           [this, projectFile, reference]() -> JobRunner::Work
           {
             return [this, projectFile, reference](Progress*) -> JobRunner::Installer
             {
               const CloudStatus status = checkCloud(reference);
               return [this, projectFile, reference, status]
               {
                 // After the job has ended, so the next one can start.
                 QTimer::singleShot(0,
                                    this,
                                    [this, projectFile, reference, status]
                                    { onProjectCloudChecked(projectFile, reference, status); });
               };
             };
           });
}

void MainWindow::onProjectCloudChecked(const QString& file,
                                       const CloudReference& reference,
                                       CloudStatus status)
{
  {
    if (status != CloudStatus::Unchanged)
    {
      const QString cloud = QString::fromStdString(reference.path.string());
      auto* box = new QMessageBox(
        QMessageBox::Warning,
        tr("Cloud changed"),
        status == CloudStatus::Missing
          ? tr("The cloud of %1 is missing:\n%2").arg(QFileInfo(file).fileName(), cloud)
          : tr("The cloud of %1 changed on disk since the project was saved:\n%2")
              .arg(QFileInfo(file).fileName(), cloud),
        QMessageBox::Cancel,
        this);
      box->setObjectName("cloudChangedDialog");
      box->setInformativeText(tr("Point the project at the right copy of the cloud, or open it "
                                 "with the changed file if you know the points are the same."));
      QPushButton* relocate = box->addButton(tr("&Relocate..."), QMessageBox::AcceptRole);
      relocate->setObjectName("relocateButton");
      QPushButton* anyway = nullptr;
      if (status == CloudStatus::Changed)
      {
        anyway = box->addButton(tr("Open &anyway"), QMessageBox::DestructiveRole);
        anyway->setObjectName("openAnywayButton");
      }
      box->setAttribute(Qt::WA_DeleteOnClose);
      connect(
        box,
        &QMessageBox::finished,
        this,
        [this, box, relocate, anyway, file, cloud]
        {
          if (box->clickedButton() == relocate)
          {
            const QString moved = QFileDialog::getOpenFileName(
              this,
              tr("Where is %1?").arg(QFileInfo(cloud).fileName()),
              QFileInfo(file).absolutePath(),
              tr("Point clouds (*.ply *.las *.laz *.pcd *.xyz *.txt *.csv *.asc *.pts);;All files (*)"));
            if (!moved.isEmpty())
              openProject(file, moved);
          }
          else if (anyway && box->clickedButton() == anyway)
            openProject(file, cloud);
        });
      box->open();
      return;
    }
  }
  loadProject(file, QString());
}

void MainWindow::loadProject(const QString& file, const QString& cloudOverride)
{
  const QString projectFile = file;
  if (startJob(tr("Open project %1").arg(QFileInfo(file).fileName()),
               [this, projectFile, cloudOverride]() -> JobRunner::Work
               {
                 return
                   [this, projectFile, cloudOverride](Progress* progress) -> JobRunner::Installer
                 {
                   auto loaded = std::make_shared<LoadedProject>(
                     ProjectController::read(projectFile, cloudOverride, progress));
                   return [this, loaded]
                   {
                     const std::string clip = loaded->clipState;
                     project_->install(std::move(*loaded));
                     showDocumentCloud();
                     applyProjectClip(clip);
                     recent_->add(project_->projectPath());
                     Q_EMIT projectOpened();
                   };
                 };
               }))
    statusBar()->showMessage(tr("Opening %1").arg(QFileInfo(file).fileName()));
}

bool MainWindow::saveProject()
{
  if (!project_->hasProject())
    return showSaveProjectAsDialog();
  return saveProjectAs(project_->projectPath());
}

bool MainWindow::showSaveProjectAsDialog()
{
  QString base = QFileInfo(document_->source()).completeBaseName();
  const QString suggestion = QDir(lastFolder()).filePath(base + ".trestle");
  QString file = QFileDialog::getSaveFileName(
    this, tr("Save project"), suggestion, tr("Trestle projects (*.trestle)"));
  if (file.isEmpty())
    return false;
  if (QFileInfo(file).suffix().isEmpty())
    file += ".trestle";
  rememberFolder(file);
  return saveProjectAs(file);
}

bool MainWindow::saveProjectAs(const QString& file)
{
  if (jobs_->isRunning())
  {
    statusBar()->showMessage(tr("Busy: %1 is running").arg(jobs_->title()), 5000);
    return false;
  }
  QApplication::setOverrideCursor(Qt::WaitCursor);
  try
  {
    project_->saveAs(file);
  }
  catch (const std::exception& e)
  {
    QApplication::restoreOverrideCursor();
    const QString previous =
      project_->hasProject() ? tr("The project %1 is unchanged and still records every stroke.")
                                 .arg(QDir::toNativeSeparators(project_->projectPath()))
                             : tr("Nothing was written; the labels are still only in this window.");
    showError("saveErrorDialog",
              tr("Project not saved"),
              tr("Could not save %1.").arg(QDir::toNativeSeparators(file)),
              QString::fromUtf8(e.what()) + QLatin1Char('\n') + previous);
    return false;
  }
  QApplication::restoreOverrideCursor();
  recent_->add(project_->projectPath());
  statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(project_->projectPath())),
                           5000);
  return true;
}

} // namespace trestle::gui
