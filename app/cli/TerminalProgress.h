#pragma once
// Progress on a terminal: a one-line "stage  42%" status on stderr when it is a tty, one line per
// stage otherwise; Ctrl+C requests cancellation instead of killing the process mid-write.

#include "core/util/Progress.h"

#include <chrono>
#include <mutex>
#include <string>

namespace trestle::cli
{

class TerminalProgress final : public CancellableProgress
{
public:
  explicit TerminalProgress(bool quiet = false);
  ~TerminalProgress() override;
  void setStage(const std::string& stage) override;
  void update(double fraction) override;
  bool isCancelRequested() const override;
  /// Ends the status line.
  void finish();

private:
  bool quiet_;
  bool tty_;
  std::mutex mutex_;
  std::string stage_;
  int lastPercent_ = -1;
  std::chrono::steady_clock::time_point lastDraw_;
};

} // namespace trestle::cli
