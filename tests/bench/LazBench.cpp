// trestle-bench laz: LAZ read time of a 20 M-point file (--quick 1 M) with the cores present,
// against the reference decoder laz-perf 0.0.7 (tests/bench/laz-reference, run by Node.js) on the
// same file in the same run; peak memory of the read against the bytes of the columns it fills.
// The files are real airborne tiles repeated side by side (../shared/data/real/airborne-bridges:
// AHN3, point format 1, and IGN LiDAR HD, point format 6), so that they compress as a real
// sensor's data do; without the shared data, a synthetic format-1 cloud. Written once by Trestle
// into the work folder.
#include "BenchClouds.h"
#include "BenchCommand.h"
#include "BenchUtil.h"

#include "core/io/CloudIO.h"
#include "core/util/Parallel.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace trestle::bench
{
namespace
{
const std::filesystem::path kShared = TRESTLE_SHARED_DATA;
const std::filesystem::path kReference =
  std::filesystem::path(TRESTLE_SOURCE_DIR) / "tests/bench/laz-reference";

/// `tile` repeated on a grid until it holds `points` points: coordinates shifted by the tile's
/// size, GPS times by a day per copy, every other column copied.
PointCloud repeatTile(const PointCloud& tile, std::size_t points)
{
  PointCloud out;
  out.resize(points);
  out.setOrigin(tile.origin());
  out.metadata() = tile.metadata();
  const std::size_t n = tile.size();
  const auto b = tile.bounds();
  const float w = static_cast<float>(std::ceil(b.max[0] - b.min[0] + 1));
  const float d = static_cast<float>(std::ceil(b.max[1] - b.min[1] + 1));
  const auto side = static_cast<std::size_t>(std::ceil(std::sqrt(double(points) / double(n))));
  parallelForBlocks(points, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i)
    {
      const std::size_t copy = i / n, j = i % n;
      out.xyz()[3 * i] = tile.xyz()[3 * j] + w * static_cast<float>(copy % side);
      out.xyz()[3 * i + 1] = tile.xyz()[3 * j + 1] + d * static_cast<float>(copy / side);
      out.xyz()[3 * i + 2] = tile.xyz()[3 * j + 2];
    }
  });
  for (const Column& c : tile.columns())
  {
    Column& to = out.addColumn(c.name(), c.type());
    const std::size_t size = scalarSize(c.type());
    for (std::size_t i = 0; i < points; i += n)
      std::memcpy(static_cast<char*>(to.data()) + i * size, c.data(), std::min(n, points - i) * size);
    if (c.name() == "gps_time" && c.type() == ScalarType::Float64)
      for (std::size_t i = n; i < points; ++i)
        to.as<double>()[i] += 86400.0 * static_cast<double>(i / n);
  }
  if (tile.hasLabels())
  {
    std::uint8_t* labels = out.allocateLabels();
    for (std::size_t i = 0; i < points; ++i)
      labels[i] = tile.labels()[i % n];
    out.setLabelOrigin(tile.labelOrigin());
  }
  return out;
}

struct ProbeRun
{
  std::size_t points = 0, columns = 0;
  double seconds = 0, wall = 0;
  unsigned long long peak = 0;
};

/// trestle-load-probe FILE in its own process: the whole command as a user meets it.
ProbeRun probe(const std::filesystem::path& file)
{
  const auto exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "trestle-load-probe";
  const std::string command = "'" + exe.string() + "' '" + file.string() + "'";
  ProbeRun r;
  const auto t0 = std::chrono::steady_clock::now();
  if (std::FILE* pipe = ::popen(command.c_str(), "r"))
  {
    if (std::fscanf(pipe, "%zu %zu %lf %llu", &r.points, &r.columns, &r.seconds, &r.peak) != 4)
      r.peak = 0;
    ::pclose(pipe);
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// laz-perf's decoding time of FILE (it prints {"points":N,"seconds":S}), and its process's wall.
bool referenceRun(const std::filesystem::path& file, double& decode, double& wall)
{
  const std::string command = "node '" + (kReference / "decode.mjs").string() + "' '" +
                              file.string() + "' - --time 2>/dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
    return false;
  unsigned long long points = 0;
  const int got = std::fscanf(pipe, "{\"points\":%llu,\"seconds\":%lf}", &points, &decode);
  const int rc = ::pclose(pipe);
  wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return got == 2 && rc == 0;
}

class LazBench final : public BenchCommand
{
public:
  int run(const BenchContext& context) override
  {
    const std::size_t points = context.quick ? 1'000'000 : 20'000'000;
    int failures = 0;
    failures += measure(context, points, "format1", kShared / "airborne-bridges/ahn3-delft-1.las");
    failures += measure(context, points, "format6", kShared / "airborne-bridges/ign-0299.las");
    return failures;
  }

private:
  int measure(const BenchContext& context, std::size_t points, const std::string& name,
              const std::filesystem::path& tileFile)
  {
    const std::string key = "laz." + name;
    const auto file = context.workdir / ("laz-" + std::to_string(points) + "-" + name + ".laz");
    if (!std::filesystem::exists(file))
    {
      PointCloud cloud;
      if (std::filesystem::exists(tileFile))
        cloud = repeatTile(readCloud(tileFile), points);
      else if (name == "format1")
        cloud = makeBenchCloud(points, true);
      else
      {
        std::printf("%s: skipped (%s not found)\n", key.c_str(), tileFile.c_str());
        return 0;
      }
      writeCloud(cloud, file);
    }
    warmPageCache(file.string());
    report(key + ".points", static_cast<double>(points), "points");
    report(key + ".file_size", static_cast<double>(std::filesystem::file_size(file)) / 1e6, "MB");

    std::vector<double> inProcess, whole, peaks;
    std::size_t columns = 0;
    for (int i = 0; i < context.repeats; ++i)
    {
      inProcess.push_back(timeSeconds([&] { PointCloud c = readCloud(file); }));
      const ProbeRun r = probe(file);
      if (r.points != points || r.peak == 0)
      {
        std::printf("%s: failed (the probe read %zu points)\n", key.c_str(), r.points);
        return 1;
      }
      whole.push_back(r.wall);
      peaks.push_back(static_cast<double>(r.peak));
      columns = r.columns;
    }
    const double trestle = median(whole);
    report(key + ".trestle_read", median(inProcess), "s");
    report(key + ".trestle_command", trestle, "s");
    report(key + ".trestle_rate", static_cast<double>(points) / trestle / 1e6, "Mpoints/s");
    report(key + ".column_bytes", static_cast<double>(columns) / 1e6, "MB");
    report(key + ".peak_rss", median(peaks) / 1e6, "MB");
    report(key + ".peak_rss_ratio", median(peaks) / static_cast<double>(columns), "x");

    if (!context.reference)
      return 0;
    if (!haveProgram("node") || !std::filesystem::exists(kReference / "node_modules/laz-perf"))
    {
      std::printf("%s.laz_perf: skipped (needs node and `npm ci` in %s)\n", key.c_str(),
                  kReference.c_str());
      return 0;
    }
    std::vector<double> decodes, walls;
    for (int i = 0; i < context.repeats; ++i)
    {
      double decode = 0, wall = 0;
      if (!referenceRun(file, decode, wall))
      {
        std::printf("%s.laz_perf: failed\n", key.c_str());
        return 1;
      }
      decodes.push_back(decode);
      walls.push_back(wall);
    }
    report(key + ".laz_perf_decode", median(decodes), "s");
    report(key + ".laz_perf_command", median(walls), "s");
    // Trestle's whole command (start-up, read, columns) against laz-perf's decoding alone.
    report(key + ".speedup_vs_laz_perf", median(decodes) / trestle, "x");
    return 0;
  }
};
} // namespace

TRESTLE_REGISTER_BENCH(LazBench, "laz", 12,
  "LAZ read time vs laz-perf on the same 20 M-point file; peak memory vs column bytes");

} // namespace trestle::bench
