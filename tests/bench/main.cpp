// trestle-bench: performance figures, one "name: value unit" line each.

#include "BenchCommand.h"

#include "core/util/Error.h"

#include <algorithm>
#include <cstdio>

int main(int argc, char** argv)
{
  using namespace trestle::bench;
  CLI::App app{ "trestle-bench - measures Trestle's performance figures. Each subcommand prints "
                "'name: value unit' lines; medians over --repeats runs; peak memory where it "
                "matters; a reference tool in the same run where one exists.",
    "trestle-bench" };
  BenchContext context;
  context.workdir = "bench-data";
  app.add_flag("--quick", context.quick, "Small inputs for CI (seconds, not minutes)");
  app.add_option("--repeats", context.repeats, "Timed runs per figure (median reported)")
    ->check(CLI::Range(1, 100));
  app.add_option("--workdir", context.workdir, "Where generated inputs are written and cached");
  bool noReference = false;
  app.add_flag("--no-reference", noReference, "Skip the reference tools (CloudCompare ...)");
  app.require_subcommand(1);

  auto& registry = benchRegistry();
  std::sort(registry.begin(), registry.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, std::unique_ptr<BenchCommand>>> commands;
  for (const auto& entry : registry)
  {
    CLI::App* sub = app.add_subcommand(entry.name, entry.summary);
    auto command = entry.make();
    command->setup(*sub);
    commands.emplace_back(sub, std::move(command));
  }
  CLI::App* all = app.add_subcommand("all", "Run every benchmark in turn");

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e);
  }
  context.reference = !noReference;
  if (context.quick && context.repeats == 5)
    context.repeats = 3;
  std::error_code ec;
  std::filesystem::create_directories(context.workdir, ec);

  int failures = 0;
  for (auto& [sub, command] : commands)
  {
    if (!sub->parsed() && !all->parsed())
      continue;
    try
    {
      std::printf("# %s%s\n", sub->get_name().c_str(), context.quick ? " (quick)" : "");
      failures += command->run(context) != 0;
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "trestle-bench %s: error: %s\n", sub->get_name().c_str(), e.what());
      ++failures;
    }
  }
  return failures ? 1 : 0;
}
