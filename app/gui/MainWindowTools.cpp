// MainWindow, the tools half: the class palette and brush toolbars, clipping (and keeping the
// clip with the project), the legend and axes overlays, and the review panel's walk and cell
// filter. Assembly only: the logic is in widgets/ (ClassPalette, ClipActions, CloudView) and
// ReviewPanel.

#include "AnnotationDocument.h"
#include "MainWindow.h"
#include "ProjectController.h"
#include "ReviewPanel.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/ClipRegion.h"
#include "widgets/BrushTool.h"
#include "widgets/ClassPalette.h"
#include "widgets/ClassVisibilityActions.h"
#include "widgets/ClipActions.h"
#include "widgets/CloudView.h"

#include "RecentFiles.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QOpenGLWidget>
#include <QToolBar>
#include <QSettings>
#include <QStatusBar>

namespace trestle::gui
{

void MainWindow::createToolBars()
{
  visibility_ = new widgets::ClassVisibilityActions(view_, this);
  visibility_->setSchema(document_->schema());
  palette_ = new widgets::ClassPalette(view_, brush_, visibility_, this);
  palette_->setOrientation(Qt::Vertical);
  addToolBar(Qt::LeftToolBarArea, palette_);
  brushBar_ = new widgets::BrushBar(brush_, this);
  addToolBar(Qt::TopToolBarArea, brushBar_);
  clip_ = new widgets::ClipActions(view_, this);
}

void MainWindow::createClipMenu(QMenu* menu)
{
  const QList<QAction*> actions = clip_->actions();
  for (int k = 0; k < actions.size(); ++k)
  {
    if (k == 4)
      menu->addSeparator();
    menu->addAction(actions[k]);
  }
}

void MainWindow::createOverlayActions(QMenu* menu)
{
  QSettings settings;
  QAction* legend = addAction(menu,
                              "actionLegend",
                              tr("Le&gend"),
                              Qt::Key_F9,
                              tr("Show what the colours of the current mode mean"));
  legend->setCheckable(true);
  legend->setChecked(settings.value("view/legend", true).toBool());
  view_->setLegendVisible(legend->isChecked());
  connect(legend,
          &QAction::toggled,
          this,
          [this](bool on)
          {
            view_->setLegendVisible(on);
            QSettings().setValue("view/legend", on);
          });
  QAction* axes = addAction(menu,
                            "actionAxesMarker",
                            tr("&Orientation gizmo"),
                            QKeySequence(Qt::SHIFT | Qt::Key_F9),
                            tr("Show the axes in a corner of the view; click an axis to look "
                               "along it, drag to turn the camera"));
  axes->setCheckable(true);
  axes->setChecked(settings.value("view/axesMarker", true).toBool());
  view_->setOrientationMarkerVisible(axes->isChecked());
  connect(axes,
          &QAction::toggled,
          this,
          [this](bool on)
          {
            view_->setOrientationMarkerVisible(on);
            QSettings().setValue("view/axesMarker", on);
          });
  QMenu* bars = menu->addMenu(tr("&Toolbars"));
  struct Bar
  {
    QToolBar* bar;
    const char* name;
    QKeySequence key;
    QString tip;
  };
  const Bar entries[] = {
    { palette_, "actionShowClassPalette", QKeySequence(Qt::CTRL | Qt::Key_F9),
      tr("Show or hide the class palette") },
    { brushBar_, "actionShowBrushBar", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F9),
      tr("Show or hide the brush toolbar (level, mode, radius)") },
  };
  for (const Bar& entry : entries)
  {
    QAction* toggle = entry.bar->toggleViewAction();
    toggle->setObjectName(QString::fromLatin1(entry.name));
    toggle->setShortcut(entry.key);
    toggle->setShortcutContext(Qt::WindowShortcut);
    toggle->setToolTip(entry.tip);
    toggle->setStatusTip(entry.tip);
    bars->addAction(toggle);
  }
}

void MainWindow::connectTools()
{
  // Live point counts of the palette.
  connect(document_,
          &AnnotationDocument::labelsEdited,
          this,
          [this](LabelHistory::Event event, const LabelEdit& edit)
          { palette_->applyEdit(edit, event != LabelHistory::Event::Undone); });
  connect(document_, &AnnotationDocument::historyRestored, palette_, &widgets::ClassPalette::recount);
  connect(view_, &widgets::CloudView::clipRegionChanged, this,
          [this]
          {
            clip_->refresh();
            palette_->refresh();
            if (view_->hasCloud())
              project_->setClipState(view_->clipRegion().toText(view_->cloud()->origin()));
          });
  connect(review_,
          &ReviewPanel::cellRequested,
          this,
          [this](std::optional<std::pair<std::uint8_t, std::uint8_t>> cell)
          {
            if (cell)
              view_->setCellFilter(widgets::CloudView::Cell{ cell->first, cell->second });
            else
              view_->setCellFilter(std::nullopt);
          });
  connect(view_,
          &widgets::CloudView::cellFilterChanged,
          this,
          [this]
          {
            const auto cell = view_->cellFilter();
            if (!cell)
            {
              review_->setShownCell(std::nullopt);
              statusBar()->showMessage(tr("Every point shown"), 3000);
              return;
            }
            review_->setShownCell(std::make_pair(cell->truth, cell->predicted));
            const auto& schema = document_->schema();
            statusBar()->showMessage(
              tr("Showing only points labelled %1 and predicted %2 (Alt+M shows all)")
                .arg(QString::fromStdString(schema.label(cell->truth)),
                     QString::fromStdString(schema.label(cell->predicted))),
              8000);
          });
}

void MainWindow::applyProjectClip(const std::string& text)
{
  if (!view_->hasCloud() || text.empty())
    return;
  try
  {
    view_->setClipRegion(ClipRegion::fromText(text, view_->cloud()->origin()));
  }
  catch (const std::exception& e)
  {
    statusBar()->showMessage(tr("The project's clip region was not restored: %1")
                               .arg(QString::fromUtf8(e.what())),
                             8000);
  }
}

void MainWindow::saveThumbnail()
{
  const QString file = project_->hasProject() ? project_->projectPath() : source_;
  auto* gl = qobject_cast<QOpenGLWidget*>(view_->renderWidget());
  if (!view_->hasCloud() || !gl || !QFileInfo(file).isFile())
    return;
  // The last frame as it is (no new one is drawn).
  const QImage frame = gl->grabFramebuffer();
  if (frame.isNull())
    return;
  const QString path = RecentFiles::thumbnailPath(file);
  QDir().mkpath(QFileInfo(path).absolutePath());
  frame.scaled(192, 120, Qt::KeepAspectRatioByExpanding, Qt::SmoothTransformation).save(path);
}

void MainWindow::previousUncertain()
{
  if (!review_->previousUncertain())
    statusBar()->showMessage(tr("This is the first superpoint of the walk"), 4000);
}

} // namespace trestle::gui
