// trestle-cli: the headless side of Trestle. Every subcommand has its own --help.

#include "CliCommand.h"

#include "core/util/Error.h"

#include <algorithm>
#include <cstdio>
#include <exception>

int main(int argc, char** argv)
{
  using namespace trestle;
  CLI::App app{ "trestle-cli " TRESTLE_VERSION
                " - headless jobs on bridge point clouds: inspect, convert, partition, simulate, "
                "train, infer, evaluate, batch inventories.",
    "trestle-cli" };
  app.set_version_flag("--version", "trestle-cli " TRESTLE_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'trestle-cli COMMAND --help' for the options of one command.");

  auto& registry = cli::commandRegistry();
  std::sort(registry.begin(), registry.end(),
    [](const auto& a, const auto& b) { return a.order < b.order; });
  std::vector<std::pair<CLI::App*, std::unique_ptr<cli::CliCommand>>> commands;
  for (const auto& entry : registry)
  {
    CLI::App* sub = app.add_subcommand(entry.name, entry.summary);
    auto command = entry.make();
    command->setup(*sub);
    commands.emplace_back(sub, std::move(command));
  }

  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& e)
  {
    return app.exit(e);
  }

  for (auto& [sub, command] : commands)
  {
    if (!sub->parsed())
      continue;
    try
    {
      return command->run();
    }
    catch (const Cancelled&)
    {
      std::fprintf(stderr, "trestle-cli %s: cancelled\n", sub->get_name().c_str());
      return 130;
    }
    catch (const Error& e)
    {
      std::fprintf(stderr, "trestle-cli %s: error: %s\n", sub->get_name().c_str(), e.what());
      return 1;
    }
    catch (const std::bad_alloc&)
    {
      std::fprintf(stderr, "trestle-cli %s: error: out of memory\n", sub->get_name().c_str());
      return 1;
    }
    catch (const std::exception& e)
    {
      std::fprintf(stderr, "trestle-cli %s: internal error: %s\n", sub->get_name().c_str(), e.what());
      return 2;
    }
  }
  return 0;
}
