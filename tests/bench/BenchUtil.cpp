#include "BenchUtil.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace trestle::bench
{

void report(const std::string& name, double value, const std::string& unit)
{
  std::printf("%s: %.6g %s\n", name.c_str(), value, unit.c_str());
  std::fflush(stdout);
}

double median(std::vector<double> v)
{
  if (v.empty())
    return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double timeSeconds(const std::function<void()>& f)
{
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double medianSeconds(int repeats, const std::function<void()>& f)
{
  std::vector<double> t;
  for (int i = 0; i < std::max(1, repeats); ++i)
    t.push_back(timeSeconds(f));
  return median(t);
}

namespace
{
std::uint64_t statusField(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k(key);
  while (std::getline(in, line))
    if (line.compare(0, k.size(), k) == 0)
    {
      std::istringstream ss(line.substr(k.size() + 1));
      std::uint64_t kb = 0;
      ss >> kb;
      return kb * 1024;
    }
  return 0;
}
} // namespace

bool resetPeakRss()
{
  std::ofstream out("/proc/self/clear_refs");
  if (!out)
    return false;
  out << "5";
  return static_cast<bool>(out);
}

std::uint64_t peakRssBytes()
{
  return statusField("VmHWM:");
}

std::uint64_t currentRssBytes()
{
  return statusField("VmRSS:");
}

bool haveProgram(const std::string& program)
{
  const char* path = std::getenv("PATH");
  if (!path)
    return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (::access((dir + "/" + program).c_str(), X_OK) == 0)
      return true;
  return false;
}

ChildRun runChild(const std::vector<std::string>& argv)
{
  ChildRun r;
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  if (posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ) != 0)
  {
    posix_spawn_file_actions_destroy(&actions);
    return r;
  }
  int status = 0;
  struct rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.peakRssBytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
  posix_spawn_file_actions_destroy(&actions);
  return r;
}

void warmPageCache(const std::string& file)
{
  std::FILE* f = std::fopen(file.c_str(), "rb");
  if (!f)
    return;
  static char buffer[1 << 20];
  while (std::fread(buffer, 1, sizeof buffer, f) == sizeof buffer)
  {
  }
  std::fclose(f);
}

} // namespace trestle::bench
