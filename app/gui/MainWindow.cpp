#include "MainWindow.h"

#include "AnnotationDocument.h"
#include "JobProgressWidget.h"
#include "JobRunner.h"
#include "ProjectController.h"
#include "RecentFiles.h"
#include "ReviewPanel.h"
#include "StartScreen.h"
#include "core/cloud/PointCloud.h"
#include "widgets/BrushTool.h"
#include "widgets/ClassPalette.h"
#include "widgets/ClassVisibilityActions.h"
#include "widgets/ClipActions.h"
#include "widgets/CloudView.h"
#include "widgets/ColorMode.h"

#include <QAction>
#include <QRegularExpression>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QTableWidget>
#include <QVBoxLayout>
#include <bitset>

namespace trestle::gui
{
namespace
{
using widgets::ColorMode;
using widgets::StandardView;

QString colorModeTitle(ColorMode mode)
{
  switch (mode)
  {
    case ColorMode::Rgb:
      return MainWindow::tr("&RGB");
    case ColorMode::Intensity:
      return MainWindow::tr("&Intensity");
    case ColorMode::Elevation:
      return MainWindow::tr("&Elevation");
    case ColorMode::Class:
      return MainWindow::tr("&Class");
    case ColorMode::Prediction:
      return MainWindow::tr("&Prediction");
    case ColorMode::Error:
      return MainWindow::tr("E&rror (prediction differs)");
    case ColorMode::Confidence:
      return MainWindow::tr("C&onfidence");
    case ColorMode::Superpoints:
      return MainWindow::tr("&Superpoints");
    case ColorMode::HeightAboveGround:
      return MainWindow::tr("&Height above ground");
    case ColorMode::Linearity:
      return MainWindow::tr("&Linearity");
    case ColorMode::Planarity:
      return MainWindow::tr("Pla&narity");
    case ColorMode::Scattering:
      return MainWindow::tr("Sc&attering");
    case ColorMode::Verticality:
      return MainWindow::tr("&Verticality");
  }
  return {};
}

/// A menu title without its accelerator: "&Class" -> "Class", and the "(&C)" that translations
/// append (Korean "클래스(&C)") goes whole.
QString plain(QString text)
{
  text.remove(QRegularExpression(QStringLiteral("\\(&[^)]\\)")));
  return text.remove('&');
}
} // namespace

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
  , view_(new widgets::CloudView(this))
  , loader_(new widgets::CloudLoader(this))
  , document_(new AnnotationDocument(this))
  , jobs_(new JobRunner(this))
  , project_(new ProjectController(document_, this))
{
  setObjectName("mainWindow");
  setWindowTitle(tr("Trestle"));
  setCentralWidget(view_);
  setAcceptDrops(true);
  view_->setSchema(document_->schema());

  QSettings settings;
  view_->setPointBudget(
    settings
      .value("view/pointBudget", static_cast<qulonglong>(widgets::CloudView::kDefaultPointBudget))
      .toULongLong());
  view_->setPointSize(settings.value("view/pointSize", 2.0).toDouble());
  view_->setEyeDomeLighting(settings.value("view/eyeDomeLighting", true).toBool());

  review_ = new ReviewPanel(document_, this);
  addDockWidget(Qt::RightDockWidgetArea, review_);
  createBrush();
  createToolBars();

  createFileMenu();
  createEditMenu();
  createViewMenu();
  createAnnotateMenu();
  createJobsMenu();
  createReviewMenu();
  createHelpMenu();
  start_ = new StartScreen(recent_, view_);
  connect(start_, &StartScreen::openRequested, this, &MainWindow::openFile);
  connect(start_, &StartScreen::openDialogRequested, this, &MainWindow::showOpenDialog);
  start_->raise();

  fileLabel_ = new QLabel(this);
  countLabel_ = new QLabel(this);
  brushLabel_ = new QLabel(this);
  brushLabel_->setObjectName("brushStatus");
  hoverLabel_ = new QLabel(this);
  hoverLabel_->setObjectName("hoverStatus");
  modeLabel_ = new QLabel(this);
  jobProgress_ = new JobProgressWidget(jobs_, this);
  statusBar()->addWidget(fileLabel_, 1);
  statusBar()->addPermanentWidget(jobProgress_);
  statusBar()->addPermanentWidget(hoverLabel_);
  statusBar()->addPermanentWidget(brushLabel_);
  statusBar()->addPermanentWidget(countLabel_);
  statusBar()->addPermanentWidget(modeLabel_);

  connect(loader_, &widgets::CloudLoader::progressChanged, this, &MainWindow::onProgress);
  connect(loader_, &widgets::CloudLoader::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &widgets::CloudLoader::failed, this, &MainWindow::onFailed);
  connect(loader_, &widgets::CloudLoader::cancelled, this, &MainWindow::onCancelled);
  connect(view_,
          &widgets::CloudView::colorModeChanged,
          this,
          [this]
          {
            updateColorActions();
            updateStatus();
          });
  connect(jobs_, &JobRunner::started, this, &MainWindow::onJobStarted);
  connect(jobs_,
          &JobRunner::succeeded,
          this,
          [this](const QString& title)
          {
            jobSucceeded_ = true;
            statusBar()->showMessage(tr("%1 finished").arg(title), 5000);
          });
  connect(jobs_,
          &JobRunner::failed,
          this,
          [this](const QString& title, const QString& message)
          { showError("jobErrorDialog", title, tr("%1 failed.").arg(title), message); });
  connect(jobs_,
          &JobRunner::cancelled,
          this,
          [this](const QString& title)
          { statusBar()->showMessage(tr("%1 cancelled").arg(title), 5000); });
  connect(jobs_, &JobRunner::finished, this, &MainWindow::onJobEnded);

  connect(document_, &AnnotationDocument::labelsEdited, this, &MainWindow::updateActions);
  connect(document_,
          &AnnotationDocument::editedDirectly,
          this,
          [this](const LabelEdit& edit)
          {
            if (view_->cloud() == document_->cloud())
              view_->updateColors(edit.points.data(), edit.points.size());
          });
  connect(document_,
          &AnnotationDocument::historyRestored,
          this,
          [this]
          {
            view_->updateAllColors();
            updateActions();
          });
  connect(document_,
          &AnnotationDocument::predictionChanged,
          this,
          [this]
          {
            // The cloud may have gained prediction and confidence columns: the view looks them up
            // anew.
            if (view_->hasCloud() && view_->cloud() == document_->cloud())
              view_->setSchema(document_->schema());
            updateColorActions();
            updateActions();
          });
  connect(document_,
          &AnnotationDocument::partitionChanged,
          this,
          [this]
          {
            retargetBrush();
            updateActions();
          });
  connect(document_, &AnnotationDocument::historyRestored, this, &MainWindow::retargetBrush);
  // The view keeps drawing with the partition it has until retargetBrush gives it the new one:
  // shownPartition_ keeps that alive, so only the brush has to let go now.
  connect(document_,
          &AnnotationDocument::aboutToReplace,
          this,
          [this] { brush_->setTarget(nullptr, nullptr); });
  connect(document_,
          &AnnotationDocument::editRefused,
          this,
          [this](const QString& reason)
          { statusBar()->showMessage(tr("Not painted: %1").arg(reason), 5000); });
  connect(project_, &ProjectController::projectChanged, this, &MainWindow::updateTitle);
  connect(project_, &ProjectController::modifiedChanged, this, &MainWindow::updateTitle);
  connect(project_,
          &ProjectController::journalFailed,
          this,
          [this](const QString& message)
          { showError("journalErrorDialog", tr("Project not updated"), message, QString()); });
  connect(review_,
          &ReviewPanel::superpointRequested,
          this,
          [this](std::uint32_t superpoint)
          {
            // Framed in context: the superpoint with a good part of the bridge around it.
            const auto b = view_->localBounds();
            const double extent = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4] });
            view_->flyToSuperpoint(1, superpoint, std::max(8.0, 0.2 * extent));
            statusBar()->showMessage(
              tr("Superpoint %1 (level 1), confidence %2")
                .arg(superpoint)
                .arg(document_->superpointConfidence().at(superpoint), 0, 'f', 2),
              8000);
          });
  connectTools();
  updateColorActions();
  updateActions();
  updateStatus();
  restoreGeometry(settings.value("window/geometry").toByteArray());
  restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow()
{
  // The brush filters events of the view's render widget: it goes first.
  delete brush_;
  brush_ = nullptr;
}

QAction* MainWindow::action(const QString& objectName) const
{
  return findChild<QAction*>(objectName);
}

QAction* MainWindow::addAction(QMenu* menu,
                               const QString& name,
                               const QString& text,
                               const QKeySequence& key,
                               const QString& tip)
{
  QAction* action = menu->addAction(text);
  action->setObjectName(name);
  action->setShortcut(key);
  action->setToolTip(tip);
  action->setStatusTip(tip);
  // Shortcuts work while the 3D view has the focus.
  action->setShortcutContext(Qt::WindowShortcut);
  return action;
}

void MainWindow::createFileMenu()
{
  QMenu* file = menuBar()->addMenu(tr("&File"));
  connect(addAction(file,
                    "actionOpen",
                    tr("&Open..."),
                    QKeySequence::Open,
                    tr("Open a point cloud (PLY, LAS, LAZ, PCD, XYZ/TXT/CSV) or a Trestle project")),
          &QAction::triggered,
          this,
          &MainWindow::showOpenDialog);
  QMenu* recentMenu = file->addMenu(tr("Open &Recent"));
  recent_ = new RecentFiles(recentMenu, this);
  connect(recent_, &RecentFiles::openRequested, this, &MainWindow::openFile);
  file->addSeparator();
  connect(addAction(
            file,
            "actionOpenProject",
            tr("Open &Project..."),
            QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O),
            tr("Open a Trestle project (.trestle): cloud, partition, labels, prediction, history")),
          &QAction::triggered,
          this,
          &MainWindow::showOpenProjectDialog);
  connect(
    addAction(file,
              "actionSaveProject",
              tr("&Save Project"),
              QKeySequence::Save,
              tr("Save the session as a project; from then on every stroke is on disk at once")),
    &QAction::triggered,
    this,
    &MainWindow::saveProject);
  connect(addAction(file,
                    "actionSaveProjectAs",
                    tr("Save Project &As..."),
                    QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S),
                    tr("Save the session as a new project file")),
          &QAction::triggered,
          this,
          &MainWindow::showSaveProjectAsDialog);
  QMenu* exportMenu = file->addMenu(tr("&Export"));
  struct Entry
  {
    const char* name;
    QString text;
    QKeySequence key;
    QString tip;
    ExportKind kind;
  };
  const Entry entries[] = {
    { "actionExportSptPly",
      tr("Labelled &PLY (x y z intensity class)..."),
      QKeySequence(Qt::CTRL | Qt::Key_E),
      tr("Binary PLY with x y z intensity class, as the SPT tooling reads it"),
      ExportKind::SptPly },
    { "actionExportCloudComparePly",
      tr("Labelled PLY for &CloudCompare..."),
      QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_E),
      tr("Binary PLY with scalar_intensity and scalar_class, which CloudCompare imports as "
         "scalar fields"),
      ExportKind::CloudComparePly },
    { "actionExportLas",
      tr("&LAS with classification..."),
      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E),
      tr("LAS whose classification holds the schema's LAS codes"),
      ExportKind::Las },
    { "actionExportLabelList",
      tr("Label &list..."),
      QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_L),
      tr("A text file with one class id per line, in point order"),
      ExportKind::LabelList },
    { "actionExportReport",
      tr("&IoU report..."),
      QKeySequence(Qt::CTRL | Qt::Key_I),
      tr("Confusion matrix and per-class IoU of the prediction against the labels "
         "(HTML, JSON or CSV)"),
      ExportKind::Report },
  };
  for (const Entry& entry : entries)
  {
    const ExportKind kind = entry.kind;
    connect(addAction(exportMenu, entry.name, entry.text, entry.key, entry.tip),
            &QAction::triggered,
            this,
            [this, kind] { askExport(kind); });
  }
  file->addSeparator();
  connect(addAction(file, "actionQuit", tr("&Quit"), QKeySequence::Quit, tr("Close Trestle")),
          &QAction::triggered,
          this,
          &QWidget::close);
}

void MainWindow::createEditMenu()
{
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  // The brush's own undo/redo: they go through the label history (so the journal and the review
  // panel hear them) and recolour only the points of the edit.
  undoAction_ = brush_->undoAction();
  undoAction_->setObjectName("actionUndo");
  undoAction_->setShortcuts({ QKeySequence(Qt::CTRL | Qt::Key_Z) });
  redoAction_ = brush_->redoAction();
  redoAction_->setObjectName("actionRedo");
  redoAction_->setShortcuts(
    { QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y) });
  for (QAction* a : { undoAction_, redoAction_ })
  {
    a->setShortcutContext(Qt::WindowShortcut);
    edit->addAction(a);
  }
}

void MainWindow::createViewMenu()
{
  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  QMenu* colorMenu = viewMenu->addMenu(tr("&Colour by"));
  colorGroup_ = new QActionGroup(this);
  int number = 1;
  for (ColorMode mode : widgets::kAllColorModes)
  {
    QAction* action =
      addAction(colorMenu,
                QStringLiteral("actionColour%1").arg(number),
                colorModeTitle(mode),
                number <= 9    ? QKeySequence(Qt::CTRL | (Qt::Key_0 + number))
                : number == 10 ? QKeySequence(Qt::CTRL | Qt::Key_0)
                               : QKeySequence(),
                tr("Colour points by %1").arg(plain(colorModeTitle(mode)).toLower()));
    ++number;
    action->setCheckable(true);
    action->setData(static_cast<int>(mode));
    colorGroup_->addAction(action);
    connect(action, &QAction::triggered, this, [this, mode] { view_->setColorMode(mode); });
  }

  // E, not L: L belongs to the brush's lasso.
  eyeDomeAction_ =
    addAction(viewMenu,
              "actionEyeDome",
              tr("&Eye-dome lighting"),
              Qt::Key_E,
              tr("Shade points by depth differences so edges and surfaces read without normals"));
  eyeDomeAction_->setCheckable(true);
  eyeDomeAction_->setChecked(view_->eyeDomeLighting());
  connect(eyeDomeAction_,
          &QAction::toggled,
          this,
          [this](bool on)
          {
            view_->setEyeDomeLighting(on);
            QSettings().setValue("view/eyeDomeLighting", on);
          });

  QAction* larger = addAction(viewMenu,
                              "actionLargerPoints",
                              tr("&Larger points"),
                              Qt::Key_Plus,
                              tr("Draw points one pixel larger"));
  larger->setShortcuts({ QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal) });
  connect(larger,
          &QAction::triggered,
          this,
          [this]
          {
            view_->setPointSize(view_->pointSize() + 1);
            QSettings().setValue("view/pointSize", view_->pointSize());
          });
  QAction* smaller = addAction(viewMenu,
                               "actionSmallerPoints",
                               tr("&Smaller points"),
                               Qt::Key_Minus,
                               tr("Draw points one pixel smaller"));
  connect(smaller,
          &QAction::triggered,
          this,
          [this]
          {
            view_->setPointSize(view_->pointSize() - 1);
            QSettings().setValue("view/pointSize", view_->pointSize());
          });
  connect(addAction(viewMenu,
                    "actionPointBudget",
                    tr("Point &budget..."),
                    QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_B),
                    tr("How many points are drawn while the camera moves")),
          &QAction::triggered,
          this,
          &MainWindow::choosePointBudget);

  viewMenu->addSeparator();
  // Shift+letter: the plain letters T (see-through) and digits belong to the brush.
  struct ViewEntry
  {
    const char* name;
    QString text;
    QKeySequence key;
    StandardView view;
  };
  const ViewEntry views[] = {
    { "actionViewTop", tr("&Top"), QKeySequence(Qt::SHIFT | Qt::Key_T), StandardView::Top },
    { "actionViewFront", tr("&Front"), QKeySequence(Qt::SHIFT | Qt::Key_F), StandardView::Front },
    { "actionViewSide", tr("S&ide"), QKeySequence(Qt::SHIFT | Qt::Key_S), StandardView::Side },
    { "actionViewIso", tr("&Isometric"), QKeySequence(Qt::SHIFT | Qt::Key_I), StandardView::Iso }
  };
  for (const ViewEntry& entry : views)
  {
    QAction* action =
      addAction(viewMenu,
                entry.name,
                entry.text,
                entry.key,
                tr("Look at the whole cloud from the %1").arg(plain(entry.text).toLower()));
    const StandardView standard = entry.view;
    connect(
      action, &QAction::triggered, this, [this, standard] { view_->setStandardView(standard); });
  }
  connect(addAction(viewMenu,
                    "actionResetView",
                    tr("&Reset view"),
                    Qt::Key_R,
                    tr("Frame the whole cloud, keeping the direction of view")),
          &QAction::triggered,
          this,
          [this] { view_->resetView(); });
  createClassVisibilityMenu(viewMenu->addMenu(tr("Show c&lasses")));
  createClipMenu(viewMenu->addMenu(tr("Cl&ip")));
  createOverlayActions(viewMenu);
  viewMenu->addSeparator();
  QAction* reviewToggle = review_->toggleViewAction();
  reviewToggle->setObjectName("actionShowReview");
  reviewToggle->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  reviewToggle->setToolTip(tr("Show or hide the review panel"));
  reviewToggle->setStatusTip(reviewToggle->toolTip());
  viewMenu->addAction(reviewToggle);
}

void MainWindow::createClassVisibilityMenu(QMenu* menu)
{
  // widgets' hide/solo actions (Shift+F1.. hide, Ctrl+Shift+F1.. solo, Shift+F12 all).
  widgets::ClassVisibilityActions* visibility = visibility_;
  auto fill = [menu, visibility]
  {
    menu->clear();
    for (QAction* a : visibility->actions())
    {
      a->setShortcutContext(Qt::WindowShortcut);
      menu->addAction(a);
    }
  };
  fill();
  connect(visibility, &widgets::ClassVisibilityActions::actionsChanged, menu, fill);
}

void MainWindow::createJobsMenu()
{
  QMenu* jobsMenu = menuBar()->addMenu(tr("&Jobs"));
  connect(
    addAction(jobsMenu,
              "actionPartition",
              tr("&Partition"),
              Qt::Key_F5,
              tr("Cut the cloud into the superpoint hierarchy the brush and the model work on")),
    &QAction::triggered,
    this,
    &MainWindow::runPartition);
  connect(
    addAction(jobsMenu,
              "actionPredict",
              tr("P&redict"),
              Qt::Key_F6,
              tr("Run the bridge model on the superpoints (needs a partition and a model file)")),
    &QAction::triggered,
    this,
    &MainWindow::runPredict);
  connect(addAction(jobsMenu,
                    "actionTrain",
                    tr("&Fine-tune and predict"),
                    Qt::Key_F7,
                    tr("Train the model further on the current labels, then predict again")),
          &QAction::triggered,
          this,
          &MainWindow::runTrain);
  jobsMenu->addSeparator();
  connect(addAction(jobsMenu,
                    "actionCancelJob",
                    tr("&Cancel job"),
                    QKeySequence(Qt::SHIFT | Qt::Key_Escape),
                    tr("Stop the running job")),
          &QAction::triggered,
          jobs_,
          &JobRunner::cancel);
}

void MainWindow::createReviewMenu()
{
  QMenu* reviewMenu = menuBar()->addMenu(tr("&Review"));
  QAction* next = addAction(reviewMenu,
                            "actionNextUncertain",
                            tr("&Next most uncertain"),
                            Qt::Key_N,
                            tr("Fly to the least confident superpoint not yet reviewed"));
  connect(next, &QAction::triggered, this, &MainWindow::nextUncertain);
  review_->setNextAction(next);
  QAction* previous = addAction(reviewMenu,
                                "actionPreviousUncertain",
                                tr("&Previous uncertain"),
                                QKeySequence(Qt::SHIFT | Qt::Key_N),
                                tr("Go back one superpoint along the walk of uncertain ones"));
  connect(previous, &QAction::triggered, this, &MainWindow::previousUncertain);
  review_->setPreviousAction(previous);
  connect(addAction(reviewMenu,
                    "actionShowAllCells",
                    tr("Show &all points"),
                    QKeySequence(Qt::ALT | Qt::Key_M),
                    tr("Drop the confusion matrix cell filter")),
          &QAction::triggered,
          this,
          [this] { view_->setCellFilter(std::nullopt); });
}

void MainWindow::createHelpMenu()
{
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* keys = addAction(help,
                            "actionKeyboardShortcuts",
                            tr("&Keyboard shortcuts"),
                            QKeySequence::HelpContents,
                            tr("List every key and mouse gesture"));
  keys->setShortcuts({ QKeySequence::HelpContents, QKeySequence(Qt::Key_Question) });
  connect(keys, &QAction::triggered, this, &MainWindow::showKeyboardShortcuts);
  QAction* about = help->addAction(tr("&About Trestle"));
  about->setToolTip(tr("Version and purpose of Trestle"));
  connect(
    about,
    &QAction::triggered,
    this,
    [this]
    {
      QMessageBox::about(
        this,
        tr("About Trestle"),
        tr("<b>Trestle %1</b><p>Annotation and review of bridge point clouds with superpoints.</p>")
          .arg(QApplication::applicationVersion()));
    });
}

void MainWindow::showKeyboardShortcuts()
{
  // Built from the menus themselves, so the list never drifts from what the keys do.
  auto* dialog = new QDialog(this);
  dialog->setObjectName("keyboardShortcutsDialog");
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  dialog->setWindowTitle(tr("Keyboard shortcuts"));
  auto* table = new QTableWidget(dialog);
  table->setColumnCount(2);
  table->setHorizontalHeaderLabels({ tr("Key"), tr("Action") });
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  auto addRow = [table](const QString& key, const QString& action)
  {
    const int row = table->rowCount();
    table->insertRow(row);
    table->setItem(row, 0, new QTableWidgetItem(key));
    table->setItem(row, 1, new QTableWidgetItem(action));
  };
  std::function<void(QMenu*, const QString&)> walk = [&](QMenu* menu, const QString& prefix)
  {
    for (QAction* action : menu->actions())
    {
      if (action->menu())
        walk(action->menu(), prefix + plain(action->text()) + " > ");
      else if (!action->shortcut().isEmpty())
      {
        QStringList keys;
        for (const QKeySequence& key : action->shortcuts())
          keys << key.toString(QKeySequence::NativeText);
        addRow(keys.join(tr(" or ")), prefix + plain(action->text()));
      }
    }
  };
  for (QAction* top : menuBar()->actions())
    if (top->menu())
      walk(top->menu(), plain(top->text()) + " > ");
  addRow(tr("Left drag"), tr("Rotate the camera (paint while the brush is on)"));
  addRow(tr("Middle drag / Shift+left drag"), tr("Pan"));
  addRow(tr("Wheel / right drag"), tr("Zoom"));
  addRow(tr("Ctrl+wheel"), tr("Brush radius"));
  addRow(tr("Ctrl+left drag"), tr("Roll"));
  table->resizeColumnsToContents();
  table->horizontalHeader()->setStretchLastSection(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(table);
  layout->addWidget(buttons);
  dialog->resize(560, 560);
  dialog->open();
}

QString MainWindow::lastFolder() const
{
  return QSettings().value("openDirectory").toString();
}

void MainWindow::rememberFolder(const QString& file)
{
  QSettings().setValue("openDirectory", QFileInfo(file).absolutePath());
}

void MainWindow::showOpenDialog()
{
  const QString file = QFileDialog::getOpenFileName(
    this,
    tr("Open point cloud"),
    lastFolder(),
    tr("Point clouds and projects (*.ply *.las *.laz *.pcd *.xyz *.txt *.csv *.asc *.pts *.trestle);;"
       "PLY (*.ply);;LAS and LAZ (*.las *.laz);;PCD (*.pcd);;ASCII (*.xyz *.txt *.csv *.asc *.pts);;"
       "Trestle projects (*.trestle);;All files (*)"));
  if (file.isEmpty())
    return;
  rememberFolder(file);
  openFile(file);
}

void MainWindow::openFile(const QString& file)
{
  if (QFileInfo(file).suffix().compare(ProjectController::kSuffix, Qt::CaseInsensitive) == 0)
  {
    openProject(file);
    return;
  }
  if (loader_->isRunning() || jobs_->isRunning())
  {
    statusBar()->showMessage(tr("Busy: wait for the running job or load to end"), 4000);
    return;
  }
  beginLoad(file);
  loader_->start(file);
}

void MainWindow::openJob(const QString& source, widgets::CloudLoader::Job job)
{
  if (loader_->isRunning() || jobs_->isRunning())
    return;
  beginLoad(source);
  loader_->startJob(source, std::move(job));
}

void MainWindow::beginLoad(const QString& source)
{
  saveThumbnail();
  loadStartedMs_ = QDateTime::currentMSecsSinceEpoch();
  progress_ = new QProgressDialog(
    tr("Loading %1").arg(QFileInfo(source).fileName()), tr("Cancel"), 0, 1000, this);
  progress_->setObjectName("loadProgressDialog");
  progress_->setWindowTitle(tr("Opening point cloud"));
  progress_->setWindowModality(Qt::WindowModal);
  progress_->setMinimumDuration(400);
  progress_->setAutoClose(false);
  progress_->setAutoReset(false);
  progress_->setValue(0);
  connect(progress_, &QProgressDialog::canceled, loader_, &widgets::CloudLoader::cancel);
}

void MainWindow::onProgress(int permille, const QString& stage)
{
  if (!progress_)
    return;
  if (!stage.isEmpty())
    progress_->setLabelText(stage);
  progress_->setValue(std::max(0, permille));
}

void MainWindow::onLoaded(const QString& source, std::shared_ptr<trestle::PointCloud> cloud)
{
  endLoad();
  project_->close();
  document_->setCloud(std::move(cloud), source);
  showDocumentCloud();
  if (QFileInfo::exists(source))
    recent_->add(source);
  const double seconds = (QDateTime::currentMSecsSinceEpoch() - loadStartedMs_) / 1000.0;
  statusBar()->showMessage(tr("Loaded in %1 s").arg(seconds, 0, 'f', 2), 5000);
  Q_EMIT loadFinished();
}

void MainWindow::showDocumentCloud()
{
  source_ = document_->source();
  view_->setCloud(document_->cloud());
  start_->setVisible(!view_->hasCloud());
  retargetBrush();
  palette_->recount();
  palette_->refresh();
  clip_->refresh();
  updateTitle();
  updateColorActions();
  updateActions();
  updateStatus();
}

void MainWindow::onFailed(const QString& source, const QString& message)
{
  endLoad();
  // Non-blocking, so the window stays responsive and tests can find and close the dialog.
  showError("loadErrorDialog",
            tr("Cannot open point cloud"),
            tr("Could not open %1.").arg(QFileInfo(source).fileName()),
            message);
  Q_EMIT loadFinished();
}

void MainWindow::showError(const QString& objectName,
                           const QString& title,
                           const QString& text,
                           const QString& details)
{
  auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, this);
  box->setObjectName(objectName);
  box->setInformativeText(details);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::onCancelled(const QString& source)
{
  endLoad();
  statusBar()->showMessage(tr("Loading %1 cancelled").arg(QFileInfo(source).fileName()), 5000);
  Q_EMIT loadFinished();
}

void MainWindow::endLoad()
{
  if (progress_)
  {
    progress_->close();
    progress_->deleteLater();
    progress_ = nullptr;
  }
}

void MainWindow::updateColorActions()
{
  for (QAction* action : colorGroup_->actions())
  {
    const auto mode = static_cast<ColorMode>(action->data().toInt());
    action->setEnabled(view_->isColorModeAvailable(mode));
    action->setChecked(view_->hasCloud() && view_->colorMode() == mode);
  }
}

void MainWindow::updateTitle()
{
  QString name = QFileInfo(source_).fileName();
  if (project_->hasProject())
    name = QFileInfo(project_->projectPath()).fileName();
  setWindowTitle(name.isEmpty() ? tr("Trestle") : tr("%1[*] - Trestle").arg(name));
  setWindowModified(project_->isModified());
}

void MainWindow::updateStatus()
{
  if (!view_->hasCloud())
  {
    fileLabel_->setText(tr("No cloud - File > Open (Ctrl+O) or drop a file here"));
    countLabel_->clear();
    modeLabel_->clear();
    return;
  }
  fileLabel_->setText(QDir::toNativeSeparators(source_));
  countLabel_->setText(
    tr("%1 points").arg(QLocale().toString(static_cast<qulonglong>(view_->cloud()->size()))));
  modeLabel_->setText(tr("Colour: %1").arg(plain(colorModeTitle(view_->colorMode())).toLower()));
}

void MainWindow::choosePointBudget()
{
  bool ok = false;
  const double millions =
    QInputDialog::getDouble(this,
                            tr("Point budget"),
                            tr("Points drawn while the camera moves (millions):"),
                            static_cast<double>(view_->pointBudget()) / 1e6,
                            0.01,
                            100.0,
                            2,
                            &ok);
  if (!ok)
    return;
  view_->setPointBudget(static_cast<std::size_t>(millions * 1e6));
  QSettings().setValue("view/pointBudget", static_cast<qulonglong>(view_->pointBudget()));
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  const auto urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.front().isLocalFile())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
  const auto urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile())
    return;
  event->acceptProposedAction();
  openFile(urls.front().toLocalFile());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  const LabelHistory* history = document_->history();
  if (history && history->appliedCount() > 0 && !project_->hasProject())
  {
    const auto answer =
      QMessageBox::question(this,
                            tr("Unsaved labels"),
                            tr("%n stroke(s) are not in a project. Save them before closing?",
                               nullptr,
                               static_cast<int>(history->appliedCount())),
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                            QMessageBox::Save);
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !saveProject()))
    {
      event->ignore();
      return;
    }
  }
  saveThumbnail();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  loader_->cancel();
  jobs_->cancel();
  jobs_->waitForWorker();
  settings.setValue("brush/radius", brush_->status().radius);
  QMainWindow::closeEvent(event);
}

} // namespace trestle::gui
