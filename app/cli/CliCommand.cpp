#include "CliCommand.h"

namespace trestle::cli
{

std::vector<CommandEntry>& commandRegistry()
{
  static std::vector<CommandEntry> registry;
  return registry;
}

bool registerCommand(CommandEntry entry)
{
  commandRegistry().push_back(std::move(entry));
  return true;
}

} // namespace trestle::cli
