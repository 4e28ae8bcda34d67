// trestle-load-probe FILE: loads one cloud with readCloud in a process that links only the I/O
// library, so its peak resident set is the reader's own cost (trestle-bench itself carries
// LibTorch and the rest of core, ~200 MB before it reads a byte). Prints
// "points column_bytes seconds peak_rss_bytes" on one line.
#include "core/io/CloudIO.h"
#include "core/util/Error.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

namespace
{
unsigned long long peakRss()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0)
      return std::stoull(line.substr(6)) * 1024ull;
  return 0;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc != 2)
  {
    std::fprintf(stderr, "usage: trestle-load-probe FILE\n");
    return 2;
  }
  try
  {
    const auto t0 = std::chrono::steady_clock::now();
    const trestle::PointCloud cloud = trestle::readCloud(argv[1]);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%zu %zu %.6f %llu\n", cloud.size(), cloud.columnBytes(), s, peakRss());
    return 0;
  }
  catch (const trestle::Error& e)
  {
    std::fprintf(stderr, "trestle-load-probe: %s\n", e.what());
    return 1;
  }
}
