#include "core/util/Error.h"

namespace trestle
{

Error::Error(const std::string& message)
  : std::runtime_error(message)
{
}

FileError::FileError(const std::filesystem::path& file, const std::string& problem)
  : Error(file.string() + ": " + problem)
  , file_(file)
  , problem_(problem)
{
}

Cancelled::Cancelled()
  : Error("cancelled")
{
}

} // namespace trestle
