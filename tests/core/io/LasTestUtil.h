#pragma once
// Shared by the LAS and PCD tests: temporary folders, file bytes, and an independent reading of a
// LAS file's raw integer coordinates (a few lines of struct parsing, not Trestle's reader).

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace trestle::test
{

/// A fresh folder under the system temp dir, removed with the object.
class TempDir
{
public:
  TempDir()
  {
    static std::atomic<int> counter{ 0 };
    path_ = std::filesystem::temp_directory_path() /
            ("trestle-io-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

inline std::vector<std::uint8_t> readBytes(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
}

inline void writeBytes(const std::filesystem::path& file, const std::vector<std::uint8_t>& bytes)
{
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

template<class T>
T loadLe(const std::vector<std::uint8_t>& b, std::size_t at)
{
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

template<class T>
void storeLe(std::vector<std::uint8_t>& b, std::size_t at, T v)
{
  std::memcpy(b.data() + at, &v, sizeof v);
}

/// The world coordinates stored in a LAS file: X * scale + offset for every point.
inline std::vector<std::array<double, 3>> rawLasWorld(const std::filesystem::path& file)
{
  const std::vector<std::uint8_t> b = readBytes(file);
  const auto offset = loadLe<std::uint32_t>(b, 96);
  const auto length = loadLe<std::uint16_t>(b, 105);
  std::uint64_t count = loadLe<std::uint32_t>(b, 107);
  if (b[25] >= 4 && loadLe<std::uint64_t>(b, 247) != 0)
    count = loadLe<std::uint64_t>(b, 247);
  std::vector<std::array<double, 3>> out(count);
  for (std::uint64_t i = 0; i < count; ++i)
    for (int k = 0; k < 3; ++k)
      out[i][k] =
        loadLe<std::int32_t>(b, offset + i * length + 4 * k) * loadLe<double>(b, 131 + 8 * k) +
        loadLe<double>(b, 155 + 8 * k);
  return out;
}

} // namespace trestle::test
