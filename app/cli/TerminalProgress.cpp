#include "TerminalProgress.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <unistd.h>

namespace trestle::cli
{
namespace
{
std::atomic<bool> gInterrupted{ false };
extern "C" void onInterrupt(int)
{
  gInterrupted.store(true);
}
} // namespace

TerminalProgress::TerminalProgress(bool quiet)
  : quiet_(quiet)
  , tty_(::isatty(STDERR_FILENO) != 0)
{
  std::signal(SIGINT, onInterrupt);
}

TerminalProgress::~TerminalProgress()
{
  finish();
  std::signal(SIGINT, SIG_DFL);
}

void TerminalProgress::setStage(const std::string& stage)
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (stage == stage_)
    return;
  if (!quiet_ && tty_ && !stage_.empty())
    std::fputc('\n', stderr);
  stage_ = stage;
  lastPercent_ = -1;
  if (!quiet_ && !tty_)
    std::fprintf(stderr, "%s\n", stage.c_str());
}

void TerminalProgress::update(double fraction)
{
  if (quiet_ || !tty_)
    return;
  std::lock_guard<std::mutex> lock(mutex_);
  const int percent = static_cast<int>(fraction * 100.0);
  const auto now = std::chrono::steady_clock::now();
  if (percent == lastPercent_ || now - lastDraw_ < std::chrono::milliseconds(100))
    return;
  lastPercent_ = percent;
  lastDraw_ = now;
  std::fprintf(stderr, "\r%-40s %3d%%", stage_.c_str(), percent);
  std::fflush(stderr);
}

bool TerminalProgress::isCancelRequested() const
{
  return gInterrupted.load() || CancellableProgress::isCancelRequested();
}

void TerminalProgress::finish()
{
  std::lock_guard<std::mutex> lock(mutex_);
  if (!quiet_ && tty_ && !stage_.empty())
    std::fputc('\n', stderr);
  stage_.clear();
}

} // namespace trestle::cli
