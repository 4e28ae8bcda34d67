#include "ReviewPanel.h"

#include "AnnotationDocument.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "translations/ClassNameTranslation.h"

#include <QRegularExpression>
#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

namespace trestle::gui
{
namespace
{
QString percent(const std::optional<double>& value)
{
  return value ? QLocale().toString(*value * 100.0, 'f', 1) + QLatin1String(" %")
               : ReviewPanel::tr("n/a");
}

QTableWidgetItem* cell(const QString& text)
{
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}
} // namespace

ReviewPanel::ReviewPanel(AnnotationDocument* document, QWidget* parent)
  : QDockWidget(tr("Review"), parent)
  , document_(document)
  , statistics_(document->schema())
{
  setObjectName("reviewPanel");
  auto* body = new QWidget(this);
  auto* layout = new QVBoxLayout(body);
  summary_ = new QLabel(body);
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  const auto& classes = document->schema().classes();
  const int n = static_cast<int>(classes.size());
  QStringList names;
  for (const ClassInfo& c : classes)
    names << translatedClassName(c.name);
  QStringList rows = names;
  rows << tr("unlabelled");
  QStringList columns = names;
  columns << tr("other") << tr("IoU");

  matrix_ = new QTableWidget(n + 1, n + 2, body);
  matrix_->setObjectName("confusionMatrix");
  matrix_->setToolTip(tr("Points by current label (rows) and prediction (columns); IoU per "
                         "class of the prediction against the current labels"));
  matrix_->setVerticalHeaderLabels(rows);
  // Columns by class id (names in their tooltips) so the matrix fits a narrow dock.
  for (int c = 0; c < columns.size(); ++c)
  {
    const QString title =
      c < n ? QString::number(classes[static_cast<std::size_t>(c)].id) : columns[c];
    auto* header = new QTableWidgetItem(title);
    header->setToolTip(columns[c]);
    matrix_->setHorizontalHeaderItem(c, header);
  }
  for (int r = 0; r < n; ++r)
    matrix_->verticalHeaderItem(r)->setText(
      tr("%1 %2").arg(classes[static_cast<std::size_t>(r)].id).arg(rows[r]));
  matrix_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  matrix_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  layout->addWidget(new QLabel(tr("Confusion matrix (rows: labels, columns: prediction)"), body));
  layout->addWidget(matrix_, 2);

  changed_ = new QTableWidget(n + 1, 1, body);
  changed_->setObjectName("changedPerClass");
  changed_->setToolTip(tr("Points of each class whose label differs from the labels the "
                          "session started with"));
  changed_->setVerticalHeaderLabels(rows);
  changed_->setHorizontalHeaderLabels({ tr("Points changed") });
  changed_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  changed_->horizontalHeader()->setStretchLastSection(true);
  layout->addWidget(changed_, 1);

  next_ = new QPushButton(tr("Next most uncertain"), body);
  next_->setObjectName("nextUncertainButton");
  next_->setToolTip(tr("Fly to the least confident superpoint not yet reviewed"));
  connect(next_, &QPushButton::clicked, this, [this] { nextUncertain(); });
  layout->addWidget(next_);
  setWidget(body);

  connect(document_, &AnnotationDocument::cloudChanged, this, &ReviewPanel::recount);
  connect(document_, &AnnotationDocument::historyRestored, this, &ReviewPanel::recount);
  connect(document_,
          &AnnotationDocument::predictionChanged,
          this,
          [this]
          {
            recount();
            queue_.reset(document_->superpointConfidence());
          });
  connect(document_, &AnnotationDocument::partitionChanged, this, [this] { queue_.clear(); });
  connect(document_, &AnnotationDocument::labelsEdited, this, &ReviewPanel::onEdit);
  recount();
}

void ReviewPanel::setNextAction(QAction* action)
{
  next_->disconnect(this);
  connect(next_, &QPushButton::clicked, action, &QAction::trigger);
  next_->setText(tr("%1 (%2)").arg(action->text().remove(QRegularExpression(QStringLiteral("\\(&[^)]\\)"))).remove('&'),
                                   action->shortcut().toString(QKeySequence::NativeText)));
}

void ReviewPanel::recount()
{
  const auto& cloud = document_->cloud();
  if (!cloud)
    statistics_.reset(nullptr, nullptr, nullptr, 0);
  else
    statistics_.reset(cloud->labels(),
                      cloud->hasPrediction() ? cloud->prediction() : nullptr,
                      document_->baseLabels().data(),
                      cloud->size());
  scheduleRefresh();
}

void ReviewPanel::onEdit(LabelHistory::Event event, const LabelEdit& edit)
{
  const auto& cloud = document_->cloud();
  statistics_.apply(event,
                    edit,
                    cloud->hasPrediction() ? cloud->prediction() : nullptr,
                    document_->baseLabels().data());
  // A superpoint the user painted at level 1 or above has been looked at.
  const auto& index = document_->index();
  if (event == LabelHistory::Event::Applied && edit.level >= 1 && index && queue_.size() &&
      !edit.points.empty())
  {
    // Edits are ascending point lists: sample the first point of each level-1 run cheaply by
    // marking every distinct level-1 superpoint met (consecutive duplicates skipped).
    std::uint32_t last = UINT32_MAX;
    for (std::uint32_t p : edit.points)
    {
      const std::uint32_t s = index->superpointOf(p, 1);
      if (s != last)
        queue_.markReviewed(s);
      last = s;
    }
  }
  scheduleRefresh();
}

void ReviewPanel::scheduleRefresh()
{
  if (refreshPending_)
    return;
  refreshPending_ = true;
  QTimer::singleShot(0, this, &ReviewPanel::refresh);
}

void ReviewPanel::refresh()
{
  refreshPending_ = false;
  const int n = static_cast<int>(statistics_.classCount());
  const QLocale locale;
  for (int t = 0; t <= n; ++t)
  {
    for (int p = 0; p <= n; ++p)
      matrix_->setItem(t,
                       p,
                       cell(statistics_.hasPrediction()
                              ? locale.toString(static_cast<qulonglong>(statistics_.count(t, p)))
                              : QString()));
    matrix_->setItem(t, n + 1, cell(t < n ? percent(statistics_.iou(t)) : QString()));
    changed_->setItem(t, 0, cell(locale.toString(static_cast<qulonglong>(statistics_.changed(t)))));
  }
  QString text;
  if (!document_->hasCloud())
    text = tr("No cloud.");
  else if (!statistics_.hasPrediction())
    text = tr("No prediction yet: run Jobs > Predict to compare it with the labels.");
  else
    text = tr("mIoU %1, accuracy %2 of the labelled points.")
             .arg(percent(statistics_.meanIou()), percent(statistics_.accuracy()));
  text +=
    QLatin1Char(' ') + tr("%1 points changed.")
                         .arg(locale.toString(static_cast<qulonglong>(statistics_.changedTotal())));
  if (queue_.size())
    text += QLatin1Char(' ') +
            tr("%1 of %2 superpoints reviewed.").arg(queue_.reviewedCount()).arg(queue_.size());
  summary_->setText(text);
  next_->setEnabled(queue_.size() > queue_.reviewedCount());
  Q_EMIT refreshed();
}

std::optional<std::uint32_t> ReviewPanel::nextUncertain()
{
  const auto superpoint = queue_.next();
  if (superpoint)
    Q_EMIT superpointRequested(*superpoint);
  scheduleRefresh();
  return superpoint;
}

} // namespace trestle::gui
