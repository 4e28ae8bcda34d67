#include "BenchClouds.h"

#include "core/io/CloudIO.h"
#include "core/util/Parallel.h"

#include <cstdint>
#include <cstdio>

namespace trestle::bench
{
namespace
{
std::uint64_t mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

float unit(std::uint64_t h, int lane)
{
  return static_cast<float>((h >> (16 * lane)) & 0xffff) / 65535.f;
}
} // namespace

PointCloud makeBenchCloud(std::size_t points, bool lasFields)
{
  PointCloud c;
  c.resize(points);
  c.ensureLabels();
  Column* intensity = lasFields ? &c.addColumn("intensity", ScalarType::UInt16)
                                : &c.addColumn("intensity", ScalarType::Float32);
  Column* gps = lasFields ? &c.addColumn("gps_time", ScalarType::Float64) : nullptr;
  float* xyz = c.xyz();
  std::uint8_t* labels = c.labels();
  parallelForBlocks(points, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
    {
      const std::uint64_t h = mix(i);
      xyz[3 * i] = 400.f * unit(h, 0);
      xyz[3 * i + 1] = 30.f * unit(h, 1);
      xyz[3 * i + 2] = 25.f * unit(h, 2);
      labels[i] = static_cast<std::uint8_t>(h >> 62);
      if (lasFields)
      {
        intensity->as<std::uint16_t>()[i] = static_cast<std::uint16_t>(h >> 48);
        gps->as<double>()[i] = 250000.0 + 1e-5 * static_cast<double>(i);
      }
      else
        intensity->as<float>()[i] = unit(h, 3);
    }
  });
  if (lasFields)
  {
    // Georeferenced, as LAS files are.
    c.setOrigin({ 352000.0, 4132000.0, 40.0 });
    c.setLabelOrigin({ "classification", ScalarType::UInt8 });
  }
  return c;
}

void ensureBenchFile(const std::filesystem::path& file, std::size_t points, bool lasFields)
{
  std::error_code ec;
  const std::string marker = file.string() + ".complete";
  if (std::filesystem::exists(file, ec) && std::filesystem::exists(marker, ec))
    return;
  std::printf("# generating %s (%zu points)\n", file.c_str(), points);
  std::fflush(stdout);
  writeCloud(makeBenchCloud(points, lasFields), file);
  std::FILE* f = std::fopen(marker.c_str(), "w");
  if (f)
    std::fclose(f);
}

} // namespace trestle::bench
