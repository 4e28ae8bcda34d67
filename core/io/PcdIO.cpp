// PCD through PCL's PCDReader / PCDWriter over pcl::PCLPointCloud2, so every PCD PCL writes
// (ascii, binary, binary_compressed, any field layout) reads here. Fields become typed columns;
// x, y, z become positions (double x, y, z keep their precision through the cloud's origin).
#include "core/io/PcdIO.h"

#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <sstream>

namespace trestle
{
namespace
{
/// PCL prints its own errors to the console; Trestle reports them as FileErrors instead.
class QuietPcl
{
public:
  QuietPcl()
    : previous_(pcl::console::getVerbosityLevel())
  {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(previous_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

private:
  pcl::console::VERBOSITY_LEVEL previous_;
};

std::optional<ScalarType> scalarTypeOfPcl(std::uint8_t datatype)
{
  using F = pcl::PCLPointField;
  switch (datatype)
  {
    case F::BOOL:
    case F::UINT8:
      return ScalarType::UInt8;
    case F::INT8:
      return ScalarType::Int8;
    case F::INT16:
      return ScalarType::Int16;
    case F::UINT16:
      return ScalarType::UInt16;
    case F::INT32:
      return ScalarType::Int32;
    case F::UINT32:
      return ScalarType::UInt32;
    case F::INT64:
      return ScalarType::Int64;
    case F::UINT64:
      return ScalarType::UInt64;
    case F::FLOAT32:
      return ScalarType::Float32;
    case F::FLOAT64:
      return ScalarType::Float64;
    default:
      return std::nullopt;
  }
}

std::uint8_t pclTypeOf(ScalarType type)
{
  using F = pcl::PCLPointField;
  switch (type)
  {
    case ScalarType::Int8:
      return F::INT8;
    case ScalarType::UInt8:
      return F::UINT8;
    case ScalarType::Int16:
      return F::INT16;
    case ScalarType::UInt16:
      return F::UINT16;
    case ScalarType::Int32:
      return F::INT32;
    case ScalarType::UInt32:
      return F::UINT32;
    case ScalarType::Int64:
      return F::INT64;
    case ScalarType::UInt64:
      return F::UINT64;
    case ScalarType::Float32:
      return F::FLOAT32;
    case ScalarType::Float64:
      break;
  }
  return F::FLOAT64;
}

template<class T>
T loadAt(const std::uint8_t* p) noexcept
{
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

/// Copies one strided field of the blob into a column of the same type.
void copyField(const std::uint8_t* data,
               std::size_t n,
               std::size_t step,
               std::size_t offset,
               Column& column)
{
  column.visit(
    [&](auto* out)
    {
      using T = std::remove_pointer_t<decltype(out)>;
      parallelForBlocks(n,
                        [&](std::size_t b, std::size_t e)
                        {
                          for (std::size_t i = b; i < e; ++i)
                            out[i] = loadAt<T>(data + i * step + offset);
                        });
    });
}

/// World coordinate of point i along one axis, whatever the field's type.
double coordinate(const std::uint8_t* data,
                  std::size_t step,
                  const pcl::PCLPointField& f,
                  std::size_t i)
{
  const std::uint8_t* p = data + i * step + f.offset;
  return f.datatype == pcl::PCLPointField::FLOAT64 ? loadAt<double>(p) : loadAt<float>(p);
}

void readPositions(const pcl::PCLPointCloud2& blob,
                   std::size_t n,
                   const std::array<const pcl::PCLPointField*, 3>& axes,
                   PointCloud& cloud)
{
  const std::uint8_t* data = blob.data.data();
  const std::size_t step = blob.point_step;
  std::array<double, 3> origin{ 0, 0, 0 };
  for (int k = 0; k < 3; ++k)
  {
    if (axes[k]->datatype != pcl::PCLPointField::FLOAT64)
      continue;
    // Doubles: centre the float coordinates on a whole-unit origin inside the data.
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double v = coordinate(data, step, *axes[k], i);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (lo <= hi)
      origin[k] = std::round(0.5 * (lo + hi));
  }
  cloud.setOrigin(origin);
  float* xyz = cloud.xyz();
  parallelForBlocks(n,
                    [&](std::size_t b, std::size_t e)
                    {
                      for (int k = 0; k < 3; ++k)
                        for (std::size_t i = b; i < e; ++i)
                          xyz[3 * i + k] =
                            static_cast<float>(coordinate(data, step, *axes[k], i) - origin[k]);
                    });
}

std::string uniqueName(const PointCloud& cloud, const std::string& base)
{
  if (!cloud.findColumn(base))
    return base;
  for (int i = 1;; ++i)
    if (!cloud.findColumn(base + "_" + std::to_string(i)))
      return base + "_" + std::to_string(i);
}

/// PCL allocates the declared point count while it parses the header; a header that claims far
/// more points than the file can hold is refused here first, from a light reading of the header.
void checkDeclaredSize(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  std::uint64_t points = 0, width = 0, height = 1, values = 0, pointBytes = 0;
  std::vector<std::uint64_t> sizes, counts;
  std::string line, data;
  std::uint64_t headerBytes = 0;
  for (int lines = 0; lines < 64 && std::getline(in, line); ++lines)
  {
    headerBytes += line.size() + 1;
    std::istringstream words(line);
    std::string key;
    words >> key;
    std::uint64_t v = 0;
    if (key == "POINTS")
      words >> points;
    else if (key == "WIDTH")
      words >> width;
    else if (key == "HEIGHT")
      words >> height;
    else if (key == "SIZE")
      while (words >> v)
        sizes.push_back(v);
    else if (key == "COUNT")
      while (words >> v)
        counts.push_back(v);
    else if (key == "DATA")
    {
      words >> data;
      break;
    }
  }
  if (data.empty())
    return; // not a header this check understands; PCL will say what is wrong
  points = std::max(points, width * height);
  for (std::size_t i = 0; i < sizes.size(); ++i)
  {
    const std::uint64_t count = i < counts.size() ? std::max<std::uint64_t>(1, counts[i]) : 1;
    values += count;
    pointBytes += sizes[i] * count;
  }
  std::error_code ec;
  const std::uint64_t fileSize = std::filesystem::file_size(file, ec);
  const std::uint64_t body = !ec && fileSize > headerBytes ? fileSize - headerBytes : 0;
  // An ascii value takes at least two characters (a digit and a separator); LZF, which
  // binary_compressed uses, shrinks data at most about 100 times.
  const bool ascii = data == "ascii";
  const std::uint64_t bytesPerPoint = std::max<std::uint64_t>(1, ascii ? 2 * values : pointBytes);
  const std::uint64_t capacity = data == "binary_compressed" ? body * 100 : body + 1;
  if (points > capacity / bytesPerPoint + 1)
    throw FileError(file,
                    "claims " + std::to_string(points) + " points, but holds only " +
                      std::to_string(body) +
                      " bytes of point data (truncated, or the header is wrong)");
}

const char* encodingName(int dataType)
{
  return dataType == 0 ? "ascii" : (dataType == 1 ? "binary" : "binary_compressed");
}

PointCloud readPcdChecked(const std::filesystem::path& file, Progress* progress)
{
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw FileError(file,
                    std::filesystem::exists(file, ec) ? "is not a regular file" : "no such file");
  if (progress)
    progress->setStage("Reading PCD");
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f sensorOrigin;
  Eigen::Quaternionf sensorOrientation;
  int version = 0, dataType = 0;
  unsigned int dataIndex = 0;
  checkDeclaredSize(file);
  pcl::PCDReader reader;
  {
    QuietPcl quiet;
    if (reader.readHeader(
          file.string(), blob, sensorOrigin, sensorOrientation, version, dataType, dataIndex) < 0)
      throw FileError(file, "is not a valid PCD file (its header could not be parsed)");
    if (reader.read(file.string(), blob, sensorOrigin, sensorOrientation, version) < 0)
      throw FileError(
        file,
        "could not be read as PCD: its data is truncated, corrupt or does not match the header");
  }
  reportProgress(progress, 0.5);
  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (n == 0)
    throw FileError(file, "holds no points");
  if (blob.point_step == 0 || blob.data.size() / blob.point_step < n)
    throw FileError(file, "holds less point data than its header declares");

  std::array<const pcl::PCLPointField*, 3> axes{ nullptr, nullptr, nullptr };
  for (const auto& f : blob.fields)
    for (int k = 0; k < 3; ++k)
      if (f.name == std::string(1, "xyz"[k]) && f.count == 1 &&
          (f.datatype == pcl::PCLPointField::FLOAT32 || f.datatype == pcl::PCLPointField::FLOAT64))
        axes[k] = &f;
  if (!axes[0] || !axes[1] || !axes[2])
    throw FileError(file, "has no float or double x, y, z fields");

  PointCloud cloud;
  cloud.resize(n);
  readPositions(blob, n, axes, cloud);
  const std::uint8_t* data = blob.data.data();
  const std::size_t step = blob.point_step;
  for (const auto& f : blob.fields)
  {
    if (&f == axes[0] || &f == axes[1] || &f == axes[2] || f.name == "_" || f.name.empty())
      continue;
    const auto type = scalarTypeOfPcl(f.datatype);
    if (!type)
      throw FileError(file,
                      "field '" + f.name + "' has an unknown type (" +
                        std::to_string(int(f.datatype)) + ")");
    const std::size_t size = scalarSize(*type);
    if (f.offset + size * std::max<std::uint32_t>(1, f.count) > step)
      throw FileError(file, "field '" + f.name + "' lies outside the point record");
    // PCL packs colour as one 4-byte field: 0xAARRGGBB.
    if ((f.name == "rgb" || f.name == "rgba") && size == 4 && f.count == 1)
    {
      const bool alpha = f.name == "rgba";
      std::uint8_t* channels[4] = { nullptr, nullptr, nullptr, nullptr };
      const char* names[4] = { "red", "green", "blue", "alpha" };
      for (int c = 0; c < (alpha ? 4 : 3); ++c)
        channels[c] =
          cloud.addColumn(uniqueName(cloud, names[c]), ScalarType::UInt8).as<std::uint8_t>();
      parallelForBlocks(n,
                        [&](std::size_t b, std::size_t e)
                        {
                          for (std::size_t i = b; i < e; ++i)
                          {
                            const auto v = loadAt<std::uint32_t>(data + i * step + f.offset);
                            channels[0][i] = static_cast<std::uint8_t>(v >> 16);
                            channels[1][i] = static_cast<std::uint8_t>(v >> 8);
                            channels[2][i] = static_cast<std::uint8_t>(v);
                            if (channels[3])
                              channels[3][i] = static_cast<std::uint8_t>(v >> 24);
                          }
                        });
      continue;
    }
    const std::uint32_t count = std::max<std::uint32_t>(1, f.count);
    for (std::uint32_t k = 0; k < count; ++k)
    {
      const std::string name = count == 1 ? f.name : f.name + "_" + std::to_string(k);
      Column& column = cloud.addColumn(uniqueName(cloud, name), *type);
      copyField(data, n, step, f.offset + k * size, column);
    }
  }

  auto& m = cloud.metadata();
  m["pcd.encoding"] = encodingName(dataType);
  m["pcd.version"] = std::to_string(version);
  if (blob.height > 1)
  {
    m["pcd.width"] = std::to_string(blob.width);
    m["pcd.height"] = std::to_string(blob.height);
  }
  std::ostringstream viewpoint;
  viewpoint.precision(9);
  viewpoint << sensorOrigin[0] << ' ' << sensorOrigin[1] << ' ' << sensorOrigin[2] << ' '
            << sensorOrientation.w() << ' ' << sensorOrientation.x() << ' ' << sensorOrientation.y()
            << ' ' << sensorOrientation.z();
  m["pcd.viewpoint"] = viewpoint.str();
  reportProgress(progress, 1.0);
  return cloud;
}

// ---- writing ------------------------------------------------------------------------------

struct OutField
{
  std::string name;
  ScalarType type;
  const void* data; ///< column memory, or nullptr for the position and colour fields
};

std::string pcdFieldName(std::string name)
{
  for (char& c : name)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
      c = '_';
  return name.empty() ? "field" : name;
}

void addField(pcl::PCLPointCloud2& blob, const std::string& name, ScalarType type)
{
  pcl::PCLPointField f;
  f.name = name;
  f.offset = blob.point_step;
  f.datatype = pclTypeOf(type);
  f.count = 1;
  blob.fields.push_back(f);
  blob.point_step += static_cast<std::uint32_t>(scalarSize(type));
}

/// Writes a uint8 class column back under the name and type it was read with.
void addClassField(pcl::PCLPointCloud2& blob,
                   std::vector<OutField>& extra,
                   const FieldOrigin& origin,
                   const std::uint8_t* classes,
                   std::vector<Column>& converted,
                   std::size_t n)
{
  Column c(pcdFieldName(origin.name), origin.type, n);
  c.visit(
    [&](auto* out)
    {
      for (std::size_t i = 0; i < n; ++i)
        out[i] = static_cast<std::remove_pointer_t<decltype(out)>>(classes[i]);
    });
  converted.push_back(std::move(c));
  addField(blob, converted.back().name(), origin.type);
  extra.push_back({ converted.back().name(), origin.type, nullptr });
}

std::pair<std::uint32_t, std::uint32_t> organisation(const PointCloud& cloud)
{
  const auto& m = cloud.metadata();
  auto w = m.find("pcd.width"), h = m.find("pcd.height");
  if (w != m.end() && h != m.end())
  {
    const unsigned long width = std::strtoul(w->second.c_str(), nullptr, 10);
    const unsigned long height = std::strtoul(h->second.c_str(), nullptr, 10);
    if (width * height == cloud.size() && width > 0)
      return { static_cast<std::uint32_t>(width), static_cast<std::uint32_t>(height) };
  }
  return { static_cast<std::uint32_t>(cloud.size()), 1u };
}
} // namespace

PointCloud readPcd(const std::filesystem::path& file, Progress* progress)
{
  try
  {
    return readPcdChecked(file, progress);
  }
  catch (const Error&)
  {
    throw;
  }
  catch (const std::bad_alloc&)
  {
    throw FileError(file, "needs more memory than is available to load");
  }
  catch (const std::exception& e)
  {
    throw FileError(file, std::string("could not be read as PCD: ") + e.what());
  }
}

namespace
{

/// The PCD fields of a cloud: x, y, z (doubles when the cloud has an origin, so georeferenced
/// coordinates keep their millimetres), a packed rgb(a) when the colours are bytes, then every
/// other column and the class columns.
struct PcdLayout
{
  bool doubles = false;
  const Column* red = nullptr;
  const Column* green = nullptr;
  const Column* blue = nullptr;
  const Column* alpha = nullptr;
  bool packRgb = false, packAlpha = false;
  std::size_t rgbOffset = 0;
  std::vector<OutField> fields;
  std::vector<Column> converted; ///< class columns widened for PCD
};

PcdLayout layoutPcd(const PointCloud& cloud, const std::filesystem::path& file,
  pcl::PCLPointCloud2& blob)
{
  PcdLayout l;
  const auto& origin = cloud.origin();
  l.doubles = origin[0] != 0 || origin[1] != 0 || origin[2] != 0;
  const ScalarType positionType = l.doubles ? ScalarType::Float64 : ScalarType::Float32;
  for (const char* axis : { "x", "y", "z" })
    addField(blob, axis, positionType);
  l.red = cloud.findColumn("red");
  l.green = cloud.findColumn("green");
  l.blue = cloud.findColumn("blue");
  l.alpha = cloud.findColumn("alpha");
  l.packRgb = l.red && l.green && l.blue && l.red->type() == ScalarType::UInt8 &&
    l.green->type() == ScalarType::UInt8 && l.blue->type() == ScalarType::UInt8;
  l.packAlpha = l.packRgb && l.alpha && l.alpha->type() == ScalarType::UInt8;
  if (l.packRgb)
  {
    l.rgbOffset = blob.point_step;
    addField(blob, l.packAlpha ? "rgba" : "rgb", l.packAlpha ? ScalarType::UInt32 : ScalarType::Float32);
  }
  l.converted.reserve(2);
  std::vector<std::string> taken{ "x", "y", "z", "rgb", "rgba" };
  auto isTaken = [&](const std::string& name)
  { return std::find(taken.begin(), taken.end(), name) != taken.end(); };
  for (const Column& c : cloud.columns())
  {
    if (l.packRgb && (&c == l.red || &c == l.green || &c == l.blue || (l.packAlpha && &c == l.alpha)))
      continue;
    const std::string name = pcdFieldName(c.name());
    if (isTaken(name))
      throw FileError(file, "has two fields named '" + name + "'");
    taken.push_back(name);
    addField(blob, name, c.type());
    l.fields.push_back({ name, c.type(), c.data() });
  }
  const std::size_t n = cloud.size();
  if (cloud.hasLabels() && !isTaken(pcdFieldName(cloud.labelOrigin().name)))
    addClassField(blob, l.fields, cloud.labelOrigin(), cloud.labels(), l.converted, n);
  if (cloud.hasPrediction() && !isTaken(pcdFieldName(cloud.predictionOrigin().name)))
    addClassField(blob, l.fields, cloud.predictionOrigin(), cloud.prediction(), l.converted, n);
  for (std::size_t i = 0, c = 0; i < l.fields.size(); ++i)
    if (!l.fields[i].data)
      l.fields[i].data = l.converted[c++].data();
  return l;
}

/// The points' bytes in the blob: positions and packed colour per point, then each field.
void fillPcdBlob(const PointCloud& cloud, const PcdLayout& l, pcl::PCLPointCloud2& blob)
{
  const std::size_t n = cloud.size();
  blob.row_step = blob.point_step * blob.width;
  blob.data.resize(static_cast<std::size_t>(blob.point_step) * n);
  std::uint8_t* out = blob.data.data();
  const std::size_t step = blob.point_step;
  const float* xyz = cloud.xyz();
  const auto& origin = cloud.origin();
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
      {
        std::uint8_t* r = out + i * step;
        for (int k = 0; k < 3; ++k)
        {
          if (l.doubles)
          {
            const double v = origin[k] + static_cast<double>(xyz[3 * i + k]);
            std::memcpy(r + 8 * k, &v, 8);
          }
          else
            std::memcpy(r + 4 * k, &xyz[3 * i + k], 4);
        }
        if (l.packRgb)
        {
          std::uint32_t v = std::uint32_t(l.red->as<std::uint8_t>()[i]) << 16 |
            std::uint32_t(l.green->as<std::uint8_t>()[i]) << 8 | l.blue->as<std::uint8_t>()[i];
          if (l.packAlpha)
            v |= std::uint32_t(l.alpha->as<std::uint8_t>()[i]) << 24;
          std::memcpy(r + l.rgbOffset, &v, 4);
        }
      }
    });
  // Fields after x, y, z (and the packed colour) in the order they were added.
  std::size_t fieldIndex = 3 + (l.packRgb ? 1 : 0);
  for (const OutField& f : l.fields)
  {
    const std::size_t offset = blob.fields[fieldIndex++].offset;
    const std::size_t size = scalarSize(f.type);
    const auto* src = static_cast<const std::uint8_t*>(f.data);
    parallelForBlocks(n,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t i = b; i < e; ++i)
          std::memcpy(out + i * step + offset, src + i * size, size);
      });
  }
}

/// The blob through PCL's writer, with the viewpoint the cloud was read with ("pcd.viewpoint").
void writePcdBlob(const PointCloud& cloud, const pcl::PCLPointCloud2& blob,
  const std::filesystem::path& file, PcdEncoding encoding)
{
  Eigen::Vector4f sensorOrigin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf sensorOrientation = Eigen::Quaternionf::Identity();
  auto vp = cloud.metadata().find("pcd.viewpoint");
  if (vp != cloud.metadata().end())
  {
    std::istringstream in(vp->second);
    float t[3], q[4];
    if (in >> t[0] >> t[1] >> t[2] >> q[0] >> q[1] >> q[2] >> q[3])
    {
      sensorOrigin = Eigen::Vector4f(t[0], t[1], t[2], 0.0f);
      sensorOrientation = Eigen::Quaternionf(q[0], q[1], q[2], q[3]);
    }
  }
  pcl::PCDWriter writer;
  int rc = -1;
  try
  {
    QuietPcl quiet;
    switch (encoding)
    {
      case PcdEncoding::Ascii:
        // 17 significant digits: enough for any double, and floats read back exactly.
        rc = writer.writeASCII(file.string(), blob, sensorOrigin, sensorOrientation, 17);
        break;
      case PcdEncoding::Binary:
        rc = writer.writeBinary(file.string(), blob, sensorOrigin, sensorOrientation);
        break;
      case PcdEncoding::BinaryCompressed:
        rc = writer.writeBinaryCompressed(file.string(), blob, sensorOrigin, sensorOrientation);
        break;
    }
  }
  catch (const std::exception& e)
  {
    throw FileError(file, std::string("could not be written as PCD: ") + e.what());
  }
  if (rc < 0)
    throw FileError(file, "could not be written as PCD (PCL reported an error; is the disk full?)");
}

} // namespace

void writePcd(const PointCloud& cloud,
              const std::filesystem::path& file,
              PcdEncoding encoding,
              Progress* progress)
{
  if (cloud.size() > 0xffffffffu)
    throw FileError(file, "has more points than a PCD file can hold");
  if (progress)
    progress->setStage("Writing PCD");
  pcl::PCLPointCloud2 blob;
  const auto [width, height] = organisation(cloud);
  blob.width = width;
  blob.height = height;
  blob.is_dense = true;
  blob.point_step = 0;
  const PcdLayout layout = layoutPcd(cloud, file, blob);
  fillPcdBlob(cloud, layout, blob);
  reportProgress(progress, 0.5);
  writePcdBlob(cloud, blob, file, encoding);
  reportProgress(progress, 1.0);
}

} // namespace trestle
