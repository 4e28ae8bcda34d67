#pragma once
// The review dock: the confusion matrix and per-class IoU of the prediction against the current
// labels, updated as the user paints (ReviewStatistics, edit by edit), the points changed per
// class, and "next most uncertain", which hands out level-1 superpoints by rising confidence.

#include "ReviewStatistics.h"
#include "UncertaintyQueue.h"

#include <QDockWidget>
#include <optional>

class QLabel;
class QPushButton;
class QTableWidget;

namespace trestle::gui
{

class AnnotationDocument;

class ReviewPanel : public QDockWidget
{
  Q_OBJECT

public:
  explicit ReviewPanel(AnnotationDocument* document, QWidget* parent = nullptr);

  const ReviewStatistics& statistics() const { return statistics_; }
  const UncertaintyQueue& queue() const { return queue_; }
  /// The matrix table (rows current labels, columns prediction, then IoU), for tests.
  QTableWidget* matrixTable() const { return matrix_; }
  QTableWidget* changedTable() const { return changed_; }
  /// The button that triggers "next most uncertain" (it runs the action given here).
  void setNextAction(QAction* action);

public Q_SLOTS:
  /// Picks the least confident unreviewed level-1 superpoint and emits superpointRequested.
  std::optional<std::uint32_t> nextUncertain();

Q_SIGNALS:
  /// The user asked to look at this level-1 superpoint.
  void superpointRequested(std::uint32_t superpoint);
  /// The figures changed (after each edit, coalesced into one refresh per event-loop turn).
  void refreshed();

private:
  void recount();
  void onEdit(LabelHistory::Event event, const LabelEdit& edit);
  void scheduleRefresh();
  void refresh();

  AnnotationDocument* document_;
  ReviewStatistics statistics_;
  UncertaintyQueue queue_;
  QTableWidget* matrix_ = nullptr;
  QTableWidget* changed_ = nullptr;
  QLabel* summary_ = nullptr;
  QPushButton* next_ = nullptr;
  bool refreshPending_ = false;
};

} // namespace trestle::gui
