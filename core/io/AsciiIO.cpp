// ASCII XYZ/TXT/CSV as CloudCompare writes them ("//X Y Z R G B intensity ...", an optional point
// count line, 12 decimals, space/comma/semicolon/tab separators) and as people type them.
//
// Layout: an optional names line (starting with "//", or a first line that is not numeric), an
// optional line holding only the point count (checked against the rows found), then one row per
// point. Blank lines and lines starting with '#' or "//" are skipped. The delimiter is detected
// on the first row: ';', else ',', else blanks (spaces or tabs). x, y, z are the columns named so
// (any case) or else the first three. Other columns become float attributes named from the header
// or scalar_field_N; R, G, B become red, green, blue. Colours and class fields are uchar when they
// hold integers 0..255; a column becomes double when some value needs more precision than float
// holds at the number of decimals it was written with.
//
// Two passes over the file (count rows, then parse them in parallel straight into the columns),
// each streaming chunks through one buffer. A file with a names line and no rows is a valid empty
// cloud; a file with neither is refused as empty.
#include "core/io/AsciiIO.h"

#include "core/io/FileByteSource.h"
#include "core/io/HugePages.h"
#include "core/io/LineBlocks.h"
#include "core/io/LineChunkReader.h"
#include "core/io/MemoryByteSource.h"
#include "core/io/OutputFile.h"
#include "core/io/TextRowWriter.h"
#include "core/util/Error.h"
#include "core/util/Log.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>

namespace trestle
{
namespace
{
bool isCommentLine(const char* b, const char* e)
{
  b = text::skipBlanks(b, e);
  return b < e && (*b == '#' || (*b == '/' && b + 1 < e && b[1] == '/'));
}

bool isDataRow(const char* b, const char* e)
{
  return !text::isBlankLine(b, e) && !isCommentLine(b, e);
}

std::string lower(std::string s)
{
  for (auto& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(std::string_view s)
{
  std::size_t b = 0, e = s.size();
  while (b < e && (text::isBlank(s[b]) || s[b] == '\n'))
    ++b;
  while (e > b && (text::isBlank(s[e - 1]) || s[e - 1] == '\n'))
    --e;
  return std::string(s.substr(b, e - b));
}

/// Splits a line at `delimiter` (0 = runs of blanks).
std::vector<std::string> splitFields(std::string_view line, char delimiter)
{
  std::vector<std::string> out;
  if (delimiter == 0)
  {
    std::size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && text::isBlank(line[i]))
        ++i;
      std::size_t j = i;
      while (j < line.size() && !text::isBlank(line[j]))
        ++j;
      if (j > i)
        out.emplace_back(line.substr(i, j - i));
      i = j;
    }
    return out;
  }
  std::size_t i = 0;
  for (;;)
  {
    const std::size_t j = line.find(delimiter, i);
    out.push_back(trim(line.substr(i, j == std::string_view::npos ? std::string_view::npos : j - i)));
    if (j == std::string_view::npos)
      break;
    i = j + 1;
  }
  return out;
}

char detectDelimiter(std::string_view row)
{
  if (row.find(';') != std::string_view::npos)
    return ';';
  if (row.find(',') != std::string_view::npos)
    return ',';
  return 0;
}

const char* delimiterName(char d)
{
  return d == ';' ? "semicolon" : d == ',' ? "comma" : "blank";
}

bool isNumber(const std::string& token)
{
  const char* p = token.data();
  const char* e = p + token.size();
  double v = 0;
  return !token.empty() && text::parseNumber(p, e, v) && p == e;
}

/// Decimal places a number was written with (negative for large exponents), for the float test.
int writtenDecimals(const char* b, const char* e)
{
  int decimals = 0;
  const char* dot = nullptr;
  const char* p = b;
  for (; p < e && *p != 'e' && *p != 'E'; ++p)
    if (*p == '.')
      dot = p;
  if (dot)
    decimals = static_cast<int>(p - dot - 1);
  if (p < e)
  {
    int exponent = 0;
    const char* q = p + 1;
    if (q < e && *q == '+')
      ++q;
    std::from_chars(q, e, exponent);
    decimals -= exponent;
  }
  return decimals;
}

/// Half a unit of the last written decimal place: how far float may be from the written value.
double halfUnitOfLastDecimal(int decimals)
{
  static const auto table = [] {
    std::array<double, 81> t{};
    for (int d = -40; d <= 40; ++d)
      t[static_cast<std::size_t>(d + 40)] = 0.5 * std::pow(10.0, -d);
    return t;
  }();
  return table[static_cast<std::size_t>(std::clamp(decimals, -40, 40) + 40)];
}

/// What the first lines of the file say.
struct AsciiLayout
{
  std::uint64_t dataOffset = 0; ///< first byte after the header lines
  std::vector<std::string> names; ///< from the names line, possibly empty
  std::optional<std::uint64_t> declaredCount;
  char delimiter = 0;
  std::size_t columns = 0; ///< values per row (0 when there are no rows)
  std::string firstRow;
  bool plainHeader = false; ///< a names line without "//"
  bool binary = false; ///< the first content line holds control characters
};

AsciiLayout readLayout(ByteSource& source)
{
  AsciiLayout layout;
  LineChunkReader reader(source, 0, 1 << 16);
  const char* begin = nullptr;
  const char* end = nullptr;
  std::uint64_t chunkStart = 0;
  std::string headerLine;
  bool sawContent = false;
  bool done = false;
  while (!done && reader.next(begin, end))
  {
    chunkStart = reader.offset() - static_cast<std::uint64_t>(end - begin);
    forEachLine(begin, end, [&](const char* lb, const char* le) {
      if (done)
        return;
      const std::uint64_t after = chunkStart + static_cast<std::uint64_t>(le - begin) + (le < end ? 1 : 0);
      if (text::isBlankLine(lb, le))
      {
        if (!sawContent)
          layout.dataOffset = after;
        return;
      }
      const std::string line = trim(std::string_view(lb, static_cast<std::size_t>(le - lb)));
      if (std::any_of(line.begin(), line.end(), [](char c) {
            const auto u = static_cast<unsigned char>(c);
            return (u < 0x20 && c != '\t') || u == 0x7f;
          }))
      {
        layout.binary = true;
        done = true;
        return;
      }
      if (isCommentLine(lb, le))
      {
        if (!sawContent && headerLine.empty() && line.rfind("//", 0) == 0)
          headerLine = line.substr(2);
        if (!sawContent)
          layout.dataOffset = after;
        return;
      }
      const char d = detectDelimiter(line);
      const auto fields = splitFields(line, d);
      const bool numeric = std::all_of(fields.begin(), fields.end(), isNumber);
      if (!sawContent && headerLine.empty() && !numeric)
      {
        headerLine = line; // a plain names line
        layout.plainHeader = true;
        layout.dataOffset = after;
        return;
      }
      sawContent = true;
      std::uint64_t count = 0;
      const char* p = line.data();
      if (!layout.declaredCount && fields.size() == 1 && line.find_first_of(".eE-") == std::string::npos &&
        text::parseNumber(p, line.data() + line.size(), count) && p == line.data() + line.size())
      {
        layout.declaredCount = count; // CloudCompare's -ADD_PTS_COUNT, PTS files
        layout.dataOffset = after;
        return;
      }
      layout.firstRow = line;
      layout.delimiter = d;
      layout.columns = fields.size();
      done = true;
    });
  }
  if (!headerLine.empty())
  {
    const char d = layout.columns ? layout.delimiter : detectDelimiter(headerLine);
    layout.names = splitFields(headerLine, d);
    if (layout.columns && layout.names.size() != layout.columns && d != 0)
      layout.names = splitFields(headerLine, 0);
  }
  return layout;
}

struct ColumnPlan
{
  std::size_t field = 0; ///< position in the row
  std::string name;
  bool byteCandidate = false; ///< R, G, B or a class field: uchar when values fit
};

/// Per-column facts gathered while parsing, to choose each attribute's type afterwards.
struct ColumnFacts
{
  std::atomic<bool> needsDouble{ false };
  std::atomic<bool> notByte{ false }; ///< some value is not an integer in 0..255
};

/// Refuses what is not a text cloud; the values per row.
std::size_t checkLayout(const AsciiLayout& layout, const ByteSource& source)
{
  const std::string& name = source.name();
  if (layout.binary)
    throw FileError(name, "is not a text point cloud (it holds binary data)");
  if (layout.columns == 0 && layout.plainHeader)
  {
    // One line of words and nothing else is not a cloud, unless it names x, y and z.
    std::set<std::string> names;
    for (const auto& n : layout.names)
      names.insert(lower(n));
    if (!names.count("x") || !names.count("y") || !names.count("z"))
      throw FileError(name, "holds no rows of numbers");
  }
  if (layout.columns == 0 && layout.names.empty())
    throw FileError(name, source.size() == 0 ? "is empty" : "holds no points and no header line");
  const std::size_t columns = layout.columns ? layout.columns : layout.names.size();
  if (columns < 3)
    throw FileError(name, "rows need at least 3 values (x y z); the first has " + std::to_string(columns));
  if (!layout.names.empty() && layout.names.size() != columns)
    log::warning(name + ": the header names " + std::to_string(layout.names.size()) +
      " columns but rows hold " + std::to_string(columns) + "; unnamed ones are scalar_field_N");
  return columns;
}

/// Which fields are x, y and z (named so in the header, else the first three), and what the
/// others are called (unique names; R, G, B and class fields may become bytes).
std::vector<ColumnPlan> planColumns(const AsciiLayout& layout, std::size_t columns, std::size_t axis[3])
{
  axis[0] = 0, axis[1] = 1, axis[2] = 2;
  std::vector<std::string> lowerNames;
  for (const auto& n : layout.names)
    lowerNames.push_back(lower(n));
  for (std::size_t k = 0; k < 3; ++k)
  {
    const std::string want(1, "xyz"[k]);
    auto it = std::find(lowerNames.begin(), lowerNames.end(), want);
    if (it != lowerNames.end() && static_cast<std::size_t>(it - lowerNames.begin()) < columns)
      axis[k] = static_cast<std::size_t>(it - lowerNames.begin());
  }
  if (axis[0] == axis[1] || axis[1] == axis[2] || axis[0] == axis[2])
    axis[0] = 0, axis[1] = 1, axis[2] = 2;
  std::vector<ColumnPlan> plans;
  std::set<std::string> used = { "x", "y", "z" };
  int unnamed = 0;
  for (std::size_t f = 0; f < columns; ++f)
  {
    if (f == axis[0] || f == axis[1] || f == axis[2])
      continue;
    ColumnPlan plan;
    plan.field = f;
    std::string n = f < layout.names.size() ? layout.names[f] : std::string();
    std::replace_if(n.begin(), n.end(), [](char c) { return text::isBlank(c) || c == ',' || c == ';'; }, '_');
    const std::string ln = lower(n);
    if (ln == "r" || ln == "g" || ln == "b" || ln == "red" || ln == "green" || ln == "blue")
    {
      n = ln[0] == 'r' ? "red" : ln[0] == 'g' ? "green" : "blue";
      plan.byteCandidate = true;
    }
    // Class fields come back as uchar (as LAS, PLY and SPT tooling hold them) when they fit.
    plan.byteCandidate = plan.byteCandidate || isLabelFieldName(n) || isPredictionFieldName(n);
    if (n.empty())
      n = "scalar_field_" + std::to_string(++unnamed);
    std::string unique = n;
    for (int i = 2; used.count(unique); ++i)
      unique = n + "_" + std::to_string(i);
    used.insert(unique);
    plan.name = unique;
    plans.push_back(plan);
  }
  return plans;
}

/// Pass 1: the data rows of the file.
std::uint64_t countRows(ByteSource& source, const AsciiLayout& layout)
{
  std::uint64_t rows = 0;
  LineChunkReader reader(source, layout.dataOffset);
  const char* b = nullptr;
  const char* e = nullptr;
  while (reader.next(b, e))
  {
    auto blocks = splitLineBlocks(b, e, isDataRow);
    if (!blocks.empty())
      rows += blocks.back().firstRow + blocks.back().rows;
  }
  if (layout.declaredCount && *layout.declaredCount != rows)
    throw FileError(source.name(), "the header declares " + std::to_string(*layout.declaredCount) +
        " points but the file holds " + std::to_string(rows) +
        (rows < *layout.declaredCount ? " (the file is truncated)" : ""));
  return rows;
}

/// Where pass 2 puts what it parses, and the first bad row it met.
struct ParseTargets
{
  std::size_t columns = 0;
  char delimiter = 0;
  std::vector<int> target; ///< per field: -1..-3 = x, y, z; >= 0 = attribute index
  std::array<double, 3> origin{ 0, 0, 0 };
  float* xyz = nullptr;
  const std::vector<ColumnPlan>* plans = nullptr;
  std::vector<Array<double>>* values = nullptr;
  std::vector<ColumnFacts>* facts = nullptr;
  std::mutex errorMutex;
  std::pair<std::uint64_t, std::string> firstError{ std::numeric_limits<std::uint64_t>::max(), {} };
};

/// One row's fields into the targets; an empty text, or what is wrong with the row.
std::string parseRow(ParseTargets& t, std::size_t row, const char* lb, const char* le,
  std::vector<char>& blockNeedsDouble, std::vector<char>& blockNotByte)
{
  const char* p = lb;
  std::size_t f = 0;
  for (; f < t.columns; ++f)
  {
    p = text::skipBlanks(p, le);
    if (f > 0 && t.delimiter != 0)
    {
      if (p == le || *p != t.delimiter)
        break;
      p = text::skipBlanks(p + 1, le);
    }
    const char* start = p;
    double v = 0;
    if (!text::parseNumber(p, le, v))
    {
      if (p < le && *p != t.delimiter)
        return "value " + std::to_string(f + 1) + " is not a number";
      break;
    }
    const int target = t.target[f];
    if (target < 0)
    {
      const auto k = static_cast<std::size_t>(-1 - target);
      t.xyz[3 * row + k] = static_cast<float>(v - t.origin[k]);
      continue;
    }
    const auto c = static_cast<std::size_t>(target);
    (*t.values)[c][row] = v;
    if (!blockNeedsDouble[c])
    {
      const double asFloat = static_cast<double>(static_cast<float>(v));
      blockNeedsDouble[c] = std::isfinite(v) &&
        std::fabs(asFloat - v) > halfUnitOfLastDecimal(writtenDecimals(start, p));
    }
    if ((*t.plans)[c].byteCandidate && !blockNotByte[c])
      blockNotByte[c] = !(v >= 0 && v <= 255 && v == std::floor(v));
  }
  if (f < t.columns)
    return "has " + std::to_string(f) + " values, the first row has " + std::to_string(t.columns);
  if (text::skipBlanks(p, le) != le)
    return "has more values than the first row (" + std::to_string(t.columns) + ")";
  return {};
}

/// Pass 2: every row, blocks of lines in parallel.
void parseRows(ByteSource& source, const AsciiLayout& layout, std::uint64_t rows, ParseTargets& t,
  Progress* progress)
{
  const std::size_t attributes = t.plans->size();
  std::uint64_t done = 0;
  LineChunkReader reader(source, layout.dataOffset);
  const char* b = nullptr;
  const char* e = nullptr;
  while (reader.next(b, e))
  {
    auto blocks = splitLineBlocks(b, e, isDataRow);
    tbb::parallel_for(std::size_t{ 0 }, blocks.size(), [&](std::size_t bi) {
      std::size_t row = static_cast<std::size_t>(done + blocks[bi].firstRow);
      std::vector<char> blockNeedsDouble(attributes, 0), blockNotByte(attributes, 0);
      forEachLine(blocks[bi].begin, blocks[bi].end, [&](const char* lb, const char* le) {
        if (!isDataRow(lb, le))
          return;
        const std::string problem = parseRow(t, row, lb, le, blockNeedsDouble, blockNotByte);
        if (!problem.empty())
        {
          std::lock_guard<std::mutex> lock(t.errorMutex);
          if (row < t.firstError.first)
            t.firstError = { row, problem };
        }
        ++row;
      });
      for (std::size_t c = 0; c < attributes; ++c)
      {
        if (blockNeedsDouble[c])
          (*t.facts)[c].needsDouble.store(true);
        if (blockNotByte[c])
          (*t.facts)[c].notByte.store(true);
      }
    });
    if (!blocks.empty())
      done += blocks.back().firstRow + blocks.back().rows;
    reportProgress(progress, 0.9 * static_cast<double>(done) / static_cast<double>(rows));
  }
  if (!t.firstError.second.empty())
    throw FileError(source.name(), "row " + std::to_string(t.firstError.first + 1) + " " + t.firstError.second);
  if (done != rows)
    throw FileError(source.name(), "changed while being read");
}

/// The origin comes from the first row: the reader keeps millimetres within ~16 km of it.
std::array<double, 3> originOfFirstRow(const AsciiLayout& layout, const std::size_t axis[3])
{
  const auto first = splitFields(layout.firstRow, layout.delimiter);
  std::array<double, 3> origin{ 0, 0, 0 };
  for (std::size_t k = 0; k < 3; ++k)
  {
    double v = 0;
    const char* p = first[axis[k]].data();
    if (text::parseNumber(p, first[axis[k]].data() + first[axis[k]].size(), v) && std::isfinite(v) &&
      std::fabs(v) >= 4096)
      origin[k] = std::round(v);
  }
  return origin;
}

/// Each attribute gets the narrowest type that holds what the file wrote.
void addAttributes(PointCloud& cloud, const std::vector<ColumnPlan>& plans,
  std::vector<Array<double>>& values, const std::vector<ColumnFacts>& facts)
{
  for (std::size_t c = 0; c < plans.size(); ++c)
  {
    const bool byte = plans[c].byteCandidate && !facts[c].notByte.load();
    const ScalarType type = byte ? ScalarType::UInt8
      : facts[c].needsDouble.load() ? ScalarType::Float64 : ScalarType::Float32;
    Column& column = cloud.addColumn(plans[c].name, type);
    const double* src = values[c].data();
    column.visit([&](auto* out) {
      using T = std::remove_pointer_t<decltype(out)>;
      parallelForBlocks(cloud.size(), [&](std::size_t b, std::size_t e) {
        for (std::size_t i = b; i < e; ++i)
          out[i] = static_cast<T>(src[i]);
      });
    });
    values[c].clear();
  }
}

PointCloud readAsciiSource(ByteSource& source, Progress* progress)
{
  if (progress)
    progress->setStage("Reading ASCII");
  const AsciiLayout layout = readLayout(source);
  const std::size_t columns = checkLayout(layout, source);
  std::size_t axis[3];
  const std::vector<ColumnPlan> plans = planColumns(layout, columns, axis);
  const std::uint64_t rows = countRows(source, layout);

  PointCloud cloud;
  cloud.resize(static_cast<std::size_t>(rows));
  adviseHugePages(cloud.xyz(), 3 * sizeof(float) * cloud.size());
  std::vector<Array<double>> values(plans.size());
  for (auto& v : values)
  {
    v = Array<double>(static_cast<std::size_t>(rows));
    adviseHugePages(v.data(), v.bytes());
  }
  std::vector<ColumnFacts> facts(plans.size());
  if (rows > 0)
  {
    ParseTargets t;
    t.columns = columns;
    t.delimiter = layout.delimiter;
    t.origin = originOfFirstRow(layout, axis);
    cloud.setOrigin(t.origin);
    t.target.assign(columns, 0);
    for (std::size_t k = 0; k < 3; ++k)
      t.target[axis[k]] = -1 - static_cast<int>(k);
    for (std::size_t c = 0; c < plans.size(); ++c)
      t.target[plans[c].field] = static_cast<int>(c);
    t.xyz = cloud.xyz();
    t.plans = &plans;
    t.values = &values;
    t.facts = &facts;
    parseRows(source, layout, rows, t, progress);
  }
  addAttributes(cloud, plans, values, facts);
  cloud.metadata()["ascii.delimiter"] = delimiterName(layout.delimiter);
  reportProgress(progress, 1.0);
  return cloud;
}

std::size_t maxTextChars(ScalarType t)
{
  return t == ScalarType::Float64 ? 25 : t == ScalarType::Float32 ? 16 : 21;
}

std::string headerName(const std::string& n)
{
  return n == "red" ? "R" : n == "green" ? "G" : n == "blue" ? "B" : n;
}
} // namespace

PointCloud readAscii(const std::filesystem::path& file, Progress* progress)
{
  FileByteSource source(file);
  return readAsciiSource(source, progress);
}

PointCloud readAsciiBuffer(const void* data, std::size_t size, const std::string& name)
{
  MemoryByteSource source(data, size, name);
  return readAsciiSource(source, nullptr);
}

void writeAscii(const PointCloud& cloud, const std::filesystem::path& file,
  const WriteOptions& options, Progress* progress)
{
  const char d = options.asciiDelimiter;
  if (d != ' ' && d != ',' && d != ';' && d != '\t')
    throw FileError(file, std::string("unsupported ASCII delimiter '") + d + "'");
  const int precision = std::clamp(options.asciiPrecision, 0, 12);
  if (progress)
    progress->setStage("Writing ASCII");

  struct Field
  {
    std::string name;
    const Column* column = nullptr;
    const std::uint8_t* classes = nullptr;
  };
  std::vector<Field> fields;
  for (const auto& c : cloud.columns())
    fields.push_back({ headerName(c.name()), &c, nullptr });
  if (cloud.hasLabels())
    fields.push_back({ cloud.labelOrigin().name, nullptr, cloud.labels() });
  if (cloud.hasPrediction())
    fields.push_back({ cloud.predictionOrigin().name, nullptr, cloud.prediction() });

  OutputFile out(file);
  if (options.asciiHeader)
  {
    std::string h = std::string("//X") + d + "Y" + d + "Z";
    for (const auto& f : fields)
    {
      if (f.name.find(d) != std::string::npos)
        throw FileError(file, "field name '" + f.name + "' contains the delimiter");
      h += d + f.name;
    }
    out.write(h + "\n");
  }
  // Whole integers up to 1e15 with `precision` decimals, sign and point.
  std::size_t maxRow = 3 * (18 + static_cast<std::size_t>(precision)) + 1;
  for (const auto& f : fields)
    maxRow += 1 + (f.column ? maxTextChars(f.column->type()) : 3);
  const auto origin = cloud.origin();
  const float* xyz = cloud.xyz();
  for (std::size_t i = 0; i < 3 * cloud.size(); ++i)
    if (!(std::fabs(origin[i % 3] + static_cast<double>(xyz[i])) < 1e15))
      throw FileError(file, "a coordinate is not finite or too large for ASCII output");

  writeTextRows(out, cloud.size(), maxRow,
    [&](std::size_t first, std::size_t count, char** cursor) {
      for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t i = 0; i < count; ++i)
        {
          const double v = origin[k] + static_cast<double>(xyz[3 * (first + i) + k]);
          char* p = cursor[i];
          p = std::to_chars(p, p + 40, v, std::chars_format::fixed, precision).ptr;
          *p++ = k == 2 && fields.empty() ? '\n' : d;
          cursor[i] = p;
        }
      for (std::size_t f = 0; f < fields.size(); ++f)
      {
        const char end = f + 1 == fields.size() ? '\n' : d;
        auto put = [&](std::size_t i, auto v) {
          char* p = std::to_chars(cursor[i], cursor[i] + 32, v).ptr;
          *p++ = end;
          cursor[i] = p;
        };
        if (fields[f].classes)
          for (std::size_t i = 0; i < count; ++i)
            put(i, static_cast<unsigned>(fields[f].classes[first + i]));
        else
          fields[f].column->visit([&](const auto* src) {
            for (std::size_t i = 0; i < count; ++i)
              put(i, src[first + i]);
          });
      }
    },
    progress);
  out.close();
  reportProgress(progress, 1.0);
}

} // namespace trestle
