// PLY reader. The binary hot path streams the vertex element in chunks of a few MB through one
// reused buffer and deinterleaves each chunk in parallel straight into the columns, with every
// property's offset and type resolved once per chunk block (no per-value dispatch).
//
// Coordinates: the cloud's double origin is taken from the first vertex (each component rounded
// to the metre, or 0 when it is below 4096 in magnitude); float x, y, z are stored exactly relative
// to it (when some value would not be exact the component falls back to origin 0, which is always
// exact for float input), double x, y, z keep sub-millimetre precision within ~16 km of it.
//
// Zero vertices is a valid, empty cloud. Elements other than "vertex" are walked (so that a
// truncated file is noticed) and dropped; list properties of the vertex element are dropped with
// a warning. ASCII bodies must hold one element per line (as every PLY writer does).
#include "core/io/PlyIO.h"

#include "core/io/ByteOrder.h"
#include "core/io/FileByteSource.h"
#include "core/io/HugePages.h"
#include "core/io/LineBlocks.h"
#include "core/io/LineChunkReader.h"
#include "core/io/MemoryByteSource.h"
#include "core/io/PlyHeader.h"
#include "core/io/PlyWriter.h"
#include "core/util/Error.h"
#include "core/util/Log.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <array>
#include <cstring>
#include <limits>
#include <mutex>
#include <sstream>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace trestle
{
namespace
{
constexpr std::size_t kChunkBytes = 4 << 20;
constexpr std::size_t kBlockRecords = 16384;
constexpr std::size_t kTaskBytes = 1 << 20;

std::string plural(std::uint64_t n, const std::string& word)
{
  if (n == 1)
    return "1 " + word;
  return std::to_string(n) + " " + (word == "vertex" ? std::string("vertices") : word + "s");
}

/// Where each vertex property goes: a coordinate (0..2), a column, or nowhere (lists).
struct VertexPlan
{
  std::vector<int> coordinate; ///< per property, -1 when not x/y/z
  std::vector<int> column; ///< per property, -1 when not a column
  std::vector<std::size_t> offset; ///< per property byte offset (fixed-size records)
  int xyz[3] = { -1, -1, -1 }; ///< property index of x, y, z
  std::size_t stride = 0; ///< bytes per record; the least a record takes when it has lists
  bool fixedSize = true;
};

VertexPlan planVertex(const PlyElement& vertex, const std::string& name)
{
  VertexPlan plan;
  const std::size_t n = vertex.properties.size();
  plan.coordinate.assign(n, -1);
  plan.column.assign(n, -1);
  plan.offset.assign(n, 0);
  int columns = 0;
  std::size_t offset = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const PlyProperty& p = vertex.properties[i];
    plan.offset[i] = offset;
    // For lists this counts the length field only: with lists the stride is a lower bound.
    offset += scalarSize(p.isList ? p.countType : p.type);
    if (p.isList)
    {
      plan.fixedSize = false;
      log::warning(name + ": vertex list property '" + p.name + "' is not kept");
      continue;
    }
    int k = -1;
    if (p.name == "x" || p.name == "X")
      k = 0;
    else if (p.name == "y" || p.name == "Y")
      k = 1;
    else if (p.name == "z" || p.name == "Z")
      k = 2;
    if (k >= 0 && plan.xyz[k] < 0)
    {
      plan.xyz[k] = static_cast<int>(i);
      plan.coordinate[i] = k;
    }
    else
      plan.column[i] = columns++;
  }
  plan.stride = offset;
  if (plan.xyz[0] < 0 || plan.xyz[1] < 0 || plan.xyz[2] < 0)
    throw FileError(name, "the PLY vertex element has no x, y and z properties");
  return plan;
}

double originComponent(double firstValue)
{
  return std::isfinite(firstValue) && std::fabs(firstValue) >= 4096 ? std::round(firstValue) : 0.0;
}

// ---- binary -------------------------------------------------------------------------------------

/// Sequential reads of records whose size is only known while reading them (lists).
class BinaryCursor
{
public:
  BinaryCursor(ByteSource& source, std::uint64_t position)
    : source_(source)
    , position_(position)
  {
  }
  const char* take(std::size_t n)
  {
    if (position_ + n > bufferEnd_ || position_ < bufferStart_)
      refill(n);
    const char* p = buffer_ + (position_ - bufferStart_);
    position_ += n;
    return p;
  }
  void skip(std::uint64_t n)
  {
    if (n > source_.size() - std::min(source_.size(), position_))
      truncated();
    position_ += n;
  }
  std::uint64_t position() const noexcept { return position_; }
  void setContext(std::string context) { context_ = std::move(context); }
  [[noreturn]] void fail(const std::string& problem) const
  {
    throw FileError(source_.name(), context_ + ": " + problem);
  }
  [[noreturn]] void truncated() const
  {
    throw FileError(source_.name(), "ends inside " + context_ + " (the file is truncated)");
  }

private:
  void refill(std::size_t n)
  {
    std::size_t length = std::max(kChunkBytes, n);
    buffer_ = source_.view(position_, length);
    bufferStart_ = position_;
    bufferEnd_ = position_ + length;
    if (length < n)
      truncated();
  }

  ByteSource& source_;
  std::uint64_t position_;
  const char* buffer_ = nullptr;
  std::uint64_t bufferStart_ = 0;
  std::uint64_t bufferEnd_ = 0;
  std::string context_ = "the data";
};

template <bool Swap>
std::uint64_t readListCount(BinaryCursor& cursor, ScalarType type)
{
  const char* p = cursor.take(scalarSize(type));
  return visitScalarType(type, [&](auto v) -> std::uint64_t {
    using T = decltype(v);
    const T count = loadScalar<T, Swap>(p);
    if constexpr (std::is_floating_point_v<T>)
      return 0; // rejected by the header parser
    else
    {
      if constexpr (std::is_signed_v<T>)
        if (count < 0)
          cursor.fail("a list length is negative");
      return static_cast<std::uint64_t>(count);
    }
  });
}

/// Skips one list property's values (faces' vertex_indices and the like).
template <bool Swap>
void skipList(BinaryCursor& cursor, const PlyProperty& p)
{
  const std::uint64_t count = readListCount<Swap>(cursor, p.countType);
  if (count > std::numeric_limits<std::uint64_t>::max() / scalarSize(p.type))
    cursor.truncated();
  cursor.skip(count * scalarSize(p.type));
}

/// Walks `count` records of an element that has list properties.
template <bool Swap>
void skipRecordsWithLists(BinaryCursor& cursor, const PlyElement& element, std::uint64_t count)
{
  for (std::uint64_t r = 0; r < count; ++r)
    for (const auto& p : element.properties)
    {
      if (!p.isList)
      {
        cursor.skip(scalarSize(p.type));
        continue;
      }
      skipList<Swap>(cursor, p);
    }
}

template <class T, bool Swap>
void copyColumnBlock(const char* p, std::size_t stride, std::size_t n, T* out)
{
  for (std::size_t i = 0; i < n; ++i, p += stride)
    out[i] = loadScalar<T, Swap>(p);
}

/// Copies one coordinate of n records into every third float; false when a float value could
/// not be stored exactly relative to `origin`.
template <class T, bool Swap>
bool copyCoordinateBlock(const char* p, std::size_t stride, std::size_t n, float* out, double origin)
{
  if constexpr (std::is_same_v<T, float>)
  {
    if (origin == 0)
    {
      for (std::size_t i = 0; i < n; ++i, p += stride)
        out[3 * i] = loadScalar<float, Swap>(p);
      return true;
    }
    bool exact = true;
    for (std::size_t i = 0; i < n; ++i, p += stride)
    {
      const double v = loadScalar<float, Swap>(p);
      const float local = static_cast<float>(v - origin);
      exact &= static_cast<double>(local) + origin == v;
      out[3 * i] = local;
    }
    return exact;
  }
  else
  {
    for (std::size_t i = 0; i < n; ++i, p += stride)
      out[3 * i] = static_cast<float>(static_cast<double>(loadScalar<T, Swap>(p)) - origin);
    return true;
  }
}

/// The fixed-record hot path: every property's offset and type are resolved per block, the
/// loops inside are typed and branch-free.
template <bool Swap>
class FixedRecordReader
{
public:
  FixedRecordReader(const PlyElement& vertex, const VertexPlan& plan, PointCloud& cloud,
    const std::array<double, 3>& origin)
    : vertex_(vertex)
    , plan_(plan)
    , cloud_(cloud)
    , origin_(origin)
  {
    const auto& props = vertex.properties;
    packedFloatXyz_ = !Swap && origin[0] == 0 && origin[1] == 0 && origin[2] == 0;
    for (int k = 0; k < 3; ++k)
    {
      const auto i = static_cast<std::size_t>(plan.xyz[k]);
      packedFloatXyz_ = packedFloatXyz_ && props[i].type == ScalarType::Float32 &&
        plan.offset[i] == plan.offset[static_cast<std::size_t>(plan.xyz[0])] + 4 * k;
    }
  }

  /// Deinterleaves `count` records at `records` into points first .. first + count.
  void block(const char* records, std::size_t first, std::size_t count)
  {
    const std::size_t stride = plan_.stride;
    float* xyz = cloud_.xyz() + 3 * first;
    if (packedFloatXyz_)
    {
      const char* p = records + plan_.offset[static_cast<std::size_t>(plan_.xyz[0])];
      for (std::size_t i = 0; i < count; ++i, p += stride)
        std::memcpy(xyz + 3 * i, p, 12);
    }
    else
      for (int k = 0; k < 3; ++k)
      {
        const auto i = static_cast<std::size_t>(plan_.xyz[k]);
        const bool exact = visitScalarType(vertex_.properties[i].type, [&](auto v) {
          return copyCoordinateBlock<decltype(v), Swap>(
            records + plan_.offset[i], stride, count, xyz + k, origin_[k]);
        });
        if (!exact)
          inexact_[k].store(true, std::memory_order_relaxed);
      }
    for (std::size_t i = 0; i < plan_.column.size(); ++i)
    {
      if (plan_.column[i] < 0)
        continue;
      Column& c = cloud_.columns()[static_cast<std::size_t>(plan_.column[i])];
      c.visit([&](auto* out) {
        using T = std::remove_pointer_t<decltype(out)>;
        copyColumnBlock<T, Swap>(records + plan_.offset[i], stride, count, out + first);
      });
    }
  }

  bool inexact(int k) const noexcept { return inexact_[k].load(); }

private:
  const PlyElement& vertex_;
  const VertexPlan& plan_;
  PointCloud& cloud_;
  std::array<double, 3> origin_;
  bool packedFloatXyz_ = false;
  std::atomic<bool> inexact_[3] = { false, false, false };
};

template <bool Swap>
double loadAsDouble(const char* p, ScalarType type)
{
  return visitScalarType(type, [&](auto v) { return static_cast<double>(loadScalar<decltype(v), Swap>(p)); });
}

/// Reads the vertex element of a binary file; returns the offset after it.
template <bool Swap>
std::uint64_t readBinaryVertices(ByteSource& source, std::uint64_t offset, const PlyElement& vertex,
  const VertexPlan& plan, PointCloud& cloud, Progress* progress)
{
  const std::size_t n = cloud.size();
  const auto& props = vertex.properties;
  if (n == 0)
    return offset;
  if (!plan.fixedSize)
  {
    // Rare layout (lists inside vertices): walk each record.
    BinaryCursor cursor(source, offset);
    cursor.setContext("the vertex element");
    const std::array<double, 3> origin = cloud.origin();
    for (std::size_t r = 0; r < n; ++r)
    {
      for (std::size_t i = 0; i < props.size(); ++i)
      {
        const PlyProperty& p = props[i];
        if (p.isList)
        {
          skipList<Swap>(cursor, p);
          continue;
        }
        const char* at = cursor.take(scalarSize(p.type));
        if (plan.coordinate[i] >= 0)
        {
          const int k = plan.coordinate[i];
          cloud.xyz()[3 * r + static_cast<std::size_t>(k)] =
            static_cast<float>(loadAsDouble<Swap>(at, p.type) - origin[static_cast<std::size_t>(k)]);
        }
        else
        {
          Column& c = cloud.columns()[static_cast<std::size_t>(plan.column[i])];
          c.visit([&](auto* out) { out[r] = loadScalar<std::remove_pointer_t<decltype(out)>, Swap>(at); });
        }
      }
      if (r % 65536 == 0)
        reportProgress(progress, static_cast<double>(r) / static_cast<double>(n));
    }
    return cursor.position();
  }

  const std::size_t stride = plan.stride;
  const std::uint64_t available = source.size() - std::min(source.size(), offset);
  if (n > available / stride)
    throw FileError(source.name(),
      "the header declares " + plural(n, "vertex") + " of " + std::to_string(stride) +
        " bytes but only " + std::to_string(available) +
        " bytes follow it (the file is truncated)");

  // One parallel loop over the whole element: each task reads its own slice of the file into
  // its thread's reused buffer (pread is positional) and deinterleaves it, so reading and
  // deinterleaving overlap on every core with a single synchronisation at the end.
  const std::size_t perTask = std::max<std::size_t>(1, kTaskBytes / stride);
  const std::size_t tasks = (n + perTask - 1) / perTask;
  tbb::enumerable_thread_specific<Array<char>> scratch;
  std::array<double, 3> origin = cloud.origin();
  for (int attempt = 0; attempt < 2; ++attempt)
  {
    FixedRecordReader<Swap> reader(vertex, plan, cloud, origin);
    std::atomic<std::size_t> done{ 0 };
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, tasks, 1),
      [&](const tbb::blocked_range<std::size_t>& range) {
        Array<char>& buffer = scratch.local();
        for (std::size_t t = range.begin(); t < range.end(); ++t)
        {
          const std::size_t first = t * perTask;
          const std::size_t count = std::min(perTask, n - first);
          std::size_t length = count * stride;
          const char* data = source.viewAt(offset + first * stride, length, buffer);
          if (length < count * stride)
            throw FileError(source.name(), "ended early while being read");
          for (std::size_t b = 0; b < count; b += kBlockRecords)
            reader.block(data + b * stride, first + b, std::min(kBlockRecords, count - b));
          const std::size_t total = done.fetch_add(count) + count;
          if (progress)
            reportProgress(progress, static_cast<double>(total) / static_cast<double>(n));
        }
      });
    bool again = false;
    for (int k = 0; k < 3; ++k)
      if (reader.inexact(k))
      {
        origin[static_cast<std::size_t>(k)] = 0; // float input is always exact around 0
        again = true;
      }
    if (!again)
      break;
    cloud.setOrigin(origin);
  }
  return offset + static_cast<std::uint64_t>(n) * stride;
}

template <bool Swap>
std::uint64_t skipBinaryElement(ByteSource& source, std::uint64_t offset, const PlyElement& e)
{
  if (!e.hasLists())
  {
    const std::uint64_t available = source.size() - std::min(source.size(), offset);
    const std::size_t stride = e.stride();
    if (stride > 0 && e.count > available / stride)
      throw FileError(source.name(), "the header declares " + plural(e.count, "record") +
          " in element '" + e.name + "' but the file ends before them (truncated)");
    return offset + e.count * stride;
  }
  BinaryCursor cursor(source, offset);
  cursor.setContext("element '" + e.name + "'");
  skipRecordsWithLists<Swap>(cursor, e, e.count);
  return cursor.position();
}

/// Reads the first vertex's coordinates (binary) to choose the origin.
template <bool Swap>
std::array<double, 3> firstBinaryVertex(ByteSource& source, std::uint64_t offset,
  const PlyElement& vertex, const VertexPlan& plan)
{
  std::array<double, 3> first{ 0, 0, 0 };
  if (!plan.fixedSize)
  {
    // Coordinates may sit behind lists: walk the first record.
    BinaryCursor cursor(source, offset);
    cursor.setContext("the vertex element");
    for (std::size_t i = 0; i < vertex.properties.size(); ++i)
    {
      const PlyProperty& p = vertex.properties[i];
      if (p.isList)
      {
        skipList<Swap>(cursor, p);
        continue;
      }
      const char* at = cursor.take(scalarSize(p.type));
      if (plan.coordinate[i] >= 0)
        first[static_cast<std::size_t>(plan.coordinate[i])] = loadAsDouble<Swap>(at, p.type);
    }
    return first;
  }
  std::size_t length = plan.stride;
  const char* p = source.view(offset, length);
  if (length < plan.stride)
    return first;
  for (int k = 0; k < 3; ++k)
  {
    const auto i = static_cast<std::size_t>(plan.xyz[k]);
    first[static_cast<std::size_t>(k)] = loadAsDouble<Swap>(p + plan.offset[i], vertex.properties[i].type);
  }
  return first;
}

// ---- ascii --------------------------------------------------------------------------------------

bool isDataLine(const char* b, const char* e)
{
  return !text::isBlankLine(b, e);
}

/// Streams `rows` non-blank lines from `reader`, handing blocks of them to parse(begin, end,
/// firstRow, rowCount) in parallel. Leaves the reader just after the last row consumed.
template <class Parse>
void streamAsciiRows(ByteSource& source, LineChunkReader& reader, std::uint64_t rows,
  const std::string& what, Parse&& parse, Progress* progress)
{
  std::uint64_t done = 0;
  while (done < rows)
  {
    const char* begin = nullptr;
    const char* end = nullptr;
    if (!reader.next(begin, end))
      throw FileError(source.name(), "the header declares " + plural(rows, "line") + " of " +
          what + " but the file holds only " + std::to_string(done) + " (the file is truncated)");
    const std::uint64_t chunkStart = reader.offset() - static_cast<std::uint64_t>(end - begin);
    auto blocks = splitLineBlocks(begin, end, isDataLine);
    const std::uint64_t want = rows - done;
    std::uint64_t got = blocks.empty() ? 0 : blocks.back().firstRow + blocks.back().rows;
    if (got > want)
    {
      // The chunk runs into the next element: cut it after row `want`.
      std::size_t b = 0;
      while (blocks[b].firstRow + blocks[b].rows < want)
        ++b;
      std::size_t need = static_cast<std::size_t>(want - blocks[b].firstRow);
      const char* cut = blocks[b].begin;
      forEachLine(blocks[b].begin, blocks[b].end, [&](const char* lb, const char* le) {
        if (need == 0)
          return;
        need -= isDataLine(lb, le);
        cut = le < blocks[b].end ? le + 1 : le;
      });
      blocks[b].rows = static_cast<std::size_t>(want - blocks[b].firstRow);
      blocks[b].end = cut;
      blocks.resize(b + 1);
      reader.seek(chunkStart + static_cast<std::uint64_t>(cut - begin));
      got = want;
    }
    tbb::parallel_for(std::size_t{ 0 }, blocks.size(), [&](std::size_t b) {
      parse(blocks[b].begin, blocks[b].end, static_cast<std::size_t>(done + blocks[b].firstRow),
        blocks[b].rows);
    });
    done += got;
    reportProgress(progress, static_cast<double>(done) / static_cast<double>(rows));
  }
}

/// Parses one vertex line: columns are stored at `row`, coordinates returned as doubles.
/// Returns an empty string or what is wrong with the line.
std::string parseAsciiVertex(const char* p, const char* end, const PlyElement& vertex,
  const VertexPlan& plan, PointCloud& cloud, std::size_t row, double xyz[3])
{
  const auto& props = vertex.properties;
  for (std::size_t i = 0; i < props.size(); ++i)
  {
    const PlyProperty& prop = props[i];
    p = text::skipBlanks(p, end);
    if (p == end)
      return "has " + std::to_string(i) + " values, the header declares " + std::to_string(props.size());
    if (prop.isList)
    {
      std::uint64_t count = 0;
      if (!text::parseNumber(p, end, count))
        return "has an invalid list length for '" + prop.name + "'";
      for (std::uint64_t j = 0; j < count; ++j)
      {
        p = text::skipBlanks(p, end);
        if (p == end)
          return "ends inside the list '" + prop.name + "'";
        while (p < end && !text::isBlank(*p))
          ++p;
      }
      continue;
    }
    bool ok = true;
    if (plan.coordinate[i] >= 0)
      visitScalarType(prop.type, [&](auto v) {
        ok = text::parseNumber(p, end, v);
        xyz[plan.coordinate[i]] = static_cast<double>(v);
      });
    else
      cloud.columns()[static_cast<std::size_t>(plan.column[i])].visit([&](auto* out) {
        ok = text::parseNumber(p, end, out[row]);
      });
    if (!ok || (p < end && !text::isBlank(*p)))
      return "has an invalid " + std::string(scalarTypeName(prop.type)) + " value for '" +
        prop.name + "'";
  }
  if (text::skipBlanks(p, end) != end)
    return "has more values than the header declares";
  return {};
}

std::uint64_t readAsciiVertices(ByteSource& source, std::uint64_t offset, const PlyElement& vertex,
  const VertexPlan& plan, PointCloud& cloud, Progress* progress)
{
  const std::size_t n = cloud.size();
  if (n == 0)
    return offset;
  std::array<bool, 3> floatCoordinate{};
  for (int k = 0; k < 3; ++k)
    floatCoordinate[static_cast<std::size_t>(k)] =
      vertex.properties[static_cast<std::size_t>(plan.xyz[k])].type == ScalarType::Float32;

  for (int attempt = 0; attempt < 2; ++attempt)
  {
    const std::array<double, 3> origin = cloud.origin();
    std::atomic<bool> inexact[3] = { false, false, false };
    std::vector<std::pair<std::size_t, std::string>> errors;
    std::mutex errorMutex;
    LineChunkReader reader(source, offset);
    streamAsciiRows(source, reader, n, "vertices",
      [&](const char* begin, const char* end, std::size_t firstRow, std::size_t rows) {
        std::size_t row = firstRow;
        const std::size_t last = firstRow + rows;
        bool blockInexact[3] = { false, false, false };
        forEachLine(begin, end, [&](const char* lb, const char* le) {
          if (row >= last || !isDataLine(lb, le))
            return;
          double xyz[3] = { 0, 0, 0 };
          std::string problem = parseAsciiVertex(lb, le, vertex, plan, cloud, row, xyz);
          if (!problem.empty())
          {
            std::lock_guard<std::mutex> lock(errorMutex);
            errors.emplace_back(row, std::move(problem));
          }
          float* out = cloud.xyz() + 3 * row;
          for (std::size_t k = 0; k < 3; ++k)
          {
            out[k] = static_cast<float>(xyz[k] - origin[k]);
            blockInexact[k] |= floatCoordinate[k] && static_cast<double>(out[k]) + origin[k] != xyz[k];
          }
          ++row;
        });
        for (int k = 0; k < 3; ++k)
          if (blockInexact[k])
            inexact[k].store(true);
      },
      progress);
    if (!errors.empty())
    {
      auto first = std::min_element(errors.begin(), errors.end());
      throw FileError(source.name(), "vertex " + std::to_string(first->first) + " " + first->second);
    }
    std::array<double, 3> next = origin;
    bool again = false;
    for (std::size_t k = 0; k < 3; ++k)
      if (inexact[k].load())
      {
        next[k] = 0;
        again = true;
      }
    if (!again)
      return reader.offset();
    cloud.setOrigin(next);
  }
  return offset; // not reached: the second attempt is exact
}

std::array<double, 3> firstAsciiVertex(ByteSource& source, std::uint64_t offset,
  const PlyElement& vertex, const VertexPlan& plan, PointCloud& cloud)
{
  LineChunkReader reader(source, offset, 1 << 16);
  const char* begin = nullptr;
  const char* end = nullptr;
  double xyz[3] = { 0, 0, 0 };
  bool found = false;
  while (!found && reader.next(begin, end))
    forEachLine(begin, end, [&](const char* lb, const char* le) {
      if (found || !isDataLine(lb, le))
        return;
      found = true;
      std::string problem = parseAsciiVertex(lb, le, vertex, plan, cloud, 0, xyz);
      if (!problem.empty())
        throw FileError(source.name(), "vertex 0 " + problem);
    });
  return { xyz[0], xyz[1], xyz[2] };
}

std::uint64_t skipAsciiElement(ByteSource& source, std::uint64_t offset, const PlyElement& e)
{
  LineChunkReader reader(source, offset);
  streamAsciiRows(source, reader, e.count, "element '" + e.name + "'",
    [](const char*, const char*, std::size_t, std::size_t) {}, nullptr);
  return reader.offset();
}

// ---- the reader ---------------------------------------------------------------------------------

std::string joinLines(const std::vector<std::string>& lines)
{
  std::string s;
  for (const auto& l : lines)
  {
    if (!s.empty())
      s += '\n';
    s += l;
  }
  return s;
}

template <bool Swap>
std::uint64_t readBinaryBody(ByteSource& source, const PlyHeader& header, const VertexPlan& plan,
  PointCloud& cloud, Progress* progress)
{
  std::uint64_t offset = header.bodyOffset;
  for (std::size_t e = 0; e < header.elements.size(); ++e)
  {
    const PlyElement& element = header.elements[e];
    if (e != header.vertexElement)
    {
      offset = skipBinaryElement<Swap>(source, offset, element);
      continue;
    }
    if (cloud.size() > 0)
    {
      const auto first = firstBinaryVertex<Swap>(source, offset, element, plan);
      cloud.setOrigin({ originComponent(first[0]), originComponent(first[1]), originComponent(first[2]) });
    }
    offset = readBinaryVertices<Swap>(source, offset, element, plan, cloud, progress);
  }
  return offset;
}

PointCloud readPlySource(ByteSource& source, Progress* progress)
{
  if (progress)
    progress->setStage("Reading PLY");
  const PlyHeader header = parsePlyHeader(source);
  const PlyElement& vertex = header.elements[header.vertexElement];
  const VertexPlan plan = planVertex(vertex, source.name());

  // Refuse counts the file cannot hold before allocating anything for them.
  const std::uint64_t body = source.size() - std::min(source.size(), header.bodyOffset);
  const std::uint64_t minBytes = header.encoding == PlyEncoding::Ascii
    ? 2 * std::max<std::size_t>(1, vertex.properties.size())
    : std::max<std::size_t>(1, plan.stride);
  if (vertex.count > body / minBytes + (header.encoding == PlyEncoding::Ascii ? 1 : 0))
    throw FileError(source.name(), "the header declares " + plural(vertex.count, "vertex") +
        " but only " + std::to_string(body) + " bytes follow it (the file is truncated)");

  PointCloud cloud;
  cloud.resize(static_cast<std::size_t>(vertex.count));
  for (std::size_t i = 0; i < vertex.properties.size(); ++i)
    if (plan.column[i] >= 0)
      cloud.addColumn(vertex.properties[i].name, vertex.properties[i].type);
  adviseHugePages(cloud.xyz(), 3 * sizeof(float) * cloud.size());
  for (auto& c : cloud.columns())
    adviseHugePages(c.data(), c.bytes());

  if (header.encoding == PlyEncoding::Ascii)
  {
    std::uint64_t offset = header.bodyOffset;
    for (std::size_t e = 0; e < header.elements.size(); ++e)
    {
      if (e != header.vertexElement)
      {
        offset = skipAsciiElement(source, offset, header.elements[e]);
        continue;
      }
      if (cloud.size() > 0)
      {
        const auto first = firstAsciiVertex(source, offset, vertex, plan, cloud);
        cloud.setOrigin({ originComponent(first[0]), originComponent(first[1]), originComponent(first[2]) });
      }
      offset = readAsciiVertices(source, offset, vertex, plan, cloud, progress);
    }
  }
  else if ((header.encoding == PlyEncoding::BinaryLittleEndian) == kHostIsLittleEndian)
    readBinaryBody<false>(source, header, plan, cloud, progress);
  else
    readBinaryBody<true>(source, header, plan, cloud, progress);

  auto& meta = cloud.metadata();
  meta["ply.format"] = plyEncodingName(header.encoding);
  bool doubleXyz = false;
  for (int k = 0; k < 3; ++k)
    doubleXyz |= vertex.properties[static_cast<std::size_t>(plan.xyz[k])].type == ScalarType::Float64;
  meta["ply.xyz_type"] = doubleXyz ? "double" : "float";
  if (!header.comments.empty())
    meta["ply.comments"] = joinLines(header.comments);
  if (!header.objInfo.empty())
    meta["ply.obj_info"] = joinLines(header.objInfo);
  reportProgress(progress, 1.0);
  return cloud;
}

} // namespace

PointCloud readPly(const std::filesystem::path& file, Progress* progress)
{
  FileByteSource source(file);
  return readPlySource(source, progress);
}

PointCloud readPlyBuffer(const void* data, std::size_t size, const std::string& name)
{
  MemoryByteSource source(data, size, name);
  return readPlySource(source, nullptr);
}

void writePly(const PointCloud& cloud, const std::filesystem::path& file, PlyEncoding encoding,
  Progress* progress)
{
  PlyWriter(cloud, encoding).write(file, progress);
}

} // namespace trestle
