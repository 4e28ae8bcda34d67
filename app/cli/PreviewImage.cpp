#include "PreviewImage.h"

#include "core/util/Error.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>

namespace trestle::cli
{

RgbImage renderClassPreview(const PointCloud& cloud, const ClassSchema& schema, int width, int height,
  const PreviewView& view)
{
  RgbImage image{ width, height, std::vector<std::uint8_t>(std::size_t(width) * height * 3) };
  for (std::size_t i = 0; i < image.rgb.size(); i += 3)
  {
    const double f = double(i / 3 / std::size_t(width)) / height; // a dark sky, lighter below
    image.rgb[i] = static_cast<std::uint8_t>(36 + 20 * f);
    image.rgb[i + 1] = static_cast<std::uint8_t>(40 + 22 * f);
    image.rgb[i + 2] = static_cast<std::uint8_t>(52 + 24 * f);
  }
  const std::size_t n = cloud.size();
  if (n == 0)
    return image;
  constexpr double kPi = 3.14159265358979323846;
  const double az = view.azimuthDeg * kPi / 180, el = view.elevationDeg * kPi / 180;
  const double right[3] = { -std::sin(az), std::cos(az), 0 };
  const double up[3] = { -std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el) };
  const double toward[3] = { std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el) };
  const float* xyz = cloud.xyz();
  auto project = [&](std::size_t i, double& u, double& v, double& d) {
    const float* p = xyz + 3 * i;
    u = right[0] * p[0] + right[1] * p[1];
    v = up[0] * p[0] + up[1] * p[1] + up[2] * p[2];
    d = toward[0] * p[0] + toward[1] * p[1] + toward[2] * p[2];
  };
  // Framed on the bridge (classes 1-3) with some of its surroundings, or on everything.
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300, d0 = 1e300, d1 = -1e300;
  const bool labelled = cloud.hasLabels();
  for (int pass = 0; pass < 2 && u0 > u1; ++pass)
    for (std::size_t i = 0; i < n; ++i)
    {
      if (pass == 0 && (!labelled || cloud.labels()[i] < 1 || cloud.labels()[i] > 3))
        continue;
      double u, v, d;
      project(i, u, v, d);
      u0 = std::min(u0, u), u1 = std::max(u1, u);
      v0 = std::min(v0, v), v1 = std::max(v1, v);
      d0 = std::min(d0, d), d1 = std::max(d1, d);
    }
  // A side elevation keeps what lies from just before the bridge's nearest point backwards.
  const double cutDepth = view.sideCut ? d1 + 2.0 : std::numeric_limits<double>::infinity();
  const double grow = view.sideCut ? 0.08 * (u1 - u0) : 0.25 * std::max(u1 - u0, v1 - v0);
  u0 -= grow, u1 += grow, v0 -= grow, v1 += grow, d0 -= grow, d1 += grow;
  const double margin = 0.04;
  const double scale = std::min((1 - 2 * margin) * width / std::max(u1 - u0, 1e-6),
                                (1 - 2 * margin) * height / std::max(v1 - v0, 1e-6));
  const double cu = 0.5 * (u0 + u1), cv = 0.5 * (v0 + v1);
  // Sparse clouds (airborne) need bigger splats to read as surfaces.
  std::size_t inFrame = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    double u, v, d;
    project(i, u, v, d);
    inFrame += d < cutDepth && std::fabs(u - cu) * scale < 0.5 * width && std::fabs(v - cv) * scale < 0.5 * height;
  }
  const int splat = double(inFrame) < 0.5 * double(width) * height ? 2 : 1;
  std::vector<float> depth(std::size_t(width) * height, -std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < n; ++i)
  {
    double u, v, d;
    project(i, u, v, d);
    if (d >= cutDepth)
      continue;
    const int x = static_cast<int>(0.5 * width + (u - cu) * scale);
    const int y = static_cast<int>(0.5 * height - (v - cv) * scale);
    const auto c = labelled ? schema.color(cloud.labels()[i]) : std::array<std::uint8_t, 3>{ 200, 200, 200 };
    // Nearer is brighter, so that depth reads without lighting.
    const double shade = 0.4 + 0.6 * std::clamp((d - d0) / std::max(d1 - d0, 1e-6), 0.0, 1.0);
    for (int dy = 0; dy < splat; ++dy)
      for (int dx = 0; dx < splat; ++dx)
      {
        const int px = x + dx, py = y + dy;
        if (px < 0 || py < 0 || px >= width || py >= height)
          continue;
        const std::size_t at = std::size_t(py) * width + px;
        if (depth[at] >= d)
          continue;
        depth[at] = static_cast<float>(d);
        for (int k = 0; k < 3; ++k)
          image.rgb[3 * at + k] = static_cast<std::uint8_t>(std::min(255.0, c[k] * shade));
      }
  }
  return image;
}

RgbImage renderBridgeSheet(const PointCloud& cloud, const ClassSchema& schema, int width)
{
  const int top = width * 5 / 8, bottom = width * 3 / 8;
  RgbImage sheet = renderClassPreview(cloud, schema, width, top);
  const RgbImage side = renderClassPreview(cloud, schema, width, bottom, PreviewView{ 270, 4, true });
  sheet.height += side.height;
  sheet.rgb.insert(sheet.rgb.end(), side.rgb.begin(), side.rgb.end());
  return sheet;
}

namespace
{
void putChunk(std::string& out, const char* type, const std::string& data)
{
  auto be32 = [&out](std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8)
      out.push_back(static_cast<char>((v >> s) & 0xff));
  };
  be32(static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  be32(static_cast<std::uint32_t>(
    ::crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}
} // namespace

void writePng(const RgbImage& image, const std::filesystem::path& file)
{
  std::string raw;
  raw.reserve(image.rgb.size() + image.height);
  for (int y = 0; y < image.height; ++y)
  {
    raw.push_back(0); // no filter
    raw.append(reinterpret_cast<const char*>(image.rgb.data()) + std::size_t(y) * image.width * 3,
               std::size_t(image.width) * 3);
  }
  uLongf packedSize = ::compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packedSize, '\0');
  if (::compress2(reinterpret_cast<Bytef*>(packed.data()), &packedSize,
                  reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw FileError(file, "could not be compressed");
  packed.resize(packedSize);
  std::string png = "\x89PNG\r\n\x1a\n";
  std::string header(13, '\0');
  for (int k = 0; k < 4; ++k)
  {
    header[k] = static_cast<char>((image.width >> (24 - 8 * k)) & 0xff);
    header[4 + k] = static_cast<char>((image.height >> (24 - 8 * k)) & 0xff);
  }
  header[8] = 8; // bit depth
  header[9] = 2; // RGB
  putChunk(png, "IHDR", header);
  putChunk(png, "IDAT", packed);
  putChunk(png, "IEND", "");
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out || !out.write(png.data(), static_cast<std::streamsize>(png.size())) || !out.flush())
    throw FileError(file, "could not be written");
}

} // namespace trestle::cli
