#pragma once
// One trestle-cli subcommand. Each lives in its own file and registers itself with
// TRESTLE_REGISTER_COMMAND, so adding a subcommand touches no shared file but CMakeLists.txt.

#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace trestle::cli
{

class CliCommand
{
public:
  virtual ~CliCommand() = default;
  /// Declares the subcommand's options on `app` (already named and described).
  virtual void setup(CLI::App& app) = 0;
  /// Runs after parsing; returns the process exit code. Errors are thrown as trestle::Error.
  virtual int run() = 0;
};

struct CommandEntry
{
  std::string name;
  std::string summary;
  int order; ///< position in --help
  std::function<std::unique_ptr<CliCommand>()> make;
};

std::vector<CommandEntry>& commandRegistry();
bool registerCommand(CommandEntry entry);

} // namespace trestle::cli

#define TRESTLE_REGISTER_COMMAND(Type, name, order, summary)                                     \
  static const bool kRegistered_##Type = ::trestle::cli::registerCommand(                        \
    { name, summary, order, [] { return std::unique_ptr<::trestle::cli::CliCommand>(new Type); } })
