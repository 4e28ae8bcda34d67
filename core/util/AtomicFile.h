#pragma once
// Writing a whole small file so that readers see either the old contents or the new, never half:
// write a temporary beside it, flush it to disk, rename it over the target.

#include <filesystem>
#include <string_view>

namespace trestle
{

/// Replaces `file` with `bytes` atomically. Throws FileError naming `file` (cannot be created,
/// disk full, cannot be renamed); on failure `file` is left as it was and no temporary remains.
void writeFileAtomically(const std::filesystem::path& file, std::string_view bytes);

} // namespace trestle
