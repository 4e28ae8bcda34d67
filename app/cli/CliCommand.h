#pragma once
// One trestle-cli subcommand. Each lives in its own file and registers itself with
// TRESTLE_REGISTER_COMMAND; its name, order and summary are in CommandCatalog.h.

#include "CommandCatalog.h"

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

/// Registers `Type` as the subcommand `name` of the catalog (CommandCatalog.h: its order and
/// summary are there).
#define TRESTLE_REGISTER_COMMAND(Type, name)                                                     \
  static const bool kRegistered_##Type = ::trestle::cli::registerCommand(                        \
    { name, ::trestle::cli::catalogEntry(name)->summary, ::trestle::cli::catalogEntry(name)->order, \
      [] { return std::unique_ptr<::trestle::cli::CliCommand>(new Type); } })
