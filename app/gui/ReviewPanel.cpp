#include "ReviewPanel.h"

#include "AnnotationDocument.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "translations/ClassNameTranslation.h"

#include <QAction>
#include <QButtonGroup>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QRadioButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

namespace trestle::gui
{
namespace
{
/// Upcoming superpoints listed after the ones walked.
constexpr std::size_t kUpcoming = 30;

QString percent(const std::optional<double>& value)
{
  return value ? QLocale().toString(*value * 100.0, 'f', 1) + QLatin1String(" %")
               : ReviewPanel::tr("n/a");
}

/// Counts of up to five digits in full, larger ones short (exact in the tooltip): six digits do
/// not fit the matrix's columns at the dock's default width.
QString shortCount(std::uint64_t n)
{
  const QLocale locale;
  if (n < 100000) // no digit separator here: lupdate misreads a single one
    return locale.toString(static_cast<qulonglong>(n));
  if (n < 1'000'000)
    return ReviewPanel::tr("%1 k").arg(locale.toString(static_cast<qulonglong>((n + 500) / 1000)));
  if (n < 100'000'000)
    return ReviewPanel::tr("%1 M").arg(locale.toString(n / 1e6, 'f', 1));
  return ReviewPanel::tr("%1 M").arg(locale.toString(n / 1e6, 'f', 0));
}

QString plainText(QString text)
{
  text.remove(QRegularExpression(QStringLiteral("\\(&[^)]\\)")));
  return text.remove('&');
}

QTableWidgetItem* cell(const QString& text)
{
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  item->setFlags(Qt::ItemIsEnabled);
  return item;
}

/// Heat colour of a cell holding `share` of its row: the diagonal in green, mistakes in red,
/// stronger the more of the row they hold (square root, so that a few percent already show).
QColor heat(double share, bool diagonal)
{
  const double s = std::sqrt(std::clamp(share, 0.0, 1.0));
  if (diagonal)
    return QColor::fromRgbF(1.0 - 0.55 * s, 1.0 - 0.2 * s, 1.0 - 0.55 * s);
  return QColor::fromRgbF(1.0 - 0.1 * s, 1.0 - 0.75 * s, 1.0 - 0.75 * s);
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
  layout->setContentsMargins(6, 6, 6, 6);
  summary_ = new QLabel(body);
  summary_->setObjectName("reviewSummary");
  summary_->setWordWrap(true);
  layout->addWidget(summary_);

  const auto& classes = document->schema().classes();
  const int n = static_cast<int>(classes.size());
  QStringList names;
  for (const ClassInfo& c : classes)
    names << translatedClassName(c.name);

  auto* header = new QHBoxLayout();
  header->addWidget(new QLabel(tr("<b>Confusion</b> (rows: labels, columns: prediction)"), body),
                    1);
  counts_ = new QRadioButton(tr("Counts"), body);
  counts_->setObjectName("matrixCounts");
  percent_ = new QRadioButton(tr("Row %"), body);
  percent_->setObjectName("matrixRowPercent");
  percent_->setToolTip(tr("Each cell as a share of its row: where the points of a label went"));
  counts_->setChecked(true);
  auto* modes = new QButtonGroup(this);
  modes->addButton(counts_);
  modes->addButton(percent_);
  connect(percent_, &QRadioButton::toggled, this, [this](bool on) { setRowPercent(on); });
  layout->addLayout(header);
  auto* modeRow = new QHBoxLayout();
  modeRow->addWidget(counts_);
  modeRow->addWidget(percent_);
  modeRow->addStretch(1);
  showAll_ = new QPushButton(tr("Show all points"), body);
  showAll_->setObjectName("showAllCellsButton");
  showAll_->setToolTip(tr("Drop the matrix cell filter: every point is shown again"));
  showAll_->setEnabled(false);
  connect(showAll_, &QPushButton::clicked, this, [this] { Q_EMIT cellRequested(std::nullopt); });
  modeRow->addWidget(showAll_);
  layout->addLayout(modeRow);

  matrix_ = new QTableWidget(n + 1, n + 1, body);
  matrix_->setObjectName("confusionMatrix");
  matrix_->setToolTip(tr("Points by current label (rows) and prediction (columns); click a cell "
                         "to show only its points"));
  QStringList rows = names;
  rows << tr("unlabelled");
  matrix_->setVerticalHeaderLabels(rows);
  // Columns by class id (names in their tooltips) so the matrix fits a narrow dock.
  for (int c = 0; c <= n; ++c)
  {
    const QString title =
      c < n ? QString::number(classes[static_cast<std::size_t>(c)].id) : tr("other");
    auto* item = new QTableWidgetItem(title);
    item->setToolTip(c < n ? tr("predicted %1").arg(names[c])
                           : tr("predicted as no class of the schema"));
    matrix_->setHorizontalHeaderItem(c, item);
  }
  for (int r = 0; r < n; ++r)
    matrix_->verticalHeaderItem(r)->setText(
      tr("%1 %2").arg(classes[static_cast<std::size_t>(r)].id).arg(rows[r]));
  matrix_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  matrix_->setSelectionMode(QAbstractItemView::NoSelection);
  matrix_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  matrix_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  matrix_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  matrix_->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  matrix_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  matrix_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  connect(matrix_, &QTableWidget::cellClicked, this, &ReviewPanel::onCellClicked);
  layout->addWidget(matrix_);

  layout->addWidget(new QLabel(tr("<b>IoU per class</b> and points changed"), body));
  bars_ = new ClassBars(body);
  bars_->setObjectName("iouBars");
  layout->addWidget(bars_);

  layout->addWidget(new QLabel(tr("<b>Least confident superpoints</b>"), body));
  uncertain_ = new QListWidget(body);
  uncertain_->setObjectName("uncertainList");
  uncertain_->setToolTip(tr("The walk through the least confident superpoints: N goes on, "
                            "Shift+N goes back, a click flies to one"));
  connect(uncertain_,
          &QListWidget::itemActivated,
          this,
          [this](QListWidgetItem* item)
          {
            const auto superpoint = static_cast<std::uint32_t>(item->data(Qt::UserRole).toUInt());
            const int row = uncertain_->row(item);
            if (row < static_cast<int>(walked_.size()))
              walkPosition_ = row;
            else
            {
              // Jumping ahead: the walk goes on from the end with this one.
              queue_.markReviewed(superpoint);
              walked_.push_back(superpoint);
              walkPosition_ = static_cast<int>(walked_.size()) - 1;
            }
            Q_EMIT superpointRequested(superpoint);
            scheduleRefresh();
          });
  connect(uncertain_, &QListWidget::itemClicked, uncertain_, &QListWidget::itemActivated);
  layout->addWidget(uncertain_, 1);
  auto* walk = new QHBoxLayout();
  previous_ = new QPushButton(tr("Previous"), body);
  previous_->setObjectName("previousUncertainButton");
  connect(previous_, &QPushButton::clicked, this, [this] { previousUncertain(); });
  next_ = new QPushButton(tr("Next most uncertain"), body);
  next_->setObjectName("nextUncertainButton");
  next_->setToolTip(tr("Fly to the least confident superpoint not yet reviewed"));
  connect(next_, &QPushButton::clicked, this, [this] { nextUncertain(); });
  walk->addWidget(previous_);
  walk->addWidget(next_, 1);
  layout->addLayout(walk);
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
            resetWalk();
          });
  connect(document_,
          &AnnotationDocument::partitionChanged,
          this,
          [this]
          {
            queue_.clear();
            resetWalk();
          });
  connect(document_, &AnnotationDocument::labelsEdited, this, &ReviewPanel::onEdit);
  recount();
  refresh();
}

void ReviewPanel::resetWalk()
{
  walked_.clear();
  walkPosition_ = -1;
  scheduleRefresh();
}

void ReviewPanel::setRowPercent(bool on)
{
  rowPercent_ = on;
  {
    const QSignalBlocker block(percent_);
    percent_->setChecked(on);
    counts_->setChecked(!on);
  }
  refreshMatrix();
}

void ReviewPanel::setNextAction(QAction* action)
{
  next_->disconnect(this);
  connect(next_, &QPushButton::clicked, action, &QAction::trigger);
  next_->setText(tr("%1 (%2)").arg(plainText(action->text()),
                                   action->shortcut().toString(QKeySequence::NativeText)));
}

void ReviewPanel::setPreviousAction(QAction* action)
{
  previous_->disconnect(this);
  connect(previous_, &QPushButton::clicked, action, &QAction::trigger);
  previous_->setText(tr("Back (%1)").arg(action->shortcut().toString(QKeySequence::NativeText)));
  previous_->setToolTip(plainText(action->text()));
}

void ReviewPanel::setShownCell(std::optional<std::pair<std::uint8_t, std::uint8_t>> cell)
{
  shownCell_ = cell;
  showAll_->setEnabled(cell.has_value());
  refreshMatrix();
}

void ReviewPanel::onCellClicked(int row, int column)
{
  const auto& classes = document_->schema().classes();
  const int n = static_cast<int>(classes.size());
  if (!statistics_.hasPrediction() || column >= n)
    return; // "other" is no single prediction to filter by
  const std::uint8_t truth =
    row < n ? classes[static_cast<std::size_t>(row)].id : std::uint8_t(kUnlabelled);
  const std::uint8_t predicted = classes[static_cast<std::size_t>(column)].id;
  const std::pair<std::uint8_t, std::uint8_t> wanted{ truth, predicted };
  if (shownCell_ == wanted)
    Q_EMIT cellRequested(std::nullopt);
  else
    Q_EMIT cellRequested(wanted);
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
    // Edits are ascending point lists: mark every distinct level-1 superpoint met (consecutive
    // duplicates skipped).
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

void ReviewPanel::refreshMatrix()
{
  const int n = static_cast<int>(statistics_.classCount());
  const auto& classes = document_->schema().classes();
  const QLocale locale;
  for (int t = 0; t <= n; ++t)
  {
    std::uint64_t rowTotal = 0;
    for (int p = 0; p <= n; ++p)
      rowTotal += statistics_.count(t, p);
    for (int p = 0; p <= n; ++p)
    {
      const std::uint64_t count = statistics_.count(t, p);
      const double share = rowTotal ? double(count) / double(rowTotal) : 0.0;
      QTableWidgetItem* item = nullptr;
      if (!statistics_.hasPrediction())
        item = cell(QString());
      else
      {
        item = cell(rowPercent_ ? locale.toString(100.0 * share, 'f', 1) : shortCount(count));
        item->setToolTip(tr("%1 points (%2 of the row)")
                           .arg(locale.toString(static_cast<qulonglong>(count)),
                                locale.toString(100.0 * share, 'f', 1) + QLatin1String(" %")));
        if (count > 0)
        {
          item->setBackground(heat(share, t == p && t < n));
          item->setForeground(QColor(20, 20, 20));
        }
        const bool shown = shownCell_ && p < n &&
                           shownCell_->second == classes[static_cast<std::size_t>(p)].id &&
                           shownCell_->first == (t < n ? classes[static_cast<std::size_t>(t)].id
                                                       : std::uint8_t(kUnlabelled));
        if (shown)
        {
          QFont font = item->font();
          font.setBold(true);
          font.setUnderline(true);
          item->setFont(font);
        }
      }
      matrix_->setItem(t, p, item);
    }
  }
  fitMatrix();
}

void ReviewPanel::fitMatrix()
{
  // Wide enough for the widest cell text in either mode, so nothing is cut or scrolls.
  const QFontMetrics metrics(matrix_->font());
  int column = metrics.horizontalAdvance(QStringLiteral("88.8 M")) + 10;
  column = std::max(column, metrics.horizontalAdvance(tr("other")) + 12);
  const int columns = matrix_->columnCount();
  const int width = matrix_->verticalHeader()->sizeHint().width() + columns * column +
                    2 * matrix_->frameWidth();
  matrix_->setMinimumWidth(width);
  int height = matrix_->horizontalHeader()->sizeHint().height() + 2 * matrix_->frameWidth();
  for (int r = 0; r < matrix_->rowCount(); ++r)
    height += matrix_->verticalHeader()->sectionSizeHint(r);
  matrix_->setFixedHeight(height);
}

void ReviewPanel::refreshWalk()
{
  const QSignalBlocker block(uncertain_);
  uncertain_->clear();
  const auto& confidence = document_->superpointConfidence();
  auto text = [&](std::uint32_t s, bool walked)
  {
    const QString c = s < confidence.size() ? QLocale().toString(confidence[s], 'f', 2) : "?";
    return walked ? tr("Superpoint %1, confidence %2 (seen)").arg(s).arg(c)
                  : tr("Superpoint %1, confidence %2").arg(s).arg(c);
  };
  for (std::size_t k = 0; k < walked_.size(); ++k)
  {
    auto* item = new QListWidgetItem(text(walked_[k], true), uncertain_);
    item->setData(Qt::UserRole, walked_[k]);
    if (static_cast<int>(k) == walkPosition_)
    {
      QFont font = item->font();
      font.setBold(true);
      item->setFont(font);
      uncertain_->setCurrentItem(item);
    }
    else
      item->setForeground(QColor(130, 130, 130));
  }
  for (std::uint32_t s : queue_.upcoming(kUpcoming))
  {
    auto* item = new QListWidgetItem(text(s, false), uncertain_);
    item->setData(Qt::UserRole, s);
  }
  if (uncertain_->currentItem())
    uncertain_->scrollToItem(uncertain_->currentItem());
}

void ReviewPanel::refresh()
{
  refreshPending_ = false;
  refreshMatrix();
  const int n = static_cast<int>(statistics_.classCount());
  const auto& classes = document_->schema().classes();
  QVector<ClassBars::Row> rows;
  for (int t = 0; t <= n; ++t)
  {
    ClassBars::Row row;
    if (t < n)
    {
      const ClassInfo& c = classes[static_cast<std::size_t>(t)];
      row.name = translatedClassName(c.name);
      row.color = QColor(c.color[0], c.color[1], c.color[2]);
      if (statistics_.hasPrediction())
        row.iou = statistics_.iou(static_cast<std::size_t>(t));
    }
    else
    {
      row.name = tr("unlabelled");
      row.color = QColor(150, 150, 150);
    }
    row.changed = statistics_.changed(static_cast<std::size_t>(t));
    rows << row;
  }
  bars_->setRows(rows);

  const QLocale locale;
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
  next_->setEnabled(queue_.size() > queue_.reviewedCount() ||
                    walkPosition_ + 1 < static_cast<int>(walked_.size()));
  previous_->setEnabled(walkPosition_ > 0);
  refreshWalk();
  Q_EMIT refreshed();
}

std::optional<std::uint32_t> ReviewPanel::nextUncertain()
{
  std::optional<std::uint32_t> superpoint;
  if (walkPosition_ + 1 < static_cast<int>(walked_.size()))
    superpoint = walked_[static_cast<std::size_t>(++walkPosition_)];
  else if ((superpoint = queue_.next()))
  {
    walked_.push_back(*superpoint);
    walkPosition_ = static_cast<int>(walked_.size()) - 1;
  }
  if (superpoint)
    Q_EMIT superpointRequested(*superpoint);
  scheduleRefresh();
  return superpoint;
}

std::optional<std::uint32_t> ReviewPanel::previousUncertain()
{
  if (walkPosition_ <= 0)
    return std::nullopt;
  const std::uint32_t superpoint = walked_[static_cast<std::size_t>(--walkPosition_)];
  Q_EMIT superpointRequested(superpoint);
  scheduleRefresh();
  return superpoint;
}

ClassBars::ClassBars(QWidget* parent)
  : QWidget(parent)
{
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ClassBars::setRows(QVector<Row> rows)
{
  rows_ = std::move(rows);
  QStringList tips;
  for (const Row& r : rows_)
    tips << tr("%1: IoU %2, %3 points changed")
              .arg(r.name, percent(r.iou), QLocale().toString(qulonglong(r.changed)));
  setToolTip(tips.join('\n'));
  updateGeometry();
  update();
}

QSize ClassBars::sizeHint() const
{
  const QFontMetrics m(font());
  return { 260, static_cast<int>(rows_.size()) * (m.height() + 6) + 4 };
}

QSize ClassBars::minimumSizeHint() const
{
  return sizeHint();
}

void ClassBars::paintEvent(QPaintEvent*)
{
  QPainter painter(this);
  const QFontMetrics m(font());
  const int line = m.height() + 6;
  int nameWidth = 0;
  for (const Row& r : rows_)
    nameWidth = std::max(nameWidth, m.horizontalAdvance(r.name));
  const QLocale locale;
  const int changedWidth = m.horizontalAdvance(tr("%1 changed").arg(locale.toString(88888888)));
  const int barLeft = nameWidth + 8;
  const int barWidth = std::max(40, width() - barLeft - changedWidth - 8);
  int y = 2;
  for (const Row& r : rows_)
  {
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(QRect(0, y, nameWidth, line), Qt::AlignLeft | Qt::AlignVCenter, r.name);
    const QRect bar(barLeft, y + 3, barWidth, line - 6);
    painter.fillRect(bar, palette().color(QPalette::Base).darker(110));
    if (r.iou)
    {
      QRect filled = bar;
      filled.setWidth(static_cast<int>(std::lround(bar.width() * *r.iou)));
      painter.fillRect(filled, r.color);
      painter.setPen(QColor(20, 20, 20));
      painter.drawText(bar.adjusted(4, 0, -4, 0),
                       Qt::AlignLeft | Qt::AlignVCenter,
                       locale.toString(*r.iou * 100, 'f', 1) + QLatin1String(" %"));
    }
    painter.setPen(palette().color(QPalette::WindowText));
    painter.drawText(QRect(width() - changedWidth, y, changedWidth, line),
                     Qt::AlignRight | Qt::AlignVCenter,
                     tr("%1 changed").arg(locale.toString(qulonglong(r.changed))));
    y += line;
  }
}

} // namespace trestle::gui
