#include "MainWindow.h"

#include "RecentFiles.h"

#include "core/cloud/PointCloud.h"
#include "widgets/CloudView.h"
#include "widgets/ColorMode.h"

#include <QAction>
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
  }
  return {};
}

QString plain(QString text)
{
  return text.remove('&');
}
} // namespace

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
  , view_(new widgets::CloudView(this))
  , loader_(new widgets::CloudLoader(this))
{
  setWindowTitle(tr("Trestle"));
  setCentralWidget(view_);
  setAcceptDrops(true);

  QSettings settings;
  view_->setPointBudget(settings.value("view/pointBudget",
    static_cast<qulonglong>(widgets::CloudView::kDefaultPointBudget)).toULongLong());
  view_->setPointSize(settings.value("view/pointSize", 2.0).toDouble());
  view_->setEyeDomeLighting(settings.value("view/eyeDomeLighting", true).toBool());

  createFileMenu();
  createViewMenu();
  createHelpMenu();

  fileLabel_ = new QLabel(this);
  countLabel_ = new QLabel(this);
  modeLabel_ = new QLabel(this);
  statusBar()->addWidget(fileLabel_, 1);
  statusBar()->addPermanentWidget(countLabel_);
  statusBar()->addPermanentWidget(modeLabel_);

  connect(loader_, &widgets::CloudLoader::progressChanged, this, &MainWindow::onProgress);
  connect(loader_, &widgets::CloudLoader::loaded, this, &MainWindow::onLoaded);
  connect(loader_, &widgets::CloudLoader::failed, this, &MainWindow::onFailed);
  connect(loader_, &widgets::CloudLoader::cancelled, this, &MainWindow::onCancelled);
  connect(view_, &widgets::CloudView::colorModeChanged, this, [this] {
    updateColorActions();
    updateStatus();
  });
  updateColorActions();
  updateStatus();
  restoreGeometry(settings.value("window/geometry").toByteArray());
}

MainWindow::~MainWindow() = default;

void MainWindow::createFileMenu()
{
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open..."), this, &MainWindow::showOpenDialog);
  open->setShortcut(QKeySequence::Open);
  open->setStatusTip(tr("Open a point cloud (PLY, LAS, PCD, XYZ/TXT/CSV)"));
  QMenu* recentMenu = file->addMenu(tr("Open &Recent"));
  recent_ = new RecentFiles(recentMenu, this);
  connect(recent_, &RecentFiles::openRequested, this, &MainWindow::openFile);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
}

QAction* MainWindow::addViewAction(QMenu* menu, const QString& text, const QKeySequence& key,
  const QString& tip)
{
  QAction* action = menu->addAction(text);
  action->setShortcut(key);
  action->setToolTip(tip);
  action->setStatusTip(tip);
  // Shortcuts work while the 3D view has the focus.
  action->setShortcutContext(Qt::WindowShortcut);
  return action;
}

void MainWindow::createViewMenu()
{
  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
  QMenu* colorMenu = viewMenu->addMenu(tr("&Colour by"));
  colorGroup_ = new QActionGroup(this);
  int number = 1;
  for (ColorMode mode : widgets::kAllColorModes)
  {
    QAction* action = addViewAction(colorMenu, colorModeTitle(mode),
      QKeySequence(Qt::CTRL | (Qt::Key_0 + number++)),
      tr("Colour points by %1").arg(plain(colorModeTitle(mode)).toLower()));
    action->setCheckable(true);
    action->setData(static_cast<int>(mode));
    colorGroup_->addAction(action);
    connect(action, &QAction::triggered, this, [this, mode] { view_->setColorMode(mode); });
  }

  eyeDomeAction_ = addViewAction(viewMenu, tr("&Eye-dome lighting"), Qt::Key_L,
    tr("Shade points by depth differences so edges and surfaces read without normals"));
  eyeDomeAction_->setCheckable(true);
  eyeDomeAction_->setChecked(view_->eyeDomeLighting());
  connect(eyeDomeAction_, &QAction::toggled, this, [this](bool on) {
    view_->setEyeDomeLighting(on);
    QSettings().setValue("view/eyeDomeLighting", on);
  });

  QAction* larger = addViewAction(viewMenu, tr("&Larger points"), Qt::Key_Plus,
    tr("Draw points one pixel larger"));
  larger->setShortcuts({ QKeySequence(Qt::Key_Plus), QKeySequence(Qt::Key_Equal) });
  connect(larger, &QAction::triggered, this, [this] {
    view_->setPointSize(view_->pointSize() + 1);
    QSettings().setValue("view/pointSize", view_->pointSize());
  });
  QAction* smaller = addViewAction(viewMenu, tr("&Smaller points"), Qt::Key_Minus,
    tr("Draw points one pixel smaller"));
  connect(smaller, &QAction::triggered, this, [this] {
    view_->setPointSize(view_->pointSize() - 1);
    QSettings().setValue("view/pointSize", view_->pointSize());
  });
  QAction* budget = addViewAction(viewMenu, tr("Point &budget..."), QKeySequence(),
    tr("How many points are drawn while the camera moves"));
  connect(budget, &QAction::triggered, this, &MainWindow::choosePointBudget);

  viewMenu->addSeparator();
  struct ViewEntry
  {
    QString text;
    Qt::Key key;
    StandardView view;
  };
  const ViewEntry views[] = { { tr("&Top"), Qt::Key_T, StandardView::Top },
    { tr("&Front"), Qt::Key_F, StandardView::Front }, { tr("S&ide"), Qt::Key_S, StandardView::Side },
    { tr("&Isometric"), Qt::Key_I, StandardView::Iso } };
  for (const ViewEntry& entry : views)
  {
    QAction* action = addViewAction(viewMenu, entry.text, entry.key,
      tr("Look at the whole cloud from the %1").arg(plain(entry.text).toLower()));
    const StandardView standard = entry.view;
    connect(action, &QAction::triggered, this, [this, standard] { view_->setStandardView(standard); });
  }
  QAction* reset = addViewAction(viewMenu, tr("&Reset view"), Qt::Key_R,
    tr("Frame the whole cloud, keeping the direction of view"));
  connect(reset, &QAction::triggered, this, [this] { view_->resetView(); });
}

void MainWindow::createHelpMenu()
{
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showKeyboardShortcuts);
  keys->setShortcut(QKeySequence::HelpContents);
  help->addAction(tr("&About Trestle"), this, [this] {
    QMessageBox::about(this, tr("About Trestle"),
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
  auto addRow = [table](const QString& key, const QString& action) {
    const int row = table->rowCount();
    table->insertRow(row);
    table->setItem(row, 0, new QTableWidgetItem(key));
    table->setItem(row, 1, new QTableWidgetItem(action));
  };
  std::function<void(QMenu*, const QString&)> walk = [&](QMenu* menu, const QString& prefix) {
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
  addRow(tr("Left drag"), tr("Rotate the camera"));
  addRow(tr("Middle drag / Shift+left drag"), tr("Pan"));
  addRow(tr("Wheel / right drag"), tr("Zoom"));
  addRow(tr("Ctrl+left drag"), tr("Roll"));
  table->resizeColumnsToContents();
  table->horizontalHeader()->setStretchLastSection(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
  connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
  auto* layout = new QVBoxLayout(dialog);
  layout->addWidget(table);
  layout->addWidget(buttons);
  dialog->resize(520, 480);
  dialog->open();
}

void MainWindow::showOpenDialog()
{
  QSettings settings;
  const QString file = QFileDialog::getOpenFileName(this, tr("Open point cloud"),
    settings.value("openDirectory").toString(),
    tr("Point clouds (*.ply *.las *.pcd *.xyz *.txt *.csv *.asc *.pts);;PLY (*.ply);;LAS (*.las);;"
       "PCD (*.pcd);;ASCII (*.xyz *.txt *.csv *.asc *.pts);;All files (*)"));
  if (file.isEmpty())
    return;
  settings.setValue("openDirectory", QFileInfo(file).absolutePath());
  openFile(file);
}

void MainWindow::openFile(const QString& file)
{
  if (loader_->isRunning())
  {
    statusBar()->showMessage(tr("Still loading %1").arg(loader_->source()), 4000);
    return;
  }
  beginLoad(file);
  loader_->start(file);
}

void MainWindow::openJob(const QString& source, widgets::CloudLoader::Job job)
{
  if (loader_->isRunning())
    return;
  beginLoad(source);
  loader_->startJob(source, std::move(job));
}

void MainWindow::beginLoad(const QString& source)
{
  loadStartedMs_ = QDateTime::currentMSecsSinceEpoch();
  progress_ = new QProgressDialog(tr("Loading %1").arg(QFileInfo(source).fileName()),
    tr("Cancel"), 0, 1000, this);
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
  source_ = source;
  view_->setCloud(std::move(cloud));
  if (QFileInfo::exists(source))
    recent_->add(source);
  setWindowTitle(tr("%1 - Trestle").arg(QFileInfo(source).fileName()));
  const double seconds = (QDateTime::currentMSecsSinceEpoch() - loadStartedMs_) / 1000.0;
  statusBar()->showMessage(tr("Loaded in %1 s").arg(seconds, 0, 'f', 2), 5000);
  updateColorActions();
  updateStatus();
  Q_EMIT loadFinished();
}

void MainWindow::onFailed(const QString& source, const QString& message)
{
  endLoad();
  // Non-blocking, so the window stays responsive and tests can find and close the dialog.
  auto* box = new QMessageBox(QMessageBox::Critical, tr("Cannot open point cloud"),
    tr("Could not open %1.").arg(QFileInfo(source).fileName()), QMessageBox::Ok, this);
  box->setObjectName("loadErrorDialog");
  box->setInformativeText(message);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  Q_EMIT loadFinished();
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
  countLabel_->setText(tr("%1 points").arg(QLocale().toString(
    static_cast<qulonglong>(view_->cloud()->size()))));
  modeLabel_->setText(tr("Colour: %1").arg(plain(colorModeTitle(view_->colorMode())).toLower()));
}

void MainWindow::choosePointBudget()
{
  bool ok = false;
  const double millions = QInputDialog::getDouble(this, tr("Point budget"),
    tr("Points drawn while the camera moves (millions):"),
    static_cast<double>(view_->pointBudget()) / 1e6, 0.01, 100.0, 2, &ok);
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
  QSettings().setValue("window/geometry", saveGeometry());
  loader_->cancel();
  QMainWindow::closeEvent(event);
}

} // namespace trestle::gui
