// LAS and LAZ reading: header and VLRs are checked first, then the point records are streamed in
// chunks of a few MB (pread into a per-thread buffer, never the whole file) and decoded in parallel
// straight into the cloud's columns. LAZ chunks are decoded (LazChunk.cpp) into a per-thread
// buffer of records first, then take the same path. The writer is in LasWriter.cpp.
#include "core/io/LasIO.h"

#include "core/io/LasHeader.h"
#include "core/io/LasRecordLayout.h"
#include "core/io/LazLayout.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <mutex>
#include <optional>
#include <sys/mman.h>
#include <sys/stat.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <unistd.h>
#include <unordered_set>

namespace trestle
{
namespace
{
constexpr std::size_t kChunkBytes = 4u << 20;
constexpr std::size_t kDecodeBlockBytes = 32u << 10;
/// More attributes than any real survey carries; bounds the work a hostile header can ask for.
constexpr std::size_t kMaxFields = 1024;

/// Where the bytes come from: a file read with pread, or a buffer in memory (the fuzz target).
class ByteSource
{
public:
  virtual ~ByteSource() = default;
  virtual std::uint64_t size() const = 0;
  /// `n` bytes at `offset`, either in place or copied into `scratch`. Throws las::Invalid when the
  /// bytes are not all there.
  virtual const std::uint8_t* view(std::uint64_t offset,
                                   std::size_t n,
                                   std::vector<std::uint8_t>& scratch) const = 0;
};

class MemorySource final : public ByteSource
{
public:
  MemorySource(const void* data, std::size_t size)
    : data_(static_cast<const std::uint8_t*>(data))
    , size_(size)
  {
  }
  std::uint64_t size() const override { return size_; }
  const std::uint8_t* view(std::uint64_t offset,
                           std::size_t n,
                           std::vector<std::uint8_t>&) const override
  {
    if (offset > size_ || n > size_ - offset)
      throw las::Invalid("ends before the data its header describes");
    return data_ + offset;
  }

private:
  const std::uint8_t* data_;
  std::size_t size_;
};

class FileSource final : public ByteSource
{
public:
  explicit FileSource(const std::filesystem::path& file)
  {
    fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0)
      throw FileError(file, std::string("cannot be opened: ") + std::strerror(errno));
    struct stat st;
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode))
    {
      ::close(fd_);
      throw FileError(file, "is not a regular file");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
    ::posix_fadvise(fd_, 0, 0, POSIX_FADV_SEQUENTIAL);
  }
  ~FileSource() override { ::close(fd_); }
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  std::uint64_t size() const override { return size_; }
  const std::uint8_t* view(std::uint64_t offset,
                           std::size_t n,
                           std::vector<std::uint8_t>& scratch) const override
  {
    if (offset > size_ || n > size_ - offset)
      throw las::Invalid("ends before the data its header describes");
    if (scratch.size() < n)
      scratch.resize(n);
    std::size_t done = 0;
    while (done < n)
    {
      const ssize_t got =
        ::pread(fd_, scratch.data() + done, n - done, static_cast<off_t>(offset + done));
      if (got < 0 && errno == EINTR)
        continue;
      if (got < 0)
        throw las::Invalid(std::string("could not be read: ") + std::strerror(errno));
      if (got == 0)
        throw las::Invalid("ended while it was being read (truncated while open?)");
      done += static_cast<std::size_t>(got);
    }
    return scratch.data();
  }

private:
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

/// Asks for transparent huge pages on a fresh column: first-touch page faults on 4 KB pages are a
/// large part of a load's time here, and 2 MB pages cut their number by 512.
void adviseHugePages(void* data, std::size_t bytes)
{
  constexpr std::uintptr_t kHuge = std::uintptr_t{ 2 } << 20;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin)
    ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

std::string number(double v)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool isLaszipVlr(const std::string& userId, std::uint16_t recordId)
{
  return userId == "laszip encoded" || recordId == 22204;
}

struct VlrScan
{
  std::vector<las::ExtraBytesDescriptor> extraBytes;
  bool foundExtraBytes = false;
  std::string wkt;
  /// Coordinate-system records (GeoTIFF keys, WKT) as metadata key -> hex payload, so that the
  /// writer can give them back: "las.vlr.LASF_Projection.<record id>".
  std::vector<std::pair<std::string, std::string>> projection;
  /// The LASzip record's payload (LAZ files only).
  std::vector<std::uint8_t> laszip;
  bool foundLaszip = false;
};

void takeRecord(VlrScan& scan,
                const std::string& userId,
                std::uint16_t recordId,
                const std::uint8_t* payload,
                std::size_t length)
{
  if (userId == las::kSpecUserId && recordId == las::kExtraBytesRecordId && !scan.foundExtraBytes)
  {
    scan.extraBytes = las::parseExtraBytes(std::vector<std::uint8_t>(payload, payload + length));
    scan.foundExtraBytes = true;
  }
  else if (userId == "LASF_Projection")
  {
    if (recordId == 2112)
    {
      std::size_t n = 0;
      while (n < length && payload[n] != 0)
        ++n;
      scan.wkt.assign(reinterpret_cast<const char*>(payload), n);
    }
    if (length <= 0xffff)
      scan.projection.emplace_back("las.vlr.LASF_Projection." + std::to_string(recordId),
                                   las::toHex(payload, length));
  }
}

std::string fixedString(const std::uint8_t* p, std::size_t width)
{
  std::size_t n = 0;
  while (n < width && p[n] != 0)
    ++n;
  return std::string(reinterpret_cast<const char*>(p), n);
}

VlrScan scanVlrs(const ByteSource& src, const las::Header& h)
{
  VlrScan scan;
  std::vector<std::uint8_t> scratch;
  std::uint64_t at = h.headerSize;
  for (std::uint32_t i = 0; i < h.vlrCount; ++i)
  {
    if (at + las::kVlrHeaderSize > h.pointDataOffset)
      throw las::Invalid("declares " + std::to_string(h.vlrCount) +
                         " variable-length records, but record " + std::to_string(i + 1) +
                         " would run into the point data");
    const std::uint8_t* v = src.view(at, las::kVlrHeaderSize, scratch);
    const std::string userId = fixedString(v + 2, 16);
    std::uint16_t recordId, length;
    std::memcpy(&recordId, v + 18, 2);
    std::memcpy(&length, v + 20, 2);
    at += las::kVlrHeaderSize;
    if (at + length > h.pointDataOffset)
      throw las::Invalid("has a variable-length record (" + userId + " " +
                         std::to_string(recordId) + ") of " + std::to_string(length) +
                         " bytes that runs into the point data");
    if (isLaszipVlr(userId, recordId))
    {
      const std::uint8_t* payload = src.view(at, length, scratch);
      scan.laszip.assign(payload, payload + length);
      scan.foundLaszip = true;
    }
    else if (length > 0)
      takeRecord(scan, userId, recordId, src.view(at, length, scratch), length);
    at += length;
  }
  // LAS 1.4 may put the extra-bytes record (or the WKT) in an extended VLR after the points.
  if (h.versionMinor >= 4 && h.evlrCount > 0)
  {
    // LAZ: the chunks and their table come before the EVLRs, at no size the header gives.
    const std::uint64_t pointsEnd =
      h.compressed() ? h.pointDataOffset
                     : static_cast<std::uint64_t>(h.pointDataOffset) + h.pointCount * h.recordLength;
    at = h.evlrStart;
    if (at < pointsEnd || at > src.size())
      throw las::Invalid("has its extended variable-length records at byte " + std::to_string(at) +
                         ", outside the space after the point data");
    for (std::uint32_t i = 0; i < h.evlrCount; ++i)
    {
      if (at + las::kEvlrHeaderSize > src.size())
        throw las::Invalid("ends inside its extended variable-length records");
      const std::uint8_t* v = src.view(at, las::kEvlrHeaderSize, scratch);
      const std::string userId = fixedString(v + 2, 16);
      std::uint16_t recordId;
      std::uint64_t length;
      std::memcpy(&recordId, v + 18, 2);
      std::memcpy(&length, v + 20, 8);
      at += las::kEvlrHeaderSize;
      if (length > src.size() - at)
        throw las::Invalid("has an extended variable-length record longer than the file");
      const bool wanted = (userId == las::kSpecUserId && recordId == las::kExtraBytesRecordId) ||
                          (userId == "LASF_Projection" && length <= 0xffff);
      if (wanted && length > 0)
        takeRecord(scan,
                   userId,
                   recordId,
                   src.view(at, static_cast<std::size_t>(length), scratch),
                   static_cast<std::size_t>(length));
      at += length;
    }
  }
  return scan;
}

/// A column name not yet in `taken` (which it is added to): "name", else "name_1", "name_2", ...
std::string uniqueColumnName(std::unordered_set<std::string>& taken, std::string base)
{
  if (base.empty())
    base = "extra";
  if (taken.insert(base).second)
    return base;
  for (int i = 1;; ++i)
  {
    std::string candidate = base + "_" + std::to_string(i);
    if (taken.insert(candidate).second)
      return candidate;
  }
}

/// Standard fields, declared extra bytes and any undeclared trailing bytes, as record fields.
std::vector<las::RecordField> recordFields(const las::Header& h,
                                           const VlrScan& scan,
                                           PointCloud& cloud)
{
  std::vector<las::RecordField> fields = las::standardFields(h.pointFormat());
  const std::size_t standard = las::standardRecordLength(h.pointFormat());
  std::size_t at = standard;
  std::size_t declared = 0;
  for (const auto& e : scan.extraBytes)
    declared += e.bytes();
  if (standard + declared > h.recordLength)
    throw las::Invalid("declares " + std::to_string(declared) +
                       " extra bytes per point, more than the " +
                       std::to_string(h.recordLength - standard) +
                       " its point records have beyond the standard fields");
  for (const auto& e : scan.extraBytes)
  {
    const auto type = e.elementType();
    const int n = e.elementCount();
    for (int k = 0; k < n; ++k)
    {
      las::RecordField f;
      f.name = n == 1 ? e.name : e.name + "_" + std::to_string(k);
      if (f.name.empty())
        f.name = "extra_" + std::to_string(at - standard);
      f.type = type ? *type : ScalarType::UInt8;
      f.offset = static_cast<std::uint16_t>(at);
      at += scalarSize(f.type);
      if (type && (e.options & 0x08))
        cloud.metadata()["las.extra_bytes." + f.name + ".scale"] = number(e.scale[k]);
      if (type && (e.options & 0x10))
        cloud.metadata()["las.extra_bytes." + f.name + ".offset"] = number(e.offset[k]);
      fields.push_back(std::move(f));
    }
  }
  if (fields.size() + (h.recordLength - at) > kMaxFields)
    throw las::Invalid("declares " + std::to_string(fields.size() + (h.recordLength - at)) +
                       " attributes per point; Trestle reads at most " +
                       std::to_string(kMaxFields));
  for (; at < h.recordLength; ++at)
    fields.push_back(las::RecordField{ "extra_" + std::to_string(at - standard),
                                       ScalarType::UInt8,
                                       static_cast<std::uint16_t>(at),
                                       false,
                                       0,
                                       0xff });
  return fields;
}

bool boundsUsable(const las::Header& h, const std::array<double, 3>& firstPoint)
{
  for (int k = 0; k < 3; ++k)
  {
    if (!std::isfinite(h.min[k]) || !std::isfinite(h.max[k]) || h.min[k] > h.max[k])
      return false;
    const double slack = 1e-6 * std::max(1.0, h.max[k] - h.min[k]) + std::abs(h.scale[k]);
    if (firstPoint[k] < h.min[k] - slack || firstPoint[k] > h.max[k] + slack)
      return false;
  }
  return true;
}

/// The double origin: the centre of the header's bounding box (or, when the header's box is
/// wrong, the first point, whose record starts at `firstRecord`), rounded to whole units so that
/// origins read nicely.
std::array<double, 3> chooseOrigin(const ByteSource& src,
                                   const las::Header& h,
                                   std::uint64_t firstRecord)
{
  std::vector<std::uint8_t> scratch;
  const std::uint8_t* r = src.view(firstRecord, 12, scratch);
  std::array<double, 3> first;
  for (int k = 0; k < 3; ++k)
  {
    std::int32_t q;
    std::memcpy(&q, r + 4 * k, 4);
    first[k] = q * h.scale[k] + h.offset[k];
  }
  std::array<double, 3> origin;
  const bool useHeader = boundsUsable(h, first);
  for (int k = 0; k < 3; ++k)
    origin[k] = std::round(useHeader ? 0.5 * (h.min[k] + h.max[k]) : first[k]);
  return origin;
}

/// Where the point records come from: plain records in the file, or LAZ chunks.
struct PointLayout
{
  std::optional<laz::LaszipVlr> laszip;
  std::vector<laz::Chunk> chunks;
};

/// A LAZ point can take well under a byte, but not this little: a header claiming more points
/// than this per compressed byte is damaged, and is refused before any memory is set aside.
constexpr std::uint64_t kMaxPointsPerLazByte = 256;

PointLayout planLaz(const ByteSource& src, const las::Header& h, const VlrScan& scan)
{
  if (!scan.foundLaszip)
    throw las::Invalid("is marked as compressed (LAZ) but has no LASzip record describing how");
  PointLayout layout;
  layout.laszip = laz::parseLaszipVlr(scan.laszip.data(), scan.laszip.size(), h.recordLength);
  // The chunk table ends where the EVLRs begin, or at the end of the file.
  std::uint64_t dataEnd = src.size();
  if (h.versionMinor >= 4 && h.evlrCount > 0 && h.evlrStart > h.pointDataOffset &&
      h.evlrStart < dataEnd)
    dataEnd = h.evlrStart;
  const std::uint64_t available = dataEnd - std::min<std::uint64_t>(dataEnd, h.pointDataOffset);
  if (h.pointCount / kMaxPointsPerLazByte > available)
    throw las::Invalid("claims " + std::to_string(h.pointCount) + " points in " +
                       std::to_string(available) +
                       " bytes of compressed points (the file is truncated or its header is "
                       "wrong)");
  layout.chunks = laz::readChunkTable(
    *layout.laszip, h.pointDataOffset, dataEnd, src.size(), h.pointCount,
    [&src](std::uint64_t offset, std::size_t n, std::vector<std::uint8_t>& scratch)
    { return src.view(offset, n, scratch); });
  return layout;
}

/// Decodes every LAZ chunk, in parallel, into a per-thread buffer of records and from there into
/// the columns; no record of the whole file is ever held.
void decodeLaz(const ByteSource& src,
               const las::Header& h,
               const PointLayout& layout,
               const las::CoordinateMapping& mapping,
               float* xyz,
               const std::vector<las::DecodeTarget>& targets,
               Progress* progress)
{
  struct Worker
  {
    explicit Worker(const std::vector<laz::Item>& items)
      : decoder(items)
    {
    }
    laz::ChunkDecoder decoder;
    std::vector<std::uint8_t> input, records;
  };
  tbb::enumerable_thread_specific<std::unique_ptr<Worker>> workers;
  const std::size_t chunks = layout.chunks.size();
  const std::size_t stride = h.recordLength;
  std::atomic<std::size_t> chunksDone{ 0 };
  // The first damaged chunk is the one reported, whichever thread meets a damaged one first;
  // chunks after it are not decoded.
  std::atomic<std::size_t> firstBad{ chunks };
  std::mutex badMutex;
  std::string badMessage;
  if (progress)
    progress->setStage("Reading LAZ");
  tbb::parallel_for(
    tbb::blocked_range<std::size_t>(0, chunks, 1),
    [&](const tbb::blocked_range<std::size_t>& range)
    {
      auto& worker = workers.local();
      if (!worker)
        worker = std::make_unique<Worker>(layout.laszip->items);
      for (std::size_t c = range.begin(); c != range.end(); ++c)
      {
        if (c > firstBad.load())
          return;
        const laz::Chunk& chunk = layout.chunks[c];
        const auto count = static_cast<std::size_t>(chunk.points);
        const auto bytes = static_cast<std::size_t>(chunk.bytes);
        if (worker->records.size() < count * stride)
          worker->records.resize(count * stride);
        try
        {
          const std::uint8_t* input = src.view(chunk.offset, bytes, worker->input);
          worker->decoder.decode(input, bytes, count, worker->records.data(), stride);
        }
        catch (const las::Invalid& e)
        {
          std::lock_guard<std::mutex> lock(badMutex);
          if (c < firstBad.load())
          {
            firstBad = c;
            badMessage = "has a damaged chunk " + std::to_string(c + 1) + " of " +
                         std::to_string(chunks) + " (at byte " + std::to_string(chunk.offset) +
                         ", " + std::to_string(bytes) + " bytes): it " + e.what();
          }
          return;
        }
        const std::size_t block = std::max<std::size_t>(1, kDecodeBlockBytes / stride);
        for (std::size_t b = 0; b < count; b += block)
          las::decodeRecords(worker->records.data() + b * stride,
                             std::min(block, count - b),
                             stride,
                             static_cast<std::size_t>(chunk.firstPoint) + b,
                             mapping,
                             xyz,
                             targets);
        reportProgress(progress, static_cast<double>(++chunksDone) / static_cast<double>(chunks));
      }
    });
  if (firstBad.load() < chunks)
    throw las::Invalid(badMessage);
}

void fillMetadata(PointCloud& cloud, const las::Header& h, const VlrScan& scan)
{
  auto& m = cloud.metadata();
  m["las.version"] =
    std::to_string(int(h.versionMajor)) + "." + std::to_string(int(h.versionMinor));
  m["las.point_format"] = std::to_string(h.pointFormat());
  const char* axes = "xyz";
  for (int k = 0; k < 3; ++k)
  {
    m[std::string("las.scale_") + axes[k]] = number(h.scale[k]);
    m[std::string("las.offset_") + axes[k]] = number(h.offset[k]);
  }
  m["las.system_identifier"] = h.systemIdentifier;
  m["las.generating_software"] = h.generatingSoftware;
  m["las.file_source_id"] = std::to_string(h.fileSourceId);
  m["las.global_encoding"] = std::to_string(h.globalEncoding);
  m["las.creation_day"] = std::to_string(h.creationDay);
  m["las.creation_year"] = std::to_string(h.creationYear);
  if (!scan.wkt.empty())
    m["las.wkt"] = scan.wkt;
  for (const auto& [key, hex] : scan.projection)
    m[key] = hex;
}

PointCloud readFromSource(const ByteSource& src, Progress* progress)
{
  std::vector<std::uint8_t> scratch;
  const std::size_t headBytes =
    static_cast<std::size_t>(std::min<std::uint64_t>(src.size(), las::kHeaderSize14));
  const std::uint8_t* head = src.view(0, headBytes, scratch);
  const las::Header h = las::parseHeader(head, headBytes, src.size());
  const VlrScan scan = scanVlrs(src, h);
  if (h.pointCount == 0)
    throw las::Invalid("holds no points (its header gives a point count of 0)");
  PointLayout layout;
  if (h.compressed())
    layout = planLaz(src, h, scan);

  PointCloud cloud;
  const std::size_t n = static_cast<std::size_t>(h.pointCount);
  const std::vector<las::RecordField> fields = recordFields(h, scan, cloud);
  const std::array<double, 3> origin =
    chooseOrigin(src, h, layout.laszip ? layout.chunks.front().offset : h.pointDataOffset);
  cloud.setOrigin(origin);
  cloud.resize(n);
  adviseHugePages(cloud.xyz(), 3 * n * sizeof(float));
  std::vector<las::DecodeTarget> targets;
  targets.reserve(fields.size());
  std::unordered_set<std::string> taken;
  for (const auto& f : fields)
  {
    las::RecordField named = f;
    named.name = uniqueColumnName(taken, f.name);
    Column& column = cloud.addColumn(named.name, f.type);
    adviseHugePages(column.data(), column.bytes());
    targets.push_back({ named, column.data() });
  }
  las::CoordinateMapping mapping;
  for (int k = 0; k < 3; ++k)
  {
    mapping.scale[k] = h.scale[k];
    mapping.shift[k] = h.offset[k] - origin[k];
  }

  float* xyz = cloud.xyz();
  if (layout.laszip)
  {
    decodeLaz(src, h, layout, mapping, xyz, targets, progress);
    fillMetadata(cloud, h, scan);
    cloud.metadata()["laz.compressor"] =
      layout.laszip->version() + (h.pointFormat() >= 6 ? ", layered chunks" : ", chunks");
    return cloud;
  }
  const std::size_t stride = h.recordLength;
  const std::size_t chunkPoints = std::max<std::size_t>(1, kChunkBytes / stride);
  const std::size_t chunks = (n + chunkPoints - 1) / chunkPoints;
  tbb::enumerable_thread_specific<std::vector<std::uint8_t>> buffers;
  std::atomic<std::size_t> chunksDone{ 0 };
  if (progress)
    progress->setStage("Reading LAS");
  tbb::parallel_for(
    tbb::blocked_range<std::size_t>(0, chunks, 1),
    [&](const tbb::blocked_range<std::size_t>& range)
    {
      auto& buffer = buffers.local();
      for (std::size_t c = range.begin(); c != range.end(); ++c)
      {
        const std::size_t first = c * chunkPoints;
        const std::size_t count = std::min(chunkPoints, n - first);
        const std::uint8_t* records = src.view(
          h.pointDataOffset + static_cast<std::uint64_t>(first) * stride, count * stride, buffer);
        // Field-by-field decoding passes over the records once per field: keep each pass in L1/L2.
        const std::size_t block = std::max<std::size_t>(1, kDecodeBlockBytes / stride);
        for (std::size_t b = 0; b < count; b += block)
          las::decodeRecords(records + b * stride,
                             std::min(block, count - b),
                             stride,
                             first + b,
                             mapping,
                             xyz,
                             targets);
        const std::size_t done = ++chunksDone;
        if (progress && (done % 16 == 0 || done == chunks))
          reportProgress(progress, static_cast<double>(done) / static_cast<double>(chunks));
      }
    });
  fillMetadata(cloud, h, scan);
  return cloud;
}
} // namespace

PointCloud readLas(const std::filesystem::path& file, Progress* progress)
{
  try
  {
    FileSource source(file);
    return readFromSource(source, progress);
  }
  catch (const las::Invalid& e)
  {
    throw FileError(file, e.what());
  }
  catch (const std::bad_alloc&)
  {
    throw FileError(file, "needs more memory than is available to load");
  }
}

PointCloud readLasBuffer(const void* data, std::size_t size, const std::string& name)
{
  try
  {
    MemorySource source(data, size);
    return readFromSource(source, nullptr);
  }
  catch (const las::Invalid& e)
  {
    throw FileError(name, e.what());
  }
  catch (const std::bad_alloc&)
  {
    throw FileError(name, "needs more memory than is available to load");
  }
}

} // namespace trestle
