#include "core/partition/PartitionFile.h"

#include "core/util/Hash.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <cmath>
#include <fcntl.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <type_traits>

namespace trestle
{
namespace
{

constexpr char kMagic[8] = { 'T', 'R', 'S', 'T', 'P', 'A', 'R', 'T' };
constexpr std::size_t kHeaderSize = 64;

struct Header
{
  char magic[8];
  std::uint32_t version;
  std::uint32_t headerSize;
  std::uint64_t payloadSize;
  std::uint64_t payloadChecksum;
  std::uint64_t headerChecksum; // of the 32 bytes before it
  char reserved[24];
};
static_assert(sizeof(Header) == kHeaderSize, "header layout");

std::uint64_t headerChecksum(const Header& h)
{
  StreamHasher c;
  c.update(&h, 32);
  return c.digest();
}

class PayloadWriter
{
public:
  PayloadWriter(std::ofstream& out, Progress* progress)
    : out_(out)
    , progress_(progress)
  {
  }
  void bytes(const void* data, std::size_t n)
  {
    // Large arrays go out in slices so that cancelling is noticed within a fraction of a second.
    const auto* p = static_cast<const char*>(data);
    constexpr std::size_t kSlice = 64 << 20;
    for (std::size_t done = 0; done < n; done += kSlice)
    {
      throwIfCancelled(progress_);
      const std::size_t len = std::min(kSlice, n - done);
      out_.write(p + done, std::streamsize(len));
    }
    sum_.update(data, n);
    size_ += n;
  }
  template <class T>
  void value(const T& v)
  {
    static_assert(std::is_arithmetic_v<T>);
    bytes(&v, sizeof v);
  }
  template <class T>
  void array(const std::vector<T>& v)
  {
    value(std::uint64_t(v.size()));
    if (!v.empty())
      bytes(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& s)
  {
    value(std::uint64_t(s.size()));
    bytes(s.data(), s.size());
  }
  std::uint64_t size() const { return size_; }
  std::uint64_t checksum() const { return sum_.digest(); }

private:
  std::ofstream& out_;
  Progress* progress_;
  StreamHasher sum_;
  std::uint64_t size_ = 0;
};

class PayloadReader
{
public:
  PayloadReader(std::ifstream& in, const std::filesystem::path& file, std::uint64_t size, Progress* progress)
    : in_(in)
    , file_(file)
    , remaining_(size)
    , progress_(progress)
  {
  }
  void bytes(void* data, std::size_t n)
  {
    if (n > remaining_)
      throw FileError(file_, "is corrupted: a field runs past the end of the file");
    in_.read(static_cast<char*>(data), std::streamsize(n));
    if (!in_)
      throw FileError(file_, "is truncated");
    sum_.update(data, n);
    remaining_ -= n;
    throwIfCancelled(progress_);
  }
  template <class T>
  T value()
  {
    T v;
    bytes(&v, sizeof v);
    return v;
  }
  template <class T>
  void array(std::vector<T>& v)
  {
    const auto n = value<std::uint64_t>();
    if (n > remaining_ / sizeof(T))
      throw FileError(file_, "is corrupted: an array is longer than the file");
    v.resize(n);
    if (n)
      bytes(v.data(), n * sizeof(T));
  }
  std::string text()
  {
    const auto n = value<std::uint64_t>();
    if (n > remaining_)
      throw FileError(file_, "is corrupted: a text field is longer than the file");
    std::string s(n, '\0');
    bytes(s.data(), n);
    return s;
  }
  std::uint64_t remaining() const { return remaining_; }
  std::uint64_t checksum() const { return sum_.digest(); }

private:
  std::ifstream& in_;
  const std::filesystem::path& file_;
  std::uint64_t remaining_;
  Progress* progress_;
  StreamHasher sum_;
};

template <class T>
void writeDoubles(PayloadWriter& w, const std::vector<T>& v)
{
  std::vector<double> d(v.begin(), v.end());
  w.array(d);
}

void writePayload(PayloadWriter& w, const Partition& p, std::uint32_t version)
{
  const PartitionParameters& q = p.parameters;
  w.value(q.voxelSize);
  w.value(std::int32_t(q.knn));
  w.value(std::int32_t(q.adjacencyK));
  w.array(q.lambdas);
  w.array(q.spatialWeights);
  writeDoubles(w, q.minSizes);
  w.value(std::int32_t(q.maxIterations));
  w.value(std::int32_t(q.threads));
  w.value(q.elevationScale);
  w.value(q.groundCellSize);
  w.value(q.groundOpeningRadius);
  if (version >= 2)
  {
    w.value(std::int32_t(q.groundMethod));
    w.value(q.groundRansacThreshold);
  }
  if (version >= 3)
  {
    w.value(std::int32_t(q.creaseK));
    w.value(q.creaseFloor);
    w.value(q.fineVerticalityWeight);
  }
  if (version >= 4)
    w.value(q.verticalSpatialFactor);
  if (version >= 5)
  {
    w.value(std::int32_t(q.refineContacts ? 1 : 0));
    w.value(q.contactMargin);
    w.value(std::int32_t(q.contactPasses));
  }
  if (version >= 6)
    w.value(q.inlierNoiseFactor);
  if (version >= 7)
    w.value(q.contactStrips);
  w.value(p.cloudPointCount);
  w.text(p.cloudChecksum);
  const VoxelSet& v = p.voxels;
  w.value(v.voxelSize);
  w.value(v.count);
  w.value(std::int32_t(v.classCount));
  w.array(v.pointToVoxel);
  w.array(v.pointCount);
  w.array(v.xyz);
  w.array(v.intensity);
  w.array(v.features);
  w.array(v.labelHistogram);
  w.value(std::uint32_t(p.levels.size()));
  for (const PartitionLevel& l : p.levels)
  {
    w.value(l.lambda);
    w.value(l.count);
    w.array(l.parent);
    w.array(l.pointCount);
    w.array(l.centroid);
    w.array(l.features);
    w.array(l.graph.source);
    w.array(l.graph.target);
    w.array(l.graph.edgeFeatures);
    w.value(l.energy);
    w.value(std::int32_t(l.iterations));
    w.array(l.energyHistory);
    w.array(l.voxelCount);
  }
}

void readPayload(PayloadReader& r, Partition& p, const std::filesystem::path& file,
  std::uint32_t version)
{
  PartitionParameters& q = p.parameters;
  q.voxelSize = r.value<double>();
  q.knn = r.value<std::int32_t>();
  q.adjacencyK = r.value<std::int32_t>();
  r.array(q.lambdas);
  r.array(q.spatialWeights);
  std::vector<double> minSizes;
  r.array(minSizes);
  q.minSizes.assign(minSizes.begin(), minSizes.end());
  q.maxIterations = r.value<std::int32_t>();
  q.threads = r.value<std::int32_t>();
  q.elevationScale = r.value<double>();
  q.groundCellSize = r.value<double>();
  q.groundOpeningRadius = r.value<double>();
  q.groundMethod = GroundMethod::Terrain;
  if (version >= 2)
  {
    const auto method = r.value<std::int32_t>();
    if (method != std::int32_t(GroundMethod::Terrain) && method != std::int32_t(GroundMethod::Ransac))
      throw FileError(file, "is corrupted: unknown ground method " + std::to_string(method));
    q.groundMethod = GroundMethod(method);
    q.groundRansacThreshold = r.value<double>();
  }
  q.creaseK = 0;
  q.fineVerticalityWeight = 0;
  if (version >= 3)
  {
    q.creaseK = r.value<std::int32_t>();
    q.creaseFloor = r.value<double>();
    q.fineVerticalityWeight = r.value<double>();
  }
  q.verticalSpatialFactor = 1.0;
  if (version >= 4)
  {
    q.verticalSpatialFactor = r.value<double>();
    if (!(q.verticalSpatialFactor > 0) || !std::isfinite(q.verticalSpatialFactor))
      throw FileError(file, "is corrupted: vertical spatial factor " +
        std::to_string(q.verticalSpatialFactor));
  }
  q.refineContacts = false;
  if (version >= 5)
  {
    q.refineContacts = r.value<std::int32_t>() != 0;
    q.contactMargin = r.value<double>();
    q.contactPasses = r.value<std::int32_t>();
    if (!(q.contactMargin >= 0) || !std::isfinite(q.contactMargin) || q.contactPasses < 1 ||
        q.contactPasses > 10)
      throw FileError(file, "is corrupted: contact refinement margin " +
        std::to_string(q.contactMargin) + ", passes " + std::to_string(q.contactPasses));
  }
  q.inlierNoiseFactor = 0;
  if (version >= 6)
  {
    q.inlierNoiseFactor = r.value<double>();
    if (!(q.inlierNoiseFactor >= 0) || !std::isfinite(q.inlierNoiseFactor))
      throw FileError(file, "is corrupted: inlier noise factor " +
        std::to_string(q.inlierNoiseFactor));
  }
  q.contactStrips = 0;
  if (version >= 7)
  {
    q.contactStrips = r.value<double>();
    if (!(q.contactStrips >= 0 && q.contactStrips <= 100))
      throw FileError(file, "is corrupted: contact strip size " + std::to_string(q.contactStrips));
  }
  p.cloudPointCount = r.value<std::uint64_t>();
  p.cloudChecksum = r.text();
  VoxelSet& v = p.voxels;
  v.voxelSize = r.value<double>();
  v.count = r.value<std::uint32_t>();
  v.classCount = r.value<std::int32_t>();
  r.array(v.pointToVoxel);
  r.array(v.pointCount);
  r.array(v.xyz);
  r.array(v.intensity);
  r.array(v.features);
  r.array(v.labelHistogram);
  const auto levels = r.value<std::uint32_t>();
  if (levels > 1024)
    throw FileError(file, "is corrupted: implausible level count");
  p.levels.resize(levels);
  for (PartitionLevel& l : p.levels)
  {
    l.lambda = r.value<double>();
    l.count = r.value<std::uint32_t>();
    r.array(l.parent);
    r.array(l.pointCount);
    r.array(l.centroid);
    r.array(l.features);
    r.array(l.graph.source);
    r.array(l.graph.target);
    r.array(l.graph.edgeFeatures);
    l.energy = r.value<double>();
    l.iterations = r.value<std::int32_t>();
    r.array(l.energyHistory);
    r.array(l.voxelCount);
  }
}

/// Every index in range and every array of its declared size, so no user of a loaded partition
/// can read out of bounds.
void checkConsistent(const Partition& p, const std::filesystem::path& file)
{
  auto fail = [&](const std::string& what) { throw FileError(file, "is inconsistent: " + what); };
  const VoxelSet& v = p.voxels;
  if (v.pointToVoxel.size() != p.cloudPointCount || v.pointCount.size() != v.count ||
    v.xyz.size() != 3 * std::size_t(v.count) || v.features.size() != std::size_t(v.count) * kVoxelFeatureCount)
    fail("voxel arrays do not match the voxel count");
  if (v.classCount < 0 || (!v.labelHistogram.empty() && v.labelHistogram.size() != std::size_t(v.count) * (v.classCount + 1)))
    fail("label histogram size");
  for (std::uint32_t x : v.pointToVoxel)
    if (x >= v.count)
      fail("a point maps to a voxel that does not exist");
  std::uint32_t below = v.count;
  for (std::size_t i = 0; i < p.levels.size(); ++i)
  {
    const PartitionLevel& l = p.levels[i];
    if (l.parent.size() != below || l.pointCount.size() != l.count || l.centroid.size() != 3 * std::size_t(l.count))
      fail("level " + std::to_string(i + 1) + " arrays do not match its size");
    for (std::uint32_t x : l.parent)
      if (x >= l.count)
        fail("level " + std::to_string(i + 1) + " has a parent index out of range");
    if (l.graph.source.size() != l.graph.target.size())
      fail("level " + std::to_string(i + 1) + " graph");
    for (std::size_t e = 0; e < l.graph.source.size(); ++e)
      if (l.graph.source[e] >= l.count || l.graph.target[e] >= l.count)
        fail("level " + std::to_string(i + 1) + " graph edge out of range");
    below = l.count;
  }
}

} // namespace

void writePartition(const Partition& partition, const std::filesystem::path& file, Progress* progress,
  std::uint32_t formatVersion)
{
  if (formatVersion < 1 || formatVersion > kPartitionFileVersion)
    throw Error("partition format version " + std::to_string(formatVersion) +
      " cannot be written (1 to " + std::to_string(kPartitionFileVersion) + ")");
  if (formatVersion < 2 && partition.parameters.groundMethod != GroundMethod::Terrain)
    throw Error("partition format version 1 cannot record a RANSAC ground");
  if (formatVersion < 3 && partition.parameters.creaseK >= 2)
    throw Error("partition format versions before 3 cannot record crease-weighted edges or the "
                "fine verticality");
  if (formatVersion < 4 && partition.parameters.verticalSpatialFactor != 1.0)
    throw Error("partition format versions before 4 cannot record a vertical spatial factor "
                "other than 1");
  if (formatVersion < 5 && partition.parameters.refineContacts)
    throw Error("partition format versions before 5 cannot record the contact refinement");
  if (formatVersion < 6 && partition.parameters.inlierNoiseFactor > 0)
    throw Error("partition format versions before 6 cannot record inlier neighbourhoods");
  if (formatVersion < 7 && partition.parameters.refineContacts && partition.parameters.contactStrips > 0)
    throw Error("partition format versions before 7 cannot record dissolved contact strips");
  std::filesystem::path temp = file;
  temp += ".tmp-" + std::to_string(::getpid());
  try
  {
    {
      std::ofstream out(temp, std::ios::binary | std::ios::trunc);
      if (!out)
        throw FileError(file, "cannot be created (" + std::string(std::strerror(errno)) + ")");
      Header h{};
      out.write(reinterpret_cast<const char*>(&h), sizeof h);
      PayloadWriter w(out, progress);
      writePayload(w, partition, formatVersion);
      std::memcpy(h.magic, kMagic, 8);
      h.version = formatVersion;
      h.headerSize = kHeaderSize;
      h.payloadSize = w.size();
      h.payloadChecksum = w.checksum();
      h.headerChecksum = headerChecksum(h);
      out.seekp(0);
      out.write(reinterpret_cast<const char*>(&h), sizeof h);
      out.flush();
      if (!out)
        throw FileError(file, "could not be written (disk full?)");
    }
    const int fd = ::open(temp.c_str(), O_RDONLY);
    if (fd >= 0)
    {
      ::fsync(fd);
      ::close(fd);
    }
    std::error_code ec;
    std::filesystem::rename(temp, file, ec);
    if (ec)
      throw FileError(file, "could not be replaced: " + ec.message());
  }
  catch (...)
  {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
}

bool isPartitionFile(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::memcmp(magic, kMagic, 8) == 0;
}

std::uint32_t partitionFileVersion(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  Header h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!in || std::memcmp(h.magic, kMagic, 8) != 0)
    return 0;
  return h.version;
}

Partition readPartition(const std::filesystem::path& file, Progress* progress)
{
  std::error_code ec;
  const auto fileSize = std::filesystem::file_size(file, ec);
  if (ec)
    throw FileError(file, "cannot be read (" + ec.message() + ")");
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw FileError(file, "cannot be opened");
  Header h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!in || std::memcmp(h.magic, kMagic, 8) != 0)
    throw FileError(file, "is not a Trestle partition file");
  if (headerChecksum(h) != h.headerChecksum)
    throw FileError(file, "has a corrupted header");
  if (h.version > kPartitionFileVersion)
    throw FileError(file, "was written by a newer Trestle (partition format " +
        std::to_string(h.version) + "; this build reads up to " +
        std::to_string(kPartitionFileVersion) + ")");
  if (h.version == 0 || h.headerSize != kHeaderSize)
    throw FileError(file, "has an unknown header layout");
  if (fileSize < kHeaderSize + h.payloadSize)
    throw FileError(file, "is truncated (" + std::to_string(fileSize) + " bytes of " +
        std::to_string(kHeaderSize + h.payloadSize) + ")");
  if (fileSize > kHeaderSize + h.payloadSize)
    throw FileError(file, "has unexpected bytes after the partition");
  Partition p;
  PayloadReader r(in, file, h.payloadSize, progress);
  readPayload(r, p, file, h.version);
  if (r.remaining() != 0)
    throw FileError(file, "is corrupted: the payload is longer than its contents");
  if (r.checksum() != h.payloadChecksum)
    throw FileError(file, "is corrupted (checksum mismatch)");
  checkConsistent(p, file);
  return p;
}

} // namespace trestle
