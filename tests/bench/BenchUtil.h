#pragma once
// Timing, medians, peak memory and child-process measurement for trestle-bench.

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace trestle::bench
{

/// Prints one figure as "name: value unit" on stdout (the format compared across commits).
void report(const std::string& name, double value, const std::string& unit);

double median(std::vector<double> values);

/// Wall-clock seconds of f().
double timeSeconds(const std::function<void()>& f);

/// Runs f() `repeats` times and returns the median wall time in seconds.
double medianSeconds(int repeats, const std::function<void()>& f);

/// Resets the process's peak resident set (VmHWM) so the next peakRssBytes() covers what follows.
/// Returns false where the kernel does not allow it.
bool resetPeakRss();
/// Peak resident set of this process since start or the last reset, in bytes.
std::uint64_t peakRssBytes();
/// Current resident set in bytes.
std::uint64_t currentRssBytes();

struct ChildRun
{
  int exitCode = -1;
  double seconds = 0;
  std::uint64_t peakRssBytes = 0;
};
/// Runs a program (argv[0] looked up in PATH), stdout/stderr to /dev/null, and measures it.
ChildRun runChild(const std::vector<std::string>& argv);
/// True when `program` is found in PATH.
bool haveProgram(const std::string& program);

/// Drops nothing from the page cache; reads the file once so later timings are "from cache".
void warmPageCache(const std::string& file);

} // namespace trestle::bench
