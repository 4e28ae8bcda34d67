#include "JobProgressWidget.h"

#include "JobRunner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace trestle::gui
{

JobProgressWidget::JobProgressWidget(JobRunner* runner, QWidget* parent)
  : QWidget(parent)
  , runner_(runner)
  , label_(new QLabel(this))
  , bar_(new QProgressBar(this))
  , cancel_(new QToolButton(this))
{
  setObjectName("jobProgress");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(label_);
  layout->addWidget(bar_);
  layout->addWidget(cancel_);
  bar_->setRange(0, 1000);
  bar_->setMaximumWidth(180);
  bar_->setTextVisible(false);
  cancel_->setObjectName("jobCancelButton");
  cancel_->setText(tr("Cancel"));
  cancel_->setToolTip(tr("Stop the running job; nothing it computed so far is kept"));
  connect(cancel_, &QToolButton::clicked, runner_, &JobRunner::cancel);
  connect(runner_,
          &JobRunner::started,
          this,
          [this](const QString& title)
          {
            label_->setText(title);
            bar_->setValue(0);
            cancel_->setEnabled(true);
            show();
          });
  connect(runner_,
          &JobRunner::progressChanged,
          this,
          [this](int permille, const QString& stage)
          {
            bar_->setValue(std::max(0, permille));
            if (!stage.isEmpty())
              label_->setText(tr("%1: %2").arg(runner_->title(), stage));
          });
  connect(cancel_,
          &QToolButton::clicked,
          this,
          [this]
          {
            cancel_->setEnabled(false);
            label_->setText(tr("Cancelling %1...").arg(runner_->title()));
          });
  connect(runner_, &JobRunner::finished, this, &QWidget::hide);
  hide();
}

} // namespace trestle::gui
