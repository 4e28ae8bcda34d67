#pragma once
// The job indicator of the status bar: what runs, a progress bar and a Cancel button, shown only
// while a JobRunner job runs. Not modal: the user keeps looking around (and the review panel
// keeps working) while a partition or a prediction runs.

#include <QWidget>

class QLabel;
class QProgressBar;
class QToolButton;

namespace trestle::gui
{

class JobRunner;

class JobProgressWidget : public QWidget
{
  Q_OBJECT

public:
  explicit JobProgressWidget(JobRunner* runner, QWidget* parent = nullptr);
  QToolButton* cancelButton() const { return cancel_; }
  QProgressBar* bar() const { return bar_; }

private:
  JobRunner* runner_;
  QLabel* label_;
  QProgressBar* bar_;
  QToolButton* cancel_;
};

} // namespace trestle::gui
