#include "StartScreen.h"

#include "RecentFiles.h"
#include "core/util/DataPaths.h"

#include <QDir>
#include <QEvent>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

namespace trestle::gui
{

StartScreen::StartScreen(RecentFiles* recent, QWidget* parent)
  : QWidget(parent)
  , recent_(recent)
{
  setObjectName("startScreen");
  setAutoFillBackground(false);
  auto* outer = new QVBoxLayout(this);
  outer->addStretch(1);
  auto* column = new QWidget(this);
  column->setMaximumWidth(560);
  auto* layout = new QVBoxLayout(column);
  auto* title = new QLabel(tr("<h1>Trestle</h1><p>Annotate and review bridge point clouds, "
                              "superpoint by superpoint.</p>"),
                           column);
  title->setStyleSheet("color: #f0f0f0");
  layout->addWidget(title);
  open_ = new QPushButton(tr("Open a point cloud or project... (Ctrl+O)"), column);
  open_->setObjectName("startOpenButton");
  open_->setToolTip(tr("PLY, LAS, LAZ, PCD, XYZ/TXT/CSV or a Trestle project; dropping a file "
                       "on the window opens it too"));
  connect(open_, &QPushButton::clicked, this, &StartScreen::openDialogRequested);
  layout->addWidget(open_);
  demo_ = new QPushButton(tr("Open the demo bridge"), column);
  demo_->setObjectName("startDemoButton");
  demo_->setToolTip(tr("A simulated girder bridge with its labels, to try every tool on"));
  connect(demo_, &QPushButton::clicked, this, [this] { Q_EMIT openRequested(demoFile()); });
  layout->addWidget(demo_);
  auto* recentTitle = new QLabel(tr("<b>Recent files</b>"), column);
  recentTitle->setStyleSheet("color: #f0f0f0");
  layout->addWidget(recentTitle);
  list_ = new QListWidget(column);
  list_->setObjectName("startRecentList");
  list_->setIconSize(QSize(96, 60));
  list_->setMinimumHeight(220);
  connect(list_,
          &QListWidget::itemActivated,
          this,
          [this](QListWidgetItem* item) { Q_EMIT openRequested(item->data(Qt::UserRole).toString()); });
  connect(list_, &QListWidget::itemClicked, list_, &QListWidget::itemActivated);
  layout->addWidget(list_);
  auto* row = new QHBoxLayout();
  row->addStretch(1);
  row->addWidget(column, 3);
  row->addStretch(1);
  outer->addLayout(row);
  outer->addStretch(2);
  connect(recent_, &RecentFiles::changed, this, &StartScreen::refresh);
  if (parent)
  {
    parent->installEventFilter(this);
    setGeometry(parent->rect());
  }
  refresh();
}

QString StartScreen::demoFile()
{
  const auto found = findDataFile("demo/demo-bridge.ply");
  return found ? QString::fromStdString(found->string()) : QString();
}

void StartScreen::refresh()
{
  demo_->setEnabled(!demoFile().isEmpty());
  list_->clear();
  for (const QString& file : recent_->files())
  {
    auto* item = new QListWidgetItem(QFileInfo(file).fileName(), list_);
    item->setToolTip(QDir::toNativeSeparators(file));
    item->setData(Qt::UserRole, file);
    const QPixmap thumbnail(RecentFiles::thumbnailPath(file));
    if (!thumbnail.isNull())
      item->setIcon(QIcon(thumbnail));
  }
  if (list_->count() == 0)
  {
    auto* none = new QListWidgetItem(tr("(none yet)"), list_);
    none->setFlags(Qt::NoItemFlags);
  }
}

bool StartScreen::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == parentWidget() && event->type() == QEvent::Resize)
    setGeometry(parentWidget()->rect());
  return false;
}

void StartScreen::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  QLinearGradient gradient(0, 0, 0, height());
  gradient.setColorAt(0, QColor(13, 15, 20));
  gradient.setColorAt(1, QColor(61, 66, 79));
  painter.fillRect(rect(), gradient);
}

} // namespace trestle::gui
