#pragma once
// A file being written with plain write(2) calls, so every failure (disk full, permission) turns
// into a FileError naming the file instead of a silently short file.

#include <cstddef>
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
  /// Closes the file, reporting a failure; the destructor closes silently.
  void close();

private:
  std::filesystem::path file_;
  int fd_ = -1;
};

} // namespace trestle
