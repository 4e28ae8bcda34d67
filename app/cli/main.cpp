// trestle-cli: the headless side of Trestle. Every subcommand has its own --help. The same main
// builds both binaries of CommandCatalog.h: trestle-cli (TRESTLE_CLI_FRONT) hands the commands it
// does not have to trestle-cli-jobs, which has the rest.

#include "CliCommand.h"

#include "core/util/Error.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <unistd.h>

#ifdef TRESTLE_CLI_FRONT
namespace
{

bool registered(const char* name)
{
  const auto& registry = trestle::cli::commandRegistry();
  return std::any_of(registry.begin(), registry.end(), [&](const auto& e) { return e.name == name; });
}

/// trestle-cli-jobs beside this executable (a build tree) or in ../libexec/trestle (an
/// installation); empty when neither exists.
std::string jobsBinary()
{
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0)
    return {};
  self[n] = '\0';
  std::string dir(self);
  dir.erase(dir.find_last_of('/'));
  for (const std::string& candidate :
    { dir + "/trestle-cli-jobs", dir + "/../libexec/trestle/trestle-cli-jobs" })
    if (access(candidate.c_str(), X_OK) == 0)
      return candidate;
  return {};
}

/// Runs the command line in trestle-cli-jobs (same arguments, same exit code); returns only
/// when that fails.
int handOver(const char* command, char** argv)
{
  const std::string jobs = jobsBinary();
  if (jobs.empty())
  {
    std::fprintf(stderr,
      "trestle-cli %s: error: this command runs in trestle-cli-jobs, which is not installed "
      "beside trestle-cli or in ../libexec/trestle\n", command);
    return 127;
  }
  execv(jobs.c_str(), argv);
  std::fprintf(stderr, "trestle-cli %s: error: cannot run %s: %s\n", command, jobs.c_str(),
    std::strerror(errno));
  return 126;
}

} // namespace
#endif

int main(int argc, char** argv)
{
  using namespace trestle;
#ifdef TRESTLE_CLI_FRONT
  if (argc >= 2 && cli::catalogEntry(argv[1]) && !registered(argv[1]))
    return handOver(argv[1], argv);
#endif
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
#ifdef TRESTLE_CLI_FRONT
  // The commands handed over are listed too (they never reach parsing here).
  for (const cli::CatalogEntry& entry : cli::kCommandCatalog)
    if (!registered(entry.name))
      app.add_subcommand(entry.name, entry.summary);
#endif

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
