// LAS writing: the point format follows from the columns present, the labels go into the
// classification field, and every other column becomes an extra-bytes attribute so that a
// LAS -> LAS round trip keeps every column. Records are encoded in parallel, chunk by chunk.
#include "core/io/LasHeader.h"
#include "core/io/LasIO.h"
#include "core/io/LasRecordLayout.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <memory>
#include <set>

namespace trestle
{
namespace
{
constexpr std::size_t kChunkBytes = 4u << 20;

std::optional<double> metadataNumber(const PointCloud& cloud, const std::string& key)
{
  auto it = cloud.metadata().find(key);
  if (it == cloud.metadata().end())
    return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || !std::isfinite(v))
    return std::nullopt;
  return v;
}

bool hasRgb(const PointCloud& cloud)
{
  return cloud.findColumn("red") && cloud.findColumn("green") && cloud.findColumn("blue");
}

/// Largest class value that will be written, to see whether formats 0-5 (5 bits) can hold it.
double largestClass(const PointCloud& cloud)
{
  if (cloud.hasLabels())
    return *std::max_element(cloud.labels(), cloud.labels() + cloud.size());
  if (const Column* c = cloud.findColumn("classification"))
    return c->range().second;
  return 0;
}

int choosePointFormat(const PointCloud& cloud)
{
  const bool gps = cloud.findColumn("gps_time") != nullptr;
  const bool rgb = hasRgb(cloud);
  const bool nir = rgb && cloud.findColumn("nir");
  const auto previous = metadataNumber(cloud, "las.point_format");
  const bool extended = nir || (previous && *previous >= 6) ||
                        cloud.findColumn("scanner_channel") || cloud.findColumn("scan_angle") ||
                        (!cloud.empty() && largestClass(cloud) > 31);
  if (extended)
    return nir ? 8 : (rgb ? 7 : 6);
  if (gps)
    return rgb ? 3 : 1;
  return rgb ? 2 : 0;
}

struct Plan
{
  int format = 0;
  std::vector<las::EncodeSource> sources;
  std::vector<las::ExtraBytesDescriptor> extraBytes;
  std::size_t recordLength = 0;
};

las::EncodeSource fromColumn(const las::RecordField& field, const Column& c, double factor = 1.0)
{
  return las::EncodeSource{ field, c.data(), c.type(), factor };
}

Plan planRecords(const PointCloud& cloud)
{
  Plan plan;
  plan.format = choosePointFormat(cloud);
  std::set<std::string> used;
  for (const las::RecordField& f : las::standardFields(plan.format))
  {
    if (f.name == "classification" && cloud.hasLabels())
    {
      plan.sources.push_back({ f, cloud.labels(), ScalarType::UInt8, 1.0 });
      continue;
    }
    if (const Column* c = cloud.findColumn(f.name))
    {
      // LAS colours are 16-bit; 8-bit colours (PLY, PCD) are stretched to the full range.
      const bool rgb = f.name == "red" || f.name == "green" || f.name == "blue";
      const double factor = rgb && c->type() == ScalarType::UInt8 ? 257.0 : 1.0;
      plan.sources.push_back(fromColumn(f, *c, factor));
      used.insert(f.name);
      continue;
    }
    // The scan angle is a rank in whole degrees up to format 5 and in 0.006 degree steps after.
    if (f.name == "scan_angle")
      if (const Column* c = cloud.findColumn("scan_angle_rank"))
      {
        plan.sources.push_back(fromColumn(f, *c, 1.0 / 0.006));
        used.insert(c->name());
      }
    if (f.name == "scan_angle_rank")
      if (const Column* c = cloud.findColumn("scan_angle"))
      {
        plan.sources.push_back(fromColumn(f, *c, 0.006));
        used.insert(c->name());
      }
  }
  std::size_t at = las::standardRecordLength(plan.format);
  std::set<std::string> extraNames;
  auto addExtra = [&](const std::string& columnName, const void* data, ScalarType type)
  {
    las::ExtraBytesDescriptor e;
    e.dataType = las::extraBytesTypeCode(type);
    e.name = columnName.substr(0, 32);
    if (!extraNames.insert(e.name).second)
      throw Error("two columns share the name '" + e.name +
                  "' once cut to the 32 characters a LAS extra-bytes name can hold");
    const std::string key = "las.extra_bytes." + columnName;
    if (auto s = metadataNumber(cloud, key + ".scale"))
    {
      e.options |= 0x08;
      e.scale[0] = *s;
    }
    if (auto o = metadataNumber(cloud, key + ".offset"))
    {
      e.options |= 0x10;
      e.offset[0] = *o;
    }
    las::RecordField f{ e.name, type, static_cast<std::uint16_t>(std::min<std::size_t>(at, 0xffff)),
                        false,  0,    0xff };
    plan.sources.push_back({ f, data, type, 1.0 });
    plan.extraBytes.push_back(std::move(e));
    at += scalarSize(type);
  };
  for (const Column& c : cloud.columns())
    if (!used.count(c.name()) && !(c.name() == "classification" && cloud.hasLabels()))
      addExtra(c.name(), c.data(), c.type());
  if (cloud.hasPrediction() && !cloud.findColumn(cloud.predictionOrigin().name))
    addExtra(cloud.predictionOrigin().name, cloud.prediction(), ScalarType::UInt8);
  if (at > 0xffff)
    throw Error("the columns need " + std::to_string(at) +
                " bytes per point, more than the 65535 a LAS point record can hold");
  plan.recordLength = at;
  return plan;
}

std::string number(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/// Scale and offset: the ones the cloud was read with, or 1 mm around the centre of the cloud.
void chooseQuantisation(const PointCloud& cloud, const Bounds& b, las::Header& h)
{
  const char* axes = "xyz";
  for (int k = 0; k < 3; ++k)
  {
    const std::string axis(1, axes[k]);
    const auto scale = metadataNumber(cloud, "las.scale_" + axis);
    const auto offset = metadataNumber(cloud, "las.offset_" + axis);
    h.scale[k] = scale && *scale > 0 ? *scale : 0.001;
    h.offset[k] = offset ? *offset : (b.empty ? 0.0 : std::round(0.5 * (b.min[k] + b.max[k])));
    if (b.empty)
      continue;
    const double lo = std::round((b.min[k] - h.offset[k]) / h.scale[k]);
    const double hi = std::round((b.max[k] - h.offset[k]) / h.scale[k]);
    if (lo < std::numeric_limits<std::int32_t>::min() ||
        hi > std::numeric_limits<std::int32_t>::max())
      throw Error(axis + " coordinates from " + number(b.min[k]) + " to " + number(b.max[k]) +
                  " do not fit LAS's 32-bit integer coordinates with scale " + number(h.scale[k]) +
                  " and offset " + number(h.offset[k]) + " (too large a range for this scale)");
    h.min[k] = h.offset[k] + lo * h.scale[k];
    h.max[k] = h.offset[k] + hi * h.scale[k];
  }
}

void countReturns(const PointCloud& cloud, las::Header& h)
{
  const Column* c = cloud.findColumn("return_number");
  if (!c || c->type() != ScalarType::UInt8)
  {
    h.pointsByReturn[0] = cloud.size();
    return;
  }
  const std::uint8_t* r = c->as<std::uint8_t>();
  std::array<std::uint64_t, 16> counts{};
  for (std::size_t i = 0; i < cloud.size(); ++i)
    ++counts[r[i] & 15];
  for (int i = 0; i < 15; ++i)
    h.pointsByReturn[i] = counts[i + 1];
}

struct FileCloser
{
  void operator()(std::FILE* f) const noexcept { std::fclose(f); }
};

void writeAll(std::FILE* f, const void* data, std::size_t n, const std::filesystem::path& file)
{
  if (n && std::fwrite(data, 1, n, f) != n)
    throw FileError(file, std::string("could not be written: ") + std::strerror(errno));
}

las::Header makeHeader(const PointCloud& cloud, const Plan& plan)
{
  las::Header h;
  const bool extended = plan.format >= 6 || cloud.size() > 0xffffffffu;
  h.versionMajor = 1;
  h.versionMinor = extended ? 4 : 2;
  h.headerSize = static_cast<std::uint16_t>(extended ? las::kHeaderSize14 : las::kHeaderSize12);
  h.pointFormatByte = static_cast<std::uint8_t>(plan.format);
  h.recordLength = static_cast<std::uint16_t>(plan.recordLength);
  h.pointCount = cloud.size();
  const auto& m = cloud.metadata();
  auto it = m.find("las.system_identifier");
  h.systemIdentifier = it != m.end() && !it->second.empty() ? it->second : "Trestle";
  h.generatingSoftware = "Trestle";
  if (auto id = metadataNumber(cloud, "las.file_source_id"))
    h.fileSourceId = static_cast<std::uint16_t>(std::clamp(*id, 0.0, 65535.0));
  // Only the GPS-time type (bit 0) carries over: the other bits describe things not written.
  if (auto enc = metadataNumber(cloud, "las.global_encoding"))
    h.globalEncoding = static_cast<std::uint16_t>(static_cast<unsigned>(*enc) & 1u);
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  h.creationDay = static_cast<std::uint16_t>(utc.tm_yday + 1);
  h.creationYear = static_cast<std::uint16_t>(utc.tm_year + 1900);
  return h;
}
/// The coordinate-system VLRs the cloud was read with (kept in metadata as hex). Formats 6-10
/// describe their CRS in WKT only, so GeoTIFF keys are dropped there when a WKT record exists.
std::vector<las::Vlr> projectionVlrs(const PointCloud& cloud, int format)
{
  const std::string prefix = "las.vlr.LASF_Projection.";
  std::vector<las::Vlr> list;
  bool haveWkt = false;
  for (const auto& [key, value] : cloud.metadata())
  {
    if (key.compare(0, prefix.size(), prefix) != 0)
      continue;
    const unsigned long id = std::strtoul(key.c_str() + prefix.size(), nullptr, 10);
    auto payload = las::fromHex(value);
    if (!payload || id > 0xffff || payload->size() > 0xffff)
      continue;
    las::Vlr v;
    v.userId = "LASF_Projection";
    v.recordId = static_cast<std::uint16_t>(id);
    v.payload = std::move(*payload);
    haveWkt = haveWkt || v.recordId == 2112;
    list.push_back(std::move(v));
  }
  if (format >= 6 && haveWkt)
    list.erase(std::remove_if(list.begin(),
                              list.end(),
                              [](const las::Vlr& v)
                              { return v.recordId >= 34735 && v.recordId <= 34737; }),
               list.end());
  return list;
}
} // namespace

void writeLas(const PointCloud& cloud, const std::filesystem::path& file, Progress* progress)
{
  Plan plan;
  las::Header h;
  try
  {
    plan = planRecords(cloud);
    h = makeHeader(cloud, plan);
    chooseQuantisation(cloud, cloud.bounds(), h);
  }
  catch (const FileError&)
  {
    throw;
  }
  catch (const Error& e)
  {
    throw FileError(file, e.what());
  }
  countReturns(cloud, h);

  std::vector<std::uint8_t> vlrs;
  auto appendVlr = [&](const las::Vlr& v)
  {
    const std::vector<std::uint8_t> bytes = las::serializeVlr(v);
    vlrs.insert(vlrs.end(), bytes.begin(), bytes.end());
    ++h.vlrCount;
  };
  if (!plan.extraBytes.empty())
  {
    las::Vlr v;
    v.userId = las::kSpecUserId;
    v.recordId = las::kExtraBytesRecordId;
    v.description = "Extra bytes";
    v.payload = las::serializeExtraBytes(plan.extraBytes);
    if (v.payload.size() > 0xffff)
      throw FileError(file, "has too many columns for one LAS extra-bytes record");
    appendVlr(v);
  }
  for (las::Vlr& v : projectionVlrs(cloud, plan.format))
  {
    if (v.recordId == 2112 && plan.format >= 6)
      h.globalEncoding |= 1u << 4; // the coordinate system is given as WKT
    appendVlr(v);
  }
  h.pointDataOffset = static_cast<std::uint32_t>(h.headerSize + vlrs.size());

  std::unique_ptr<std::FILE, FileCloser> out(std::fopen(file.c_str(), "wb"));
  if (!out)
    throw FileError(file, std::string("cannot be created: ") + std::strerror(errno));
  const std::vector<std::uint8_t> headerBytes = las::serializeHeader(h);
  writeAll(out.get(), headerBytes.data(), headerBytes.size(), file);
  writeAll(out.get(), vlrs.data(), vlrs.size(), file);

  las::CoordinateMapping mapping;
  for (int k = 0; k < 3; ++k)
  {
    mapping.scale[k] = h.scale[k];
    mapping.shift[k] = h.offset[k] - cloud.origin()[k];
  }
  if (progress)
    progress->setStage("Writing LAS");
  const std::size_t stride = plan.recordLength;
  const std::size_t chunkPoints = std::max<std::size_t>(1, kChunkBytes / stride);
  std::vector<std::uint8_t> buffer(chunkPoints * stride);
  const std::size_t n = cloud.size();
  for (std::size_t first = 0; first < n; first += chunkPoints)
  {
    const std::size_t count = std::min(chunkPoints, n - first);
    std::memset(buffer.data(), 0, count * stride);
    parallelForBlocks(
      count,
      [&](std::size_t b, std::size_t e)
      {
        las::encodeRecords(
          buffer.data() + b * stride, e - b, stride, first + b, mapping, cloud.xyz(), plan.sources);
      },
      1 << 14);
    writeAll(out.get(), buffer.data(), count * stride, file);
    reportProgress(progress, static_cast<double>(first + count) / static_cast<double>(n));
  }
  std::FILE* f = out.release();
  if (std::fflush(f) != 0 || std::fclose(f) != 0)
    throw FileError(file, std::string("could not be written: ") + std::strerror(errno));
}

} // namespace trestle
