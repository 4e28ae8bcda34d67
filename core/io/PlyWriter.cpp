#include "core/io/PlyWriter.h"

#include "core/io/ByteOrder.h"
#include "core/io/OutputFile.h"
#include "core/io/PlyHeader.h"
#include "core/io/TextRowWriter.h"
#include "core/util/Array.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace trestle
{
namespace
{
constexpr std::size_t kTaskBytes = 1 << 20;
constexpr std::size_t kBlockRecords = 16384;
constexpr double kFloatTolerance = 1e-4; // metres a float coordinate may move before double is used

/// A class id (255 = unlabelled) as a value of the field's type.
template <class T>
T classAs(std::uint8_t v) noexcept
{
  if constexpr (std::is_floating_point_v<T>)
    return static_cast<T>(v);
  else
    return static_cast<T>(std::min<unsigned>(v, static_cast<unsigned>(std::numeric_limits<T>::max())));
}

const char* plyTypeName(ScalarType t)
{
  switch (t)
  {
    case ScalarType::Int64:
      return "int64";
    case ScalarType::UInt64:
      return "uint64";
    default:
      return scalarTypeName(t).data();
  }
}

std::vector<std::string> splitLines(const std::string& s)
{
  std::vector<std::string> lines;
  std::istringstream in(s);
  std::string line;
  while (std::getline(in, line))
    lines.push_back(line);
  return lines;
}

/// Calls f(index, value) for field values of records [first, first + count) as their file type.
template <class F>
void forFieldValues(const PlyWriter::Field& field, const PointCloud& cloud, std::size_t first,
  std::size_t count, F&& f)
{
  visitScalarType(field.type, [&](auto tag) {
    using T = decltype(tag);
    switch (field.source)
    {
      case PlyWriter::Source::Coordinate:
      {
        const float* local = cloud.xyz() + 3 * first + field.coordinate;
        const double o = cloud.origin()[static_cast<std::size_t>(field.coordinate)];
        if (std::is_same_v<T, float> && o == 0)
          for (std::size_t i = 0; i < count; ++i)
            f(i, static_cast<T>(local[3 * i]));
        else
          for (std::size_t i = 0; i < count; ++i)
            f(i, static_cast<T>(o + static_cast<double>(local[3 * i])));
        break;
      }
      case PlyWriter::Source::Column:
      {
        const T* src = static_cast<const T*>(field.data) + first;
        for (std::size_t i = 0; i < count; ++i)
          f(i, src[i]);
        break;
      }
      case PlyWriter::Source::Labels:
      case PlyWriter::Source::Prediction:
      {
        const auto* src = static_cast<const std::uint8_t*>(field.data) + first;
        for (std::size_t i = 0; i < count; ++i)
          f(i, classAs<T>(src[i]));
        break;
      }
    }
  });
}

template <bool Swap>
void interleaveBlock(const std::vector<PlyWriter::Field>& fields, const PointCloud& cloud,
  std::size_t stride, char* out, std::size_t first, std::size_t count, bool packedFloatXyz)
{
  std::size_t f0 = 0;
  if (packedFloatXyz)
  {
    const float* xyz = cloud.xyz() + 3 * first;
    for (std::size_t i = 0; i < count; ++i)
      std::memcpy(out + i * stride, xyz + 3 * i, 12);
    f0 = 3;
  }
  for (std::size_t f = f0; f < fields.size(); ++f)
  {
    char* base = out + fields[f].offset;
    forFieldValues(fields[f], cloud, first, count,
      [&](std::size_t i, auto v) { storeScalar<decltype(v), Swap>(base + i * stride, v); });
  }
}

std::size_t maxTextChars(ScalarType t)
{
  switch (t)
  {
    case ScalarType::Float32:
      return 16;
    case ScalarType::Float64:
      return 25;
    default:
      return 21;
  }
}
} // namespace

bool PlyWriter::needsDoubleCoordinates(const PointCloud& cloud)
{
  auto it = cloud.metadata().find("ply.xyz_type");
  if (it != cloud.metadata().end() && it->second == "double")
    return true;
  const auto& o = cloud.origin();
  if (o[0] == 0 && o[1] == 0 && o[2] == 0)
    return false;
  std::atomic<bool> lossy{ false };
  const float* xyz = cloud.xyz();
  parallelForBlocks(cloud.size(), [&](std::size_t b, std::size_t e) {
    if (lossy.load(std::memory_order_relaxed))
      return;
    bool bad = false;
    for (std::size_t i = b; i < e; ++i)
      for (std::size_t k = 0; k < 3; ++k)
      {
        const double world = o[k] + static_cast<double>(xyz[3 * i + k]);
        bad |= !(std::fabs(static_cast<double>(static_cast<float>(world)) - world) <= kFloatTolerance);
      }
    if (bad)
      lossy.store(true);
  });
  return lossy.load();
}

PlyWriter::PlyWriter(const PointCloud& cloud, PlyEncoding encoding)
  : cloud_(cloud)
  , encoding_(encoding)
{
  const ScalarType xyzType = needsDoubleCoordinates(cloud) ? ScalarType::Float64 : ScalarType::Float32;
  const char* axis[3] = { "x", "y", "z" };
  for (int k = 0; k < 3; ++k)
    fields_.push_back({ axis[k], xyzType, Source::Coordinate, k, nullptr, 0 });
  for (const auto& c : cloud.columns())
    fields_.push_back({ c.name(), c.type(), Source::Column, -1, c.data(), 0 });
  if (cloud.hasLabels())
    fields_.push_back({ cloud.labelOrigin().name, cloud.labelOrigin().type, Source::Labels, -1,
      cloud.labels(), 0 });
  if (cloud.hasPrediction())
    fields_.push_back({ cloud.predictionOrigin().name, cloud.predictionOrigin().type,
      Source::Prediction, -1, cloud.prediction(), 0 });
  for (auto& f : fields_)
  {
    f.offset = stride_;
    stride_ += scalarSize(f.type);
  }
}

std::string PlyWriter::header() const
{
  std::string h = "ply\nformat ";
  h += plyEncodingName(encoding_);
  h += " 1.0\n";
  const auto& meta = cloud_.metadata();
  if (auto it = meta.find("ply.comments"); it != meta.end())
    for (const auto& line : splitLines(it->second))
      h += "comment " + line + "\n";
  if (auto it = meta.find("ply.obj_info"); it != meta.end())
    for (const auto& line : splitLines(it->second))
      h += "obj_info " + line + "\n";
  h += "element vertex " + std::to_string(cloud_.size()) + "\n";
  for (const auto& f : fields_)
    h += std::string("property ") + plyTypeName(f.type) + " " + f.name + "\n";
  h += "end_header\n";
  return h;
}

void PlyWriter::write(const std::filesystem::path& file, Progress* progress)
{
  std::set<std::string> names;
  for (const auto& f : fields_)
  {
    if (f.name.empty() || f.name.find_first_of(" \t\r\n") != std::string::npos)
      throw FileError(file, "field name '" + f.name + "' cannot be written to PLY");
    if (!names.insert(f.name).second)
      throw FileError(file, "two fields are named '" + f.name + "'");
  }
  if (progress)
    progress->setStage("Writing PLY");
  OutputFile out(file);
  const std::string head = header();
  out.write(head);
  if (encoding_ == PlyEncoding::Ascii)
    writeAscii(out, progress);
  else
    writeBinary(out, head.size(), progress);
  out.close();
  reportProgress(progress, 1.0);
}

void PlyWriter::writeBinary(OutputFile& out, std::uint64_t bodyOffset, Progress* progress) const
{
  const std::size_t n = cloud_.size();
  if (n == 0)
    return;
  const bool swap = (encoding_ == PlyEncoding::BinaryLittleEndian) != kHostIsLittleEndian;
  const auto& o = cloud_.origin();
  const bool packedFloatXyz = !swap && fields_[0].type == ScalarType::Float32 && o[0] == 0 &&
    o[1] == 0 && o[2] == 0;
  // Each task interleaves its slice into its thread's buffer and writes it in place (pwrite):
  // formatting and copying into the page cache run on every core, synchronised once.
  const std::size_t perTask = std::max<std::size_t>(1, kTaskBytes / stride_);
  const std::size_t tasks = (n + perTask - 1) / perTask;
  tbb::enumerable_thread_specific<Array<char>> scratch;
  std::atomic<std::size_t> done{ 0 };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks, 1),
    [&](const tbb::blocked_range<std::size_t>& range) {
      Array<char>& buffer = scratch.local();
      if (buffer.size() < perTask * stride_)
        buffer = Array<char>(perTask * stride_);
      for (std::size_t t = range.begin(); t < range.end(); ++t)
      {
        const std::size_t first = t * perTask;
        const std::size_t count = std::min(perTask, n - first);
        for (std::size_t b = 0; b < count; b += kBlockRecords)
        {
          const std::size_t len = std::min(kBlockRecords, count - b);
          char* dst = buffer.data() + b * stride_;
          if (swap)
            interleaveBlock<true>(fields_, cloud_, stride_, dst, first + b, len, false);
          else
            interleaveBlock<false>(fields_, cloud_, stride_, dst, first + b, len, packedFloatXyz);
        }
        out.writeAt(bodyOffset + static_cast<std::uint64_t>(first) * stride_, buffer.data(), count * stride_);
        const std::size_t total = done.fetch_add(count) + count;
        if (progress)
          reportProgress(progress, static_cast<double>(total) / static_cast<double>(n));
      }
    });
}

void PlyWriter::writeAscii(OutputFile& out, Progress* progress) const
{
  std::size_t maxRow = 1;
  for (const auto& f : fields_)
    maxRow += maxTextChars(f.type) + 1;
  writeTextRows(out, cloud_.size(), maxRow,
    [&](std::size_t first, std::size_t count, char** cursor) {
      // One field at a time over the whole block: the type dispatch stays out of the row loop.
      for (std::size_t f = 0; f < fields_.size(); ++f)
      {
        const char separator = f + 1 == fields_.size() ? '\n' : ' ';
        forFieldValues(fields_[f], cloud_, first, count, [&](std::size_t i, auto v) {
          char* p = std::to_chars(cursor[i], cursor[i] + 32, v).ptr;
          *p++ = separator;
          cursor[i] = p;
        });
      }
    },
    progress);
}

} // namespace trestle
