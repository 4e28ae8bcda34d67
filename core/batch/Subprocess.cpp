#include "core/batch/Subprocess.h"

#include "core/util/Error.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

namespace trestle::batch
{
namespace
{

std::vector<char*> cArgs(const std::vector<std::string>& argv)
{
  std::vector<char*> out;
  for (const std::string& a : argv)
    out.push_back(const_cast<char*>(a.c_str()));
  out.push_back(nullptr);
  return out;
}

/// fork + exec with stdout to `outWrite` and stderr to `errFd`; reports exec failure through a
/// close-on-exec pipe so "not found" is told apart from a program that ran and failed.
/// Returns the pid, or -1 with `why` set.
int spawn(const std::vector<std::string>& argv, int outWrite, int errFd, int closeInChild,
  std::string& why)
{
  int status[2];
  if (::pipe2(status, O_CLOEXEC) != 0)
  {
    why = std::strerror(errno);
    return -1;
  }
  std::vector<char*> args = cArgs(argv);
  const pid_t pid = ::fork();
  if (pid < 0)
  {
    why = std::strerror(errno);
    ::close(status[0]);
    ::close(status[1]);
    return -1;
  }
  if (pid == 0)
  {
    ::close(status[0]);
    if (closeInChild >= 0)
      ::close(closeInChild);
    const int devNull = ::open("/dev/null", O_RDONLY);
    if (devNull >= 0)
      ::dup2(devNull, 0);
    ::dup2(outWrite, 1);
    ::dup2(errFd, 2);
    ::execvp(args[0], args.data());
    const int e = errno;
    (void)!::write(status[1], &e, sizeof e);
    ::_exit(127);
  }
  ::close(status[1]);
  int e = 0;
  ssize_t n;
  do
    n = ::read(status[0], &e, sizeof e);
  while (n < 0 && errno == EINTR);
  ::close(status[0]);
  if (n == sizeof e)
  {
    ::waitpid(pid, nullptr, 0);
    why = e == ENOENT ? "not found" : std::strerror(e);
    return -1;
  }
  return pid;
}

CommandOutput statusOf(int status)
{
  CommandOutput r;
  r.started = true;
  if (WIFEXITED(status))
    r.exitCode = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    r.signal = WTERMSIG(status);
  return r;
}

int waitFor(int pid)
{
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  return status;
}

} // namespace

std::string CommandOutput::describe() const
{
  if (!started)
    return error.empty() ? std::string("could not be started") : error;
  if (signal)
    return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(exitCode);
}

CommandOutput runCommand(const std::vector<std::string>& argv)
{
  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0)
    throw Error(std::string("cannot make a pipe: ") + std::strerror(errno));
  std::string why;
  const int pid = spawn(argv, pipeFds[1], pipeFds[1], pipeFds[0], why);
  ::close(pipeFds[1]);
  CommandOutput r;
  if (pid < 0)
  {
    ::close(pipeFds[0]);
    r.error = why;
    return r;
  }
  std::string output;
  char buffer[4096];
  for (;;)
  {
    const ssize_t n = ::read(pipeFds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break;
    output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipeFds[0]);
  r = statusOf(waitFor(pid));
  r.output = std::move(output);
  return r;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv,
  const std::filesystem::path& stderrFile)
{
  const int err = ::open(stderrFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
  if (err < 0)
    throw FileError(stderrFile, std::string("cannot be written: ") + std::strerror(errno));
  int pipeFds[2];
  if (::pipe2(pipeFds, O_CLOEXEC) != 0)
  {
    ::close(err);
    throw Error(std::string("cannot make a pipe: ") + std::strerror(errno));
  }
  std::string why;
  pid_ = spawn(argv, pipeFds[1], err, pipeFds[0], why);
  ::close(pipeFds[1]);
  ::close(err);
  if (pid_ < 0)
  {
    ::close(pipeFds[0]);
    throw Error("cannot start " + argv.at(0) + ": " + why);
  }
  out_ = pipeFds[0];
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
  : pid_(other.pid_)
  , out_(other.out_)
{
  other.pid_ = -1;
  other.out_ = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept
{
  std::swap(pid_, other.pid_);
  std::swap(out_, other.out_);
  return *this;
}

ChildProcess::~ChildProcess()
{
  if (out_ >= 0)
    ::close(out_);
  if (pid_ > 0)
  {
    ::kill(pid_, SIGTERM);
    waitFor(pid_);
  }
}

bool ChildProcess::readAvailable(std::string& into)
{
  if (out_ < 0)
    return false;
  char buffer[4096];
  const ssize_t n = ::read(out_, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN))
    return true;
  if (n <= 0)
  {
    ::close(out_);
    out_ = -1;
    return false;
  }
  into.append(buffer, static_cast<std::size_t>(n));
  return true;
}

CommandOutput ChildProcess::wait()
{
  if (out_ >= 0)
  {
    ::close(out_);
    out_ = -1;
  }
  if (pid_ <= 0)
    return {};
  const int status = waitFor(pid_);
  pid_ = -1;
  return statusOf(status);
}

void ChildProcess::terminate()
{
  if (pid_ > 0)
    ::kill(pid_, SIGTERM);
}

} // namespace trestle::batch
