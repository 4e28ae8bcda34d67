#include "core/io/CloudIO.h"

#include "core/cloud/ClassSchema.h"
#include "core/io/AsciiIO.h"
#include "core/io/LasIO.h"
#include "core/io/PcdIO.h"
#include "core/io/PlyIO.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <array>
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

bool mapLasCodesToClasses(PointCloud& cloud, const ClassSchema& schema)
{
  if (!cloud.hasLabels() || cloud.labelOrigin().name != "classification")
    return false;
  std::array<bool, 256> present{};
  const std::uint8_t* labels = cloud.labels();
  for (std::size_t i = 0, n = cloud.size(); i < n; ++i)
    present[labels[i]] = true;
  // Only a file whose every code is one of the schema's, and which uses a code that is not also
  // a plausible class id of its own, is read as the schema's codes: a raw airborne LAS (ground 2,
  // vegetation 5, ...) or a LAS that stores class ids directly stays as it is.
  bool distinctive = false;
  for (int code = 0; code < 256; ++code)
  {
    if (!present[code])
      continue;
    const std::uint8_t id = schema.idForLasCode(static_cast<std::uint8_t>(code));
    if (id == kUnlabelled && code != schema.unlabelled().lasCode)
      return false;
    distinctive |= id != kUnlabelled && id != code && !schema.find(static_cast<std::uint8_t>(code));
  }
  if (!distinctive)
    return false;
  std::array<std::uint8_t, 256> toId{};
  for (int code = 0; code < 256; ++code)
    toId[code] = schema.idForLasCode(static_cast<std::uint8_t>(code));
  std::uint8_t* out = cloud.labels();
  for (std::size_t i = 0, n = cloud.size(); i < n; ++i)
    out[i] = toId[out[i]];
  cloud.metadata()["las.class_codes"] = schema.name();
  return true;
}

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
    case CloudFormat::Laz:
      cloud = readLas(file, progress);
      break;
    case CloudFormat::Pcd:
      cloud = readPcd(file, progress);
      break;
    case CloudFormat::Ascii:
      cloud = readAscii(file, progress);
      break;
  }
  checkFinite(cloud, file);
  adoptLabelColumns(cloud);
  if (format == CloudFormat::Las || format == CloudFormat::Laz)
    mapLasCodesToClasses(cloud, ClassSchema::bridge4());
  return cloud;
}

void writeCloud(const PointCloud& cloud, const std::filesystem::path& file, const WriteOptions& options,
  Progress* progress)
{
  std::optional<CloudFormat> format = options.format ? options.format : formatFromExtension(file);
  if (!format)
    throw FileError(file, "cannot tell the output format from the extension; name it with --format");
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
        writeLaz(cloud, tmp, progress, options.lazChunkPoints);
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
