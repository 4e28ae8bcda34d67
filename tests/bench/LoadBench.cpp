// trestle-bench load: median load time of a binary PLY (float x, y, z, float intensity, uchar
// class; 20 M points, 340 MB; --quick 1 M) from the page cache, against CloudCompare 2.11 loading
// the same file in the same run; peak memory of our load against the bytes of the columns held;
// the load rate of a LAS point format 1 file of the same size; and of an ASCII XYZ file
// ("x y z intensity class", 2 M points; --quick 200 k). With the reference, also the whole
// `trestle-cli --version` and `trestle-cli info FILE` commands against CloudCompare's -O.
#include "BenchClouds.h"
#include "BenchCommand.h"
#include "BenchUtil.h"

#include "core/io/CloudIO.h"

#include <cstdio>
#include <cstdlib>

namespace trestle::bench
{
namespace
{
class LoadBench final : public BenchCommand
{
public:
  int run(const BenchContext& context) override
  {
    const std::size_t points = context.quick ? 1'000'000 : 20'000'000;
    int failures = 0;
    failures += plyFigures(context, points);
    failures += lasFigures(context, points);
    failures += asciiFigures(context, context.quick ? 200'000 : 2'000'000);
    return failures;
  }

private:
  int plyFigures(const BenchContext& context, std::size_t points)
  {
    const auto file = context.workdir / ("load-" + std::to_string(points) + ".ply");
    ensureBenchFile(file, points, false);
    warmPageCache(file.string());
    const double fileBytes = static_cast<double>(std::filesystem::file_size(file));
    report("load.ply.points", static_cast<double>(points), "points");
    report("load.ply.file_size", fileBytes / 1e6, "MB");

    std::size_t columnBytes = 0;
    {
      PointCloud cloud = readCloud(file);
      columnBytes = cloud.columnBytes();
      if (cloud.size() != points)
      {
        std::fprintf(stderr, "load: read %zu points, expected %zu\n", cloud.size(), points);
        return 1;
      }
    }
    const double seconds = medianSeconds(context.repeats, [&] { PointCloud c = readCloud(file); });
    report("load.ply.trestle", seconds, "s");
    report("load.ply.trestle_rate", fileBytes / seconds / 1e9, "GB/s");
    report("load.ply.column_bytes", static_cast<double>(columnBytes) / 1e6, "MB");

    // Peak memory of a process that does nothing but this load (trestle-bench itself holds
    // LibTorch and the rest of core before reading a byte).
    const auto probe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "trestle-load-probe";
    // Its own VmHWM: the child's rusage would include the parent's memory at fork time.
    std::size_t probePoints = 0;
    unsigned long long probePeak = 0;
    double probeSeconds = 0;
    std::size_t probeColumns = 0;
    const std::string command = "'" + probe.string() + "' '" + file.string() + "'";
    if (std::FILE* pipe = ::popen(command.c_str(), "r"))
    {
      if (std::fscanf(pipe, "%zu %zu %lf %llu", &probePoints, &probeColumns, &probeSeconds, &probePeak) != 4)
        probePeak = 0;
      ::pclose(pipe);
    }
    if (probePeak == 0 || probePoints != points)
    {
      std::printf("load.ply.peak_rss: failed (%s did not report)\n", probe.c_str());
      return 1;
    }
    report("load.ply.peak_rss", static_cast<double>(probePeak) / 1e6, "MB");
    report("load.ply.peak_rss_ratio", static_cast<double>(probePeak) / static_cast<double>(columnBytes), "x");

    if (!context.reference)
      return 0;
    if (!haveProgram("CloudCompare"))
    {
      std::printf("load.ply.cloudcompare: skipped (CloudCompare not installed; "
                  "bash packaging/install-deps.sh --bench)\n");
      return 0;
    }
    // CloudCompare needs a Qt platform even in -SILENT mode; offscreen needs no display.
    ::setenv("QT_QPA_PLATFORM", "offscreen", 0);
    std::vector<double> times;
    for (int i = 0; i < context.repeats; ++i)
    {
      const ChildRun r = runChild(
        { "CloudCompare", "-SILENT", "-NO_TIMESTAMP", "-AUTO_SAVE", "OFF", "-O", file.string() });
      if (r.exitCode != 0)
      {
        std::printf("load.ply.cloudcompare: failed (exit code %d)\n", r.exitCode);
        return 1;
      }
      times.push_back(r.seconds);
    }
    const double cc = median(times);
    report("load.ply.cloudcompare", cc, "s");
    report("load.ply.speedup_vs_cloudcompare", cc / seconds, "x");
    // What a script meets: the whole `trestle-cli info FILE` command, start-up included,
    // against CloudCompare opening the same file in the same run.
    const auto cli = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "trestle-cli";
    std::vector<double> version, info;
    for (int i = 0; i < context.repeats; ++i)
    {
      const ChildRun v = runChild({ cli.string(), "--version" });
      const ChildRun r = runChild({ cli.string(), "info", file.string() });
      if (v.exitCode != 0 || r.exitCode != 0)
      {
        std::printf("load.cli: failed (exit codes %d, %d)\n", v.exitCode, r.exitCode);
        return 1;
      }
      version.push_back(v.seconds);
      info.push_back(r.seconds);
    }
    report("load.cli.version", median(version), "s");
    report("load.cli.info", median(info), "s");
    report("load.cli.info_speedup_vs_cloudcompare", cc / median(info), "x");
    return 0;
  }

  int asciiFigures(const BenchContext& context, std::size_t points)
  {
    const auto file = context.workdir / ("load-" + std::to_string(points) + ".xyz");
    ensureBenchFile(file, points, false);
    warmPageCache(file.string());
    const double fileBytes = static_cast<double>(std::filesystem::file_size(file));
    {
      PointCloud cloud = readCloud(file);
      if (cloud.size() != points)
      {
        std::fprintf(stderr, "load: ASCII read %zu points, expected %zu\n", cloud.size(), points);
        return 1;
      }
    }
    const double seconds = medianSeconds(context.repeats, [&] { PointCloud c = readCloud(file); });
    report("load.ascii.points", static_cast<double>(points), "points");
    report("load.ascii.file_size", fileBytes / 1e6, "MB");
    report("load.ascii.trestle", seconds, "s");
    report("load.ascii.trestle_rate", fileBytes / seconds / 1e6, "MB/s");
    return 0;
  }

  int lasFigures(const BenchContext& context, std::size_t points)
  {
    const auto file = context.workdir / ("load-" + std::to_string(points) + "-format1.las");
    try
    {
      ensureBenchFile(file, points, true);
    }
    catch (const std::exception& e)
    {
      std::printf("load.las: skipped (%s)\n", e.what());
      return 0;
    }
    warmPageCache(file.string());
    const double fileBytes = static_cast<double>(std::filesystem::file_size(file));
    {
      PointCloud cloud = readCloud(file);
      if (cloud.size() != points)
      {
        std::fprintf(stderr, "load: LAS read %zu points, expected %zu\n", cloud.size(), points);
        return 1;
      }
    }
    const double seconds = medianSeconds(context.repeats, [&] { PointCloud c = readCloud(file); });
    report("load.las.file_size", fileBytes / 1e6, "MB");
    report("load.las.trestle", seconds, "s");
    report("load.las.trestle_rate", fileBytes / seconds / 1e9, "GB/s");
    return 0;
  }
};
} // namespace

TRESTLE_REGISTER_BENCH(LoadBench, "load", 10,
  "PLY and LAS load time from the page cache vs CloudCompare; peak memory vs column bytes");

} // namespace trestle::bench
