#include "core/io/CloudIO.h"

#include "core/io/AsciiIO.h"
#include "core/io/LasIO.h"
#include "core/io/PcdIO.h"
#include "core/io/PlyIO.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <unistd.h>

namespace trestle
{
namespace
{
/// Rejects clouds whose coordinates are not finite: nothing downstream can use them.
void checkFinite(const PointCloud& cloud, const std::filesystem::path& file)
{
  const float* p = cloud.xyz();
  const std::size_t n = 3 * cloud.size();
  std::size_t bad = 0;
  for (std::size_t i = 0; i < n; ++i)
    bad += !std::isfinite(p[i]);
  if (bad)
    throw FileError(file, std::to_string(bad) + " coordinate value(s) are NaN or infinite");
}
} // namespace

PointCloud readCloud(const std::filesystem::path& file, const ReadOptions& options, Progress* progress)
{
  const CloudFormat format = options.format ? *options.format : detectFormat(file);
  PointCloud cloud;
  switch (format)
  {
    case CloudFormat::Ply:
      cloud = readPly(file, progress);
      break;
    case CloudFormat::Las:
      cloud = readLas(file, progress);
      break;
    case CloudFormat::Laz:
      throw FileError(file, lazNotSupportedMessage());
    case CloudFormat::Pcd:
      cloud = readPcd(file, progress);
      break;
    case CloudFormat::Ascii:
      cloud = readAscii(file, progress);
      break;
  }
  checkFinite(cloud, file);
  adoptLabelColumns(cloud);
  return cloud;
}

void writeCloud(const PointCloud& cloud, const std::filesystem::path& file, const WriteOptions& options,
  Progress* progress)
{
  std::optional<CloudFormat> format = options.format ? options.format : formatFromExtension(file);
  if (!format)
    throw FileError(file, "cannot tell the output format from the extension; name it with --format");
  if (*format == CloudFormat::Laz)
    throw FileError(file, "writing LAZ is not supported; write .las instead");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw FileError(file, "is a directory");

  // Write beside the target and rename at the end: never half a file under the real name.
  static std::atomic<unsigned> counter{ 0 };
  std::filesystem::path tmp = file;
  tmp += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  try
  {
    switch (*format)
    {
      case CloudFormat::Ply:
        writePly(cloud, tmp, options.ply, progress);
        break;
      case CloudFormat::Las:
        writeLas(cloud, tmp, progress);
        break;
      case CloudFormat::Pcd:
        writePcd(cloud, tmp, options.pcd, progress);
        break;
      case CloudFormat::Ascii:
        writeAscii(cloud, tmp, options, progress);
        break;
      case CloudFormat::Laz:
        break;
    }
    std::filesystem::rename(tmp, file);
  }
  catch (const FileError& e)
  {
    std::filesystem::remove(tmp, ec);
    // Report against the name the user gave, not the temporary.
    throw FileError(file, e.problem());
  }
  catch (...)
  {
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

} // namespace trestle
