#pragma once
// Runs one long core operation (partition, prediction, training) at a time on a worker thread,
// with progress and Cancel, and hands its result to the GUI thread. A job is a function that runs
// on the worker and returns the function that installs its result; the installer runs on the GUI
// thread, so results are swapped in where VTK and the document live, never from the worker.

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <functional>
#include <memory>

namespace trestle
{
class Progress;
} // namespace trestle

namespace trestle::gui
{

class JobRunner : public QObject
{
  Q_OBJECT

public:
  /// Installs a job's result; runs on the GUI thread.
  using Installer = std::function<void()>;
  /// The work; runs on the worker thread and reports to / is cancelled through `progress`.
  using Work = std::function<Installer(Progress* progress)>;

  explicit JobRunner(QObject* parent = nullptr);
  /// Cancels a job in flight and waits for its worker.
  ~JobRunner() override;

  /// Starts `work` under the user-visible `title`. Returns false (doing nothing) while busy.
  bool start(const QString& title, Work work);
  void cancel();
  /// From start() until finished() was emitted (the installer included).
  bool isRunning() const { return busy_; }
  /// True while the worker thread computes (before the installer runs).
  bool isWorking() const;
  /// Blocks until the worker has finished (the installer has not run yet then).
  void waitForWorker();
  const QString& title() const { return title_; }

Q_SIGNALS:
  void started(const QString& title);
  void progressChanged(int permille, const QString& stage);
  /// The installer ran.
  void succeeded(const QString& title);
  void failed(const QString& title, const QString& message);
  void cancelled(const QString& title);
  /// After succeeded, failed or cancelled.
  void finished();

private:
  struct Outcome;
  class ProgressRelay;
  void onWorkerFinished();

  QString title_;
  bool busy_ = false;
  std::shared_ptr<ProgressRelay> progress_;
  QFutureWatcher<std::shared_ptr<Outcome>> watcher_;
};

} // namespace trestle::gui
