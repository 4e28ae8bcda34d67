#pragma once
// Progress reporting and cancellation for long core operations (the CCCoreLib idea:
// a small interface the GUI adapts to a progress dialog and the CLI to a status line).

#include <atomic>
#include <string>

namespace trestle
{

/// Receives progress from a long operation and tells it whether to stop.
/// Implementations must be thread-safe: workers may call update() concurrently.
class Progress
{
public:
  virtual ~Progress() = default;
  /// Names the current stage ("Reading PLY", "Cut pursuit level 1" ...).
  virtual void setStage(const std::string& stage) { (void)stage; }
  /// Fraction of the whole operation done, in [0, 1].
  virtual void update(double fraction) { (void)fraction; }
  virtual bool isCancelRequested() const { return false; }
};

/// A Progress that maps [0, 1] of a sub-task onto [begin, end] of a parent.
class ProgressSpan final : public Progress
{
public:
  ProgressSpan(Progress* parent, double begin, double end);
  void setStage(const std::string& stage) override;
  void update(double fraction) override;
  bool isCancelRequested() const override;

private:
  Progress* parent_;
  double begin_;
  double end_;
};

/// A Progress whose cancel flag can be set from another thread; the base for GUI and CLI adapters.
class CancellableProgress : public Progress
{
public:
  void requestCancel() noexcept { cancel_.store(true, std::memory_order_relaxed); }
  bool isCancelRequested() const override { return cancel_.load(std::memory_order_relaxed); }

private:
  std::atomic<bool> cancel_{ false };
};

/// Throws Cancelled when `progress` (which may be null) asks to stop.
void throwIfCancelled(const Progress* progress);

/// Reports `fraction` to a possibly-null progress and throws Cancelled if asked to stop.
void reportProgress(Progress* progress, double fraction);

} // namespace trestle
