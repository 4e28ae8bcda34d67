#include "JobRunner.h"

#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace trestle::gui
{

struct JobRunner::Outcome
{
  Installer install;
  QString error;
  bool cancelled = false;
};

/// Forwards progress to the GUI thread only when the shown value (per mille) or the stage
/// changes: core loops may report millions of times and must not flood the event loop.
class JobRunner::ProgressRelay final : public CancellableProgress
{
public:
  explicit ProgressRelay(JobRunner* runner)
    : runner_(runner)
  {
  }
  void setStage(const std::string& stage) override
  {
    const QString text = QString::fromStdString(stage);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (text == stage_)
        return;
      stage_ = text;
    }
    post(lastPermille_.load(), text);
  }
  void update(double fraction) override
  {
    const int permille = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000));
    if (lastPermille_.exchange(permille) == permille)
      return;
    QString stage;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stage = stage_;
    }
    post(permille, stage);
  }

private:
  void post(int permille, const QString& stage)
  {
    QPointer<JobRunner> runner = runner_;
    QMetaObject::invokeMethod(
      runner_,
      [runner, permille, stage]
      {
        if (runner && runner->isRunning())
          Q_EMIT runner->progressChanged(permille, stage);
      },
      Qt::QueuedConnection);
  }

  JobRunner* runner_;
  std::atomic<int> lastPermille_{ -1 };
  std::mutex mutex_;
  QString stage_;
};

JobRunner::JobRunner(QObject* parent)
  : QObject(parent)
{
  connect(&watcher_,
          &QFutureWatcher<std::shared_ptr<Outcome>>::finished,
          this,
          &JobRunner::onWorkerFinished);
}

JobRunner::~JobRunner()
{
  cancel();
  watcher_.waitForFinished();
}

bool JobRunner::start(const QString& title, Work work)
{
  if (isRunning())
    return false;
  title_ = title;
  busy_ = true;
  progress_ = std::make_shared<ProgressRelay>(this);
  std::shared_ptr<ProgressRelay> progress = progress_;
  watcher_.setFuture(QtConcurrent::run(
    [work = std::move(work), progress]
    {
      auto outcome = std::make_shared<Outcome>();
      try
      {
        outcome->install = work(progress.get());
        if (progress->isCancelRequested())
          outcome->cancelled = true;
      }
      catch (const Cancelled&)
      {
        outcome->cancelled = true;
      }
      catch (const std::bad_alloc&)
      {
        outcome->error = JobRunner::tr("not enough memory for this job");
      }
      catch (const std::exception& e)
      {
        outcome->error = QString::fromStdString(e.what());
      }
      return outcome;
    }));
  Q_EMIT started(title_);
  return true;
}

void JobRunner::cancel()
{
  if (progress_)
    progress_->requestCancel();
}

bool JobRunner::isWorking() const
{
  return watcher_.isRunning();
}

void JobRunner::waitForWorker()
{
  watcher_.waitForFinished();
}

void JobRunner::onWorkerFinished()
{
  std::shared_ptr<Outcome> outcome = watcher_.result();
  progress_.reset();
  if (outcome->cancelled)
    Q_EMIT cancelled(title_);
  else if (!outcome->error.isEmpty())
    Q_EMIT failed(title_, outcome->error);
  else
  {
    try
    {
      if (outcome->install)
        outcome->install();
      Q_EMIT succeeded(title_);
    }
    catch (const std::exception& e)
    {
      Q_EMIT failed(title_, QString::fromStdString(e.what()));
    }
  }
  busy_ = false;
  Q_EMIT finished();
}

} // namespace trestle::gui
