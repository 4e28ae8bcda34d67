#pragma once
// Loads a point cloud on a worker thread (trestle::readCloud or any job that builds a cloud) and
// hands the complete cloud to the GUI thread, or the error, or the news that it was cancelled.
// Progress arrives on the GUI thread through queued signals; cancel() is honoured at the
// reader's next progress report. A cloud is only delivered when it was read completely.

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>

namespace trestle
{
class PointCloud;
class Progress;
} // namespace trestle

namespace trestle::widgets
{

class CloudLoader : public QObject
{
  Q_OBJECT

public:
  /// Builds a cloud; runs on the worker thread; reports to and is cancelled through `progress`.
  using Job = std::function<PointCloud(Progress* progress)>;

  explicit CloudLoader(QObject* parent = nullptr);
  /// Cancels a load in flight and waits for the worker.
  ~CloudLoader() override;

  /// Reads `file` with trestle::readCloud. Returns false (and does nothing) while busy.
  bool start(const QString& file);
  /// Runs any job under the name `source` (in-memory clouds, tests).
  bool startJob(const QString& source, Job job);
  void cancel();
  bool isRunning() const;
  const QString& source() const { return source_; }

Q_SIGNALS:
  void progressChanged(int permille, const QString& stage);
  void loaded(const QString& source, std::shared_ptr<trestle::PointCloud> cloud);
  void failed(const QString& source, const QString& message);
  void cancelled(const QString& source);
  /// After loaded, failed or cancelled.
  void finished();

private:
  struct Outcome;
  class ProgressRelay;
  void onWorkerFinished();

  QString source_;
  std::shared_ptr<ProgressRelay> progress_;
  QFutureWatcher<std::shared_ptr<Outcome>> watcher_;
};

} // namespace trestle::widgets
