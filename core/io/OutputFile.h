#pragma once
// A file being written with plain write(2) calls, so every failure (disk full, permission) turns
// into a FileError naming the file instead of a silently short file.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace trestle
{

class OutputFile
{
public:
  explicit OutputFile(const std::filesystem::path& file);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void write(const void* data, std::size_t size);
  void write(const std::string& text) { write(text.data(), text.size()); }
  /// Writes at an absolute offset without moving the write position; safe from several threads
  /// at once for distinct ranges (pwrite).
  void writeAt(std::uint64_t offset, const void* data, std::size_t size) const;
  /// Closes the file, reporting a failure; the destructor closes silently.
  void close();

private:
  std::filesystem::path file_;
  int fd_ = -1;
};

} // namespace trestle
