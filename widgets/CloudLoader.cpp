#include "widgets/CloudLoader.h"

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <QMetaObject>
#include <QPointer>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <cmath>

namespace trestle::widgets
{

struct CloudLoader::Outcome
{
  std::shared_ptr<PointCloud> cloud;
  QString error;
  bool cancelled = false;
};

/// Forwards progress from the worker to the GUI thread, only when the shown value changes
/// (readers may report millions of times).
class CloudLoader::ProgressRelay final : public CancellableProgress
{
public:
  explicit ProgressRelay(CloudLoader* loader)
    : loader_(loader)
  {
  }
  void setStage(const std::string& stage) override
  {
    QPointer<CloudLoader> loader = loader_;
    const QString text = QString::fromStdString(stage);
    const int permille = lastPermille_.load();
    QMetaObject::invokeMethod(
      loader_, [loader, text, permille] {
        if (loader)
          Q_EMIT loader->progressChanged(permille, text);
      },
      Qt::QueuedConnection);
    std::lock_guard<std::mutex> lock(stageMutex_);
    stage_ = text;
  }
  void update(double fraction) override
  {
    const int permille = static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * 1000));
    if (lastPermille_.exchange(permille) == permille)
      return;
    QString stage;
    {
      std::lock_guard<std::mutex> lock(stageMutex_);
      stage = stage_;
    }
    QPointer<CloudLoader> loader = loader_;
    QMetaObject::invokeMethod(
      loader_, [loader, permille, stage] {
        if (loader)
          Q_EMIT loader->progressChanged(permille, stage);
      },
      Qt::QueuedConnection);
  }

private:
  CloudLoader* loader_;
  std::atomic<int> lastPermille_{ -1 };
  std::mutex stageMutex_;
  QString stage_;
};

CloudLoader::CloudLoader(QObject* parent)
  : QObject(parent)
{
  qRegisterMetaType<std::shared_ptr<trestle::PointCloud>>("std::shared_ptr<trestle::PointCloud>");
  connect(&watcher_, &QFutureWatcher<std::shared_ptr<Outcome>>::finished, this,
    &CloudLoader::onWorkerFinished);
}

CloudLoader::~CloudLoader()
{
  cancel();
  watcher_.waitForFinished();
}

bool CloudLoader::start(const QString& file)
{
  const std::filesystem::path path = file.toStdString();
  return startJob(file, [path](Progress* progress) { return readCloud(path, {}, progress); });
}

bool CloudLoader::startJob(const QString& source, Job job)
{
  if (isRunning())
    return false;
  source_ = source;
  progress_ = std::make_shared<ProgressRelay>(this);
  std::shared_ptr<ProgressRelay> progress = progress_;
  watcher_.setFuture(QtConcurrent::run([job = std::move(job), progress, source] {
    auto outcome = std::make_shared<Outcome>();
    try
    {
      outcome->cloud = std::make_shared<PointCloud>(job(progress.get()));
      // A reader that stops at a cancel request without throwing has not read everything.
      if (progress->isCancelRequested())
        outcome = std::make_shared<Outcome>(Outcome{ nullptr, {}, true });
    }
    catch (const Cancelled&)
    {
      outcome->cancelled = true;
    }
    catch (const std::bad_alloc&)
    {
      outcome->error = QObject::tr("%1: not enough memory to load this cloud").arg(source);
    }
    catch (const std::exception& e)
    {
      outcome->error = QString::fromStdString(e.what());
    }
    return outcome;
  }));
  return true;
}

void CloudLoader::cancel()
{
  if (progress_)
    progress_->requestCancel();
}

bool CloudLoader::isRunning() const
{
  return watcher_.isRunning();
}

void CloudLoader::onWorkerFinished()
{
  std::shared_ptr<Outcome> outcome = watcher_.result();
  progress_.reset();
  if (outcome->cancelled)
    Q_EMIT cancelled(source_);
  else if (!outcome->error.isEmpty())
    Q_EMIT failed(source_, outcome->error);
  else if (!outcome->cloud || outcome->cloud->empty())
    Q_EMIT failed(source_, tr("%1: the file holds no points").arg(source_));
  else
    Q_EMIT loaded(source_, outcome->cloud);
  Q_EMIT finished();
}

} // namespace trestle::widgets
