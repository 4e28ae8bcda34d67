#include "BenchCommand.h"

namespace trestle::bench
{

std::vector<BenchEntry>& benchRegistry()
{
  static std::vector<BenchEntry> registry;
  return registry;
}

bool registerBench(BenchEntry entry)
{
  benchRegistry().push_back(std::move(entry));
  return true;
}

} // namespace trestle::bench
