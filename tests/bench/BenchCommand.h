#pragma once
// One trestle-bench subcommand. Each lives in its own file and registers itself with
// TRESTLE_REGISTER_BENCH; `trestle-bench all` runs every one in registration order.

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace trestle::bench
{

/// Options every subcommand receives.
struct BenchContext
{
  bool quick = false; ///< small sizes for CI (seconds, not minutes)
  int repeats = 5; ///< timed runs per figure; the median is reported
  std::filesystem::path workdir; ///< where generated inputs go (kept between runs as a cache)
  bool reference = true; ///< also time the reference tool (CloudCompare ...) where installed
};

class BenchCommand
{
public:
  virtual ~BenchCommand() = default;
  virtual void setup(CLI::App& app) { (void)app; }
  /// Prints "name: value unit" lines; returns non-zero when a figure could not be measured.
  virtual int run(const BenchContext& context) = 0;
};

struct BenchEntry
{
  std::string name;
  std::string summary;
  int order;
  std::function<std::unique_ptr<BenchCommand>()> make;
};

std::vector<BenchEntry>& benchRegistry();
bool registerBench(BenchEntry entry);

} // namespace trestle::bench

#define TRESTLE_REGISTER_BENCH(Type, name, order, summary)                                       \
  static const bool kRegisteredBench_##Type = ::trestle::bench::registerBench(                   \
    { name, summary, order, [] { return std::unique_ptr<::trestle::bench::BenchCommand>(new Type); } })
