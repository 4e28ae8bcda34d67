#pragma once
// The review dock: the confusion matrix of the prediction against the current labels (counts or
// row percentages, off-diagonal cells in heat colours; a click shows only that cell's points),
// IoU per class as bars with the points changed per class, and the walk through the least
// confident level-1 superpoints (N forward, Shift+N back), updated as the user paints
// (ReviewStatistics, edit by edit).
//
// The matrix always fits the dock: columns stretch, the dock cannot get narrower than the
// matrix needs, large counts are written short ("12.3 M", exact in the tooltip).

#include "ReviewStatistics.h"
#include "UncertaintyQueue.h"

#include <QColor>
#include <QDockWidget>
#include <QVector>
#include <optional>

class QButtonGroup;
class QLabel;
class QListWidget;
class QPushButton;
class QRadioButton;
class QTableWidget;

namespace trestle::gui
{

class AnnotationDocument;
class ClassBars;

class ReviewPanel : public QDockWidget
{
  Q_OBJECT

public:
  explicit ReviewPanel(AnnotationDocument* document, QWidget* parent = nullptr);

  const ReviewStatistics& statistics() const { return statistics_; }
  const UncertaintyQueue& queue() const { return queue_; }
  /// The matrix table (rows current labels, columns prediction, the last column "other"), for
  /// tests.
  QTableWidget* matrixTable() const { return matrix_; }
  /// The IoU bars (one row per class, with the points changed).
  ClassBars* classBars() const { return bars_; }
  QListWidget* uncertainList() const { return uncertain_; }
  /// Row percentages (true) or counts in the matrix.
  void setRowPercent(bool on);
  bool rowPercent() const { return rowPercent_; }
  /// The button that triggers "next most uncertain" (it runs the action given here).
  void setNextAction(QAction* action);
  void setPreviousAction(QAction* action);
  /// The cell shown alone (class ids of truth and prediction), as the view was told.
  void setShownCell(std::optional<std::pair<std::uint8_t, std::uint8_t>> cell);
  /// The superpoints walked so far, in order, and which one is current (-1: none).
  const std::vector<std::uint32_t>& walked() const { return walked_; }
  int walkPosition() const { return walkPosition_; }

public Q_SLOTS:
  /// The next superpoint of the walk: forward again after stepping back, else the least
  /// confident unreviewed level-1 superpoint; emits superpointRequested.
  std::optional<std::uint32_t> nextUncertain();
  /// One step back along the walk.
  std::optional<std::uint32_t> previousUncertain();

Q_SIGNALS:
  /// The user asked to look at this level-1 superpoint.
  void superpointRequested(std::uint32_t superpoint);
  /// A matrix cell was clicked: show only the points labelled `truth` predicted `predicted`;
  /// nullopt: every point again (the same cell clicked twice, or "Show all points").
  void cellRequested(std::optional<std::pair<std::uint8_t, std::uint8_t>> cell);
  /// The figures changed (after each edit, coalesced into one refresh per event-loop turn).
  void refreshed();

private:
  void recount();
  void onEdit(LabelHistory::Event event, const LabelEdit& edit);
  void scheduleRefresh();
  void refresh();
  void refreshMatrix();
  void refreshWalk();
  void onCellClicked(int row, int column);
  void fitMatrix();
  void resetWalk();

  AnnotationDocument* document_;
  ReviewStatistics statistics_;
  UncertaintyQueue queue_;
  QTableWidget* matrix_ = nullptr;
  ClassBars* bars_ = nullptr;
  QLabel* summary_ = nullptr;
  QRadioButton* counts_ = nullptr;
  QRadioButton* percent_ = nullptr;
  QPushButton* showAll_ = nullptr;
  QPushButton* next_ = nullptr;
  QPushButton* previous_ = nullptr;
  QListWidget* uncertain_ = nullptr;
  bool rowPercent_ = false;
  bool refreshPending_ = false;
  std::optional<std::pair<std::uint8_t, std::uint8_t>> shownCell_;
  std::vector<std::uint32_t> walked_;
  int walkPosition_ = -1;
};

/// IoU per class as horizontal bars in the class colours, with the points changed per class.
class ClassBars : public QWidget
{
  Q_OBJECT

public:
  explicit ClassBars(QWidget* parent = nullptr);

  struct Row
  {
    QString name;
    QColor color;
    std::optional<double> iou;
    std::uint64_t changed = 0;
  };
  void setRows(QVector<Row> rows);
  const QVector<Row>& rows() const { return rows_; }
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

protected:
  void paintEvent(QPaintEvent* event) override;

private:
  QVector<Row> rows_;
};

} // namespace trestle::gui
