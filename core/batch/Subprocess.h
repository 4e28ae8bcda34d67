#pragma once
// Starting other programs (POSIX fork/exec, no shell): the batch's bridge processes and the Slurm
// commands. A program that cannot be started is reported as such, not as a failed run.

#include <filesystem>
#include <string>
#include <vector>

namespace trestle::batch
{

struct CommandOutput
{
  bool started = false; ///< false: not found / not executable (see `error`)
  int exitCode = -1; ///< when it exited
  int signal = 0; ///< when a signal ended it
  std::string output; ///< stdout and stderr, interleaved
  std::string error; ///< why it did not start

  bool succeeded() const { return started && signal == 0 && exitCode == 0; }
  /// "exit code 3", "killed by signal 9 (Killed)", "not found".
  std::string describe() const;
};

/// Runs argv[0] (searched in PATH) to its end and returns what it printed.
CommandOutput runCommand(const std::vector<std::string>& argv);

/// A running child whose stdout is a pipe the parent reads and whose stderr goes to a file.
class ChildProcess
{
public:
  ChildProcess() = default;
  /// Starts argv; throws Error when it cannot be started (naming the program and why).
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& stderrFile);
  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&& other) noexcept;
  ~ChildProcess();

  int stdoutFd() const noexcept { return out_; }
  /// Reads what is available after poll() said so; false at end of file.
  bool readAvailable(std::string& into);
  /// Waits for the end; returns the exit status as CommandOutput (output empty).
  CommandOutput wait();
  /// Sends SIGTERM (for cancellation).
  void terminate();

private:
  int pid_ = -1;
  int out_ = -1;
};

} // namespace trestle::batch
