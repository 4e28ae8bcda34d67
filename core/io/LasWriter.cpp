// LAS and LAZ writing: the point format follows from the columns present, the labels go into the
// classification field, and every other column becomes an extra-bytes attribute so that a
// LAS -> LAS round trip keeps every column. Records are encoded in parallel, chunk by chunk; for
// LAZ, chunks of 50,000 points are compressed in parallel and written in order, followed by the
// chunk table.
#include "core/io/LasHeader.h"
#include "core/io/LasIO.h"
#include "core/io/LasRecordLayout.h"
#include "core/io/LazEntropy.h"
#include "core/io/LazLayout.h"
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
#include <thread>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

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

/// The LASzip record: which compressor and items code the points. The version fields name the
/// LASzip release whose format the chunks follow.
las::Vlr laszipVlr(const std::vector<laz::Item>& items, int format, std::uint32_t chunk)
{
  las::Vlr v;
  v.userId = laz::kLaszipUserId;
  v.recordId = laz::kLaszipRecordId;
  v.description = "Trestle LAZ";
  std::vector<std::uint8_t>& p = v.payload;
  p.assign(34 + 6 * items.size(), 0);
  auto put16 = [&p](std::size_t at, std::uint16_t x) { std::memcpy(&p[at], &x, 2); };
  put16(0, format >= 6 ? laz::kLayeredChunked : laz::kPointwiseChunked);
  put16(2, 0); // arithmetic coder
  p[4] = 3;
  p[5] = 4;
  put16(6, 3);
  std::memcpy(&p[12], &chunk, 4);
  const std::int64_t none = -1; // no special EVLRs
  std::memcpy(&p[16], &none, 8);
  std::memcpy(&p[24], &none, 8);
  put16(32, static_cast<std::uint16_t>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i)
  {
    put16(34 + 6 * i, items[i].type);
    put16(36 + 6 * i, items[i].size);
    put16(38 + 6 * i, items[i].version);
  }
  return v;
}

/// Chunks of records, compressed in parallel a batch at a time and written in order, then the
/// chunk table; the 8 bytes at the start of the point data point to the table.
void writeLazPoints(const PointCloud& cloud,
                    const Plan& plan,
                    const las::CoordinateMapping& mapping,
                    const std::vector<laz::Item>& items,
                    std::uint32_t chunkPoints,
                    std::uint64_t pointDataOffset,
                    std::FILE* f,
                    const std::filesystem::path& file,
                    Progress* progress)
{
  if (progress)
    progress->setStage("Writing LAZ");
  const std::int64_t placeholder = -1;
  writeAll(f, &placeholder, 8, file);
  struct Worker
  {
    explicit Worker(const std::vector<laz::Item>& list)
      : encoder(list)
    {
    }
    laz::ChunkEncoder encoder;
    std::vector<std::uint8_t> records;
  };
  tbb::enumerable_thread_specific<std::unique_ptr<Worker>> workers;
  const std::size_t n = cloud.size();
  const std::size_t stride = plan.recordLength;
  const std::size_t chunks = (n + chunkPoints - 1) / chunkPoints;
  const std::size_t batch = 4 * std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::vector<std::uint8_t>> encoded(batch);
  std::vector<std::uint32_t> sizes;
  sizes.reserve(chunks);
  for (std::size_t b0 = 0; b0 < chunks; b0 += batch)
  {
    const std::size_t b1 = std::min(chunks, b0 + batch);
    tbb::parallel_for(std::size_t{ b0 }, b1,
                      [&](std::size_t c)
                      {
                        auto& w = workers.local();
                        if (!w)
                          w = std::make_unique<Worker>(items);
                        const std::size_t first = c * chunkPoints;
                        const std::size_t count = std::min<std::size_t>(chunkPoints, n - first);
                        w->records.assign(count * stride, 0);
                        las::encodeRecords(w->records.data(), count, stride, first, mapping,
                                           cloud.xyz(), plan.sources);
                        w->encoder.encode(w->records.data(), count, stride, encoded[c - b0]);
                      });
    for (std::size_t c = b0; c < b1; ++c)
    {
      const auto& bytes = encoded[c - b0];
      if (bytes.size() > 0xffffffffu)
        throw FileError(file, "has a compressed chunk larger than 4 GB");
      writeAll(f, bytes.data(), bytes.size(), file);
      sizes.push_back(static_cast<std::uint32_t>(bytes.size()));
    }
    reportProgress(progress, static_cast<double>(b1) / static_cast<double>(chunks));
  }
  // The chunk table: version 0, the count, then each chunk's byte size coded against the last.
  const off_t tableStart = ::ftello(f);
  if (tableStart < 0)
    throw FileError(file, std::string("could not be written: ") + std::strerror(errno));
  const std::uint32_t head[2] = { 0, static_cast<std::uint32_t>(chunks) };
  writeAll(f, head, 8, file);
  std::vector<std::uint8_t> table;
  laz::ArithmeticEncoder enc;
  enc.init(table);
  laz::IntegerCoder ic(32, 2);
  ic.init();
  std::int32_t last = 0;
  for (const std::uint32_t size : sizes)
  {
    ic.compress(enc, last, static_cast<std::int32_t>(size), 1);
    last = static_cast<std::int32_t>(size);
  }
  enc.done();
  writeAll(f, table.data(), table.size(), file);
  const std::int64_t where = tableStart;
  if (::fseeko(f, static_cast<off_t>(pointDataOffset), SEEK_SET) != 0)
    throw FileError(file, std::string("could not be written: ") + std::strerror(errno));
  writeAll(f, &where, 8, file);
}

/// Plain LAS, or LAZ in chunks of `lazChunk` points when that is not 0.
void writeLasFile(const PointCloud& cloud,
                  const std::filesystem::path& file,
                  Progress* progress,
                  std::uint32_t lazChunk)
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
  std::vector<laz::Item> items;
  const bool compress = lazChunk > 0;
  if (compress)
  {
    items = laz::itemsForPointFormat(plan.format,
                                     plan.recordLength - las::standardRecordLength(plan.format));
    appendVlr(laszipVlr(items, plan.format, lazChunk));
    h.pointFormatByte |= 0x80;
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
  if (compress)
  {
    writeLazPoints(cloud, plan, mapping, items, lazChunk, h.pointDataOffset, out.get(), file, progress);
    std::FILE* f = out.release();
    if (std::fflush(f) != 0 || std::fclose(f) != 0)
      throw FileError(file, std::string("could not be written: ") + std::strerror(errno));
    return;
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

} // namespace

void writeLas(const PointCloud& cloud, const std::filesystem::path& file, Progress* progress)
{
  writeLasFile(cloud, file, progress, 0);
}

void writeLaz(const PointCloud& cloud,
              const std::filesystem::path& file,
              Progress* progress,
              std::uint32_t chunkPoints)
{
  if (chunkPoints == 0)
    throw FileError(file, "cannot be written with LAZ chunks of 0 points");
  writeLasFile(cloud, file, progress, chunkPoints);
}

} // namespace trestle
