#pragma once
// Temporary folders and raw file bytes for the reader/writer tests.

#include <algorithm>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

namespace trestle::test
{

/// A fresh folder under the system temp dir, removed with the object.
class ScratchDir
{
public:
  ScratchDir()
  {
    static std::atomic<int> counter{ 0 };
    path_ = std::filesystem::temp_directory_path() /
      ("trestle-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

inline std::string fileText(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline void writeText(const std::filesystem::path& file, const std::string& bytes)
{
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Appends the raw bytes of v in the given byte order.
template <class T>
void appendBytes(std::string& out, T v, bool bigEndian)
{
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (bigEndian)
    std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

} // namespace trestle::test
