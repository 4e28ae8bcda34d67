#include "core/io/CloudFormat.h"

#include "core/util/Error.h"

#include <algorithm>
#include <cstring>
#include <fstream>

namespace trestle
{
namespace
{
std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}
} // namespace

std::string formatName(CloudFormat format)
{
  switch (format)
  {
    case CloudFormat::Ply:
      return "PLY";
    case CloudFormat::Las:
      return "LAS";
    case CloudFormat::Laz:
      return "LAZ";
    case CloudFormat::Pcd:
      return "PCD";
    case CloudFormat::Ascii:
      return "ASCII";
  }
  return "?";
}

std::optional<CloudFormat> parseFormatName(const std::string& name)
{
  const std::string n = lower(name);
  if (n == "ply")
    return CloudFormat::Ply;
  if (n == "las")
    return CloudFormat::Las;
  if (n == "laz")
    return CloudFormat::Laz;
  if (n == "pcd")
    return CloudFormat::Pcd;
  if (n == "xyz" || n == "txt" || n == "csv" || n == "asc" || n == "ascii" || n == "pts")
    return CloudFormat::Ascii;
  return std::nullopt;
}

std::optional<CloudFormat> formatFromExtension(const std::filesystem::path& file)
{
  std::string ext = file.extension().string();
  if (ext.empty())
    return std::nullopt;
  return parseFormatName(ext.substr(1));
}

CloudFormat detectFormat(const std::filesystem::path& file)
{
  std::error_code ec;
  auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status))
    throw FileError(file, "no such file");
  if (std::filesystem::is_directory(status))
    throw FileError(file, "is a directory, not a point cloud file");
  // A FIFO or device would block the read below (or never end): refuse anything but a file.
  if (!std::filesystem::is_regular_file(status))
    throw FileError(file, "is not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw FileError(file, "cannot be opened for reading (permission denied?)");
  // 128 bytes reach the LAS point-format byte (offset 104).
  char head[128] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got >= 4 && std::memcmp(head, "ply", 3) == 0 && (head[3] == '\n' || head[3] == '\r'))
    return CloudFormat::Ply;
  if (got >= 4 && std::memcmp(head, "LASF", 4) == 0)
  {
    // LAS and LAZ share the signature; LAZ sets bit 7 (or 6) of the point format byte, and most
    // files are named .laz.
    auto ext = formatFromExtension(file);
    if (ext == CloudFormat::Laz)
      return CloudFormat::Laz;
    if (got > 104 && (static_cast<unsigned char>(head[104]) & 0xc0) != 0)
      return CloudFormat::Laz;
    return CloudFormat::Las;
  }
  if (got >= 6 && (std::memcmp(head, "# .PCD", 6) == 0 || std::memcmp(head, "VERSION", 7) == 0))
    return CloudFormat::Pcd;
  if (auto ext = formatFromExtension(file))
    return *ext;
  if (got == 0)
    throw FileError(file, "is empty");
  throw FileError(file,
    "is not a recognised point cloud format (expected PLY, LAS, LAZ, PCD or ASCII XYZ/TXT/CSV)");
}

} // namespace trestle
