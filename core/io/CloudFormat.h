#pragma once
// The point cloud file formats Trestle reads and writes, and how a file's format is recognised.

#include <filesystem>
#include <optional>
#include <string>

namespace trestle
{

enum class CloudFormat
{
  Ply,
  Las,
  Laz, ///< LASzip-compressed LAS, read by the LAS reader
  Pcd,
  Ascii ///< xyz, txt, csv, asc, pts
};

std::string formatName(CloudFormat format);
/// "ply", "las", "laz", "pcd", "xyz"/"txt"/"csv"/"asc"/"ascii"; nullopt for anything else.
std::optional<CloudFormat> parseFormatName(const std::string& name);
std::optional<CloudFormat> formatFromExtension(const std::filesystem::path& file);
/// Looks at the first bytes (ply, LASF, PCD header) and falls back on the extension.
/// Throws FileError when the file is missing, a directory, unreadable or of no known format.
CloudFormat detectFormat(const std::filesystem::path& file);

} // namespace trestle
