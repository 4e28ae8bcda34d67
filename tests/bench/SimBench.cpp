// trestle-bench sim: synthetic data generation figures of issue 4 — sampling throughput, UAV
// LiDAR simulation speed against real time, class shares of simulated bridges (Table 3) and
// per-class point counts against CloudCompare's -SAMPLE_MESH DENSITY on the same meshes.

#include "BenchCommand.h"
#include "BenchUtil.h"

#include "core/mesh/MeshIO.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/BridgeLayout.h"
#include "core/sim/LidarSimulator.h"
#include "core/sim/ScannerSimulator.h"
#include "core/sim/SurfaceSampler.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <sys/resource.h>

namespace trestle::bench
{
namespace
{

/// CPU seconds used by this process so far (all threads): on a shared machine wall time depends
/// on the neighbours, CPU time much less.
double cpuSeconds()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::array<double, 4> classShares(const PointCloud& cloud)
{
  std::array<double, 4> share{};
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.labels()[i] < 4)
      share[cloud.labels()[i]] += 1;
  for (double& s : share)
    s = cloud.empty() ? 0 : 100.0 * s / double(cloud.size());
  return share;
}

/// Lines of the newest CloudCompare ASCII export of `stem` in `dir` (0 when there is none).
std::size_t countCloudCompareOutput(const std::filesystem::path& dir, const std::string& stem)
{
  std::size_t lines = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
  {
    const std::string name = e.path().filename().string();
    if (name.rfind(stem + "_SAMPLED_POINTS", 0) == 0 && e.path().extension() == ".asc")
    {
      std::ifstream in(e.path());
      std::string line;
      while (std::getline(in, line))
        lines += !line.empty();
    }
  }
  return lines;
}

class SimBench final : public BenchCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--seed", seed_, "Seed of the benchmark bridge");
    app.add_option("--bridges", bridges_, "Bridges in the class-share set (default 8; quick 2)");
    app.add_option("--cc-density", ccDensity_, "Points per m² for the CloudCompare comparison");
    app.add_option("--flight", flightSeconds_, "Seconds of flight timed (default 600; quick 30)");
    app.add_flag("--sensors-only", sensorsOnly_, "Only the figures of each sensor's acquisition");
  }

  int run(const BenchContext& context) override
  {
    int failures = 0;
    std::filesystem::create_directories(context.workdir);
    sim::BridgeScene scene;
    const double genSeconds = timeSeconds([&] { scene = sim::generateBridgeScene(seed_); });
    report("sim.scene_generate", genSeconds, "s");
    report("sim.scene_faces", double(scene.mesh.faceCount()), "faces");

    failures += sensorFigures(context, scene);
    if (sensorsOnly_)
      return failures;

    // ---- sampling throughput -----------------------------------------------------------------
    {
      sim::SamplingOptions so;
      so.count = context.quick ? 2'000'000 : 20'000'000;
      std::size_t n = 0;
      const int repeats = context.quick ? 1 : 3;
      const double cpu0 = cpuSeconds();
      const double t = medianSeconds(repeats, [&] { n = sim::sampleMesh(scene.mesh, so).size(); });
      const double cpu = (cpuSeconds() - cpu0) / repeats;
      report("sim.sampling_rate_2cores_cpu", double(n) / (0.5 * cpu) / 1e6, "Mpoints/s");
      report("sim.sampling_points", double(n), "points");
      report("sim.sampling_rate", double(n) / t / 1e6, "Mpoints/s");
    }

    // ---- UAV LiDAR speed ------------------------------------------------------------------------
    {
      const double flight = flightSeconds_ > 0 ? flightSeconds_ : context.quick ? 30.0 : 600.0;
      sim::LidarOptions lo;
      lo.seed = seed_;
      lo.passes = 6; // back and forth until the flight is long enough
      lo.maxFlightSeconds = flight;
      sim::LidarResult r;
      const double cpu0 = cpuSeconds();
      const double t = timeSeconds([&] { r = sim::simulateUavLidar(scene.mesh, lo); });
      const double cpu = cpuSeconds() - cpu0;
      report("sim.uav_cpu", cpu, "s");
      // What two dedicated cores would take: CPU time over 2 (the work parallelises over scans).
      report("sim.uav_realtime_factor_2cores_cpu", r.flightSeconds / (0.5 * cpu), "x");
      report("sim.uav_flight", r.flightSeconds, "s");
      report("sim.uav_wall", t, "s");
      report("sim.uav_realtime_factor", r.flightSeconds / t, "x");
      report("sim.uav_rays_per_s", double(r.raysCast) / t / 1e6, "Mrays/s");
      report("sim.uav_points", double(r.cloud.size()), "points");
      if (r.cloud.empty())
        ++failures;
    }

    // ---- class shares of a set of simulated bridges (Table 3) ----------------------------------
    {
      const int count = bridges_ > 0 ? bridges_ : context.quick ? 2 : 8;
      std::array<double, 4> mean{};
      std::printf("# bridge  seed  points  background%%  substructure%%  superstructure%%  parapet%%\n");
      int inRange = 0;
      for (int b = 0; b < count; ++b)
      {
        const std::uint64_t seed = seed_ + std::uint64_t(b);
        const sim::BridgeScene s = sim::generateBridgeScene(seed);
        sim::LidarOptions lo;
        lo.seed = seed;
        lo.outputVoxel = 0.05;
        if (context.quick)
          lo.maxFlightSeconds = 40;
        const sim::LidarResult r = sim::simulateUavLidar(s.mesh, lo);
        const auto share = classShares(r.cloud);
        std::printf("# %d  %llu  %zu  %.2f  %.2f  %.2f  %.2f\n", b, static_cast<unsigned long long>(seed),
          r.cloud.size(), share[0], share[1], share[2], share[3]);
        for (int c = 0; c < 4; ++c)
          mean[c] += share[c] / count;
        inRange += share[0] >= 60 && share[0] <= 90 && share[3] >= 1 && share[3] <= 8;
      }
      report("sim.share_background_mean", mean[0], "%");
      report("sim.share_substructure_mean", mean[1], "%");
      report("sim.share_superstructure_mean", mean[2], "%");
      report("sim.share_parapet_mean", mean[3], "%");
      report("sim.bridges_in_table3_range", inRange, "of " + std::to_string(count));
    }

    // ---- sampling against CloudCompare ---------------------------------------------------------
    if (context.reference && haveProgram("CloudCompare"))
    {
      const auto dir = context.workdir / "sim-cc";
      std::filesystem::remove_all(dir);
      std::filesystem::create_directories(dir);
      const auto files = writeMeshPerClass(scene.mesh, dir, "bridge", MeshFormat::Obj);
      const double density = ccDensity_ > 0 ? ccDensity_ : context.quick ? 5 : 50;
      double worst = 0;
      for (const auto& file : files)
      {
        const std::string stem = file.stem().string();
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
        const ChildRun run = runChild({ "CloudCompare", "-SILENT", "-AUTO_SAVE", "OFF", "-C_EXPORT_FMT", "ASC",
          "-O", file.string(), "-SAMPLE_MESH", "DENSITY", std::to_string(density), "-SAVE_CLOUDS" });
        // CloudCompare writes next to the input when the working directory differs; look there.
        const std::size_t theirs = countCloudCompareOutput(file.parent_path(), stem) +
          countCloudCompareOutput(std::filesystem::current_path(), stem);
        LabelledMesh part = readMesh(file);
        sim::SamplingOptions so;
        so.density = density;
        so.seed = seed_;
        const std::size_t ours = sim::sampleMesh(part, so).size();
        const std::string cls = file.stem().extension().string().substr(1);
        report("sim.cc_points_" + cls, double(theirs), "points");
        report("sim.trestle_points_" + cls, double(ours), "points");
        if (run.exitCode != 0 || theirs == 0)
        {
          std::printf("# CloudCompare failed on %s (exit %d)\n", file.string().c_str(), run.exitCode);
          ++failures;
          continue;
        }
        const double diff = 100.0 * (double(ours) - double(theirs)) / double(theirs);
        report("sim.cc_difference_" + cls, diff, "%");
        worst = std::max(worst, std::fabs(diff));
      }
      report("sim.cc_difference_worst", worst, "%");
    }
    else
      std::printf("# CloudCompare not found: comparison skipped (packaging/install-deps.sh --bench)\n");
    return failures;
  }

private:
  /// Every sensor of the catalogue on the benchmark bridge: wall time of its whole acquisition
  /// (median of the repeats), against the scanning time it simulates (moving sensors) or per
  /// station / strip (TLS, ALS); points and substructure share.
  int sensorFigures(const BenchContext& context, const sim::BridgeScene& scene)
  {
    const sim::BridgeLayout layout = sim::estimateBridgeLayout(scene.mesh);
    report("sim.sensors.bridge_length", layout.alongMax - layout.alongMin, "m");
    for (const auto& spec : sim::sensorCatalogue())
    {
      const std::string key = std::string("sim.sensors.") + spec.name;
      sim::ScanOptions o;
      o.sensor = spec.name;
      o.seed = seed_;
      if (context.quick)
      {
        o.maxSeconds = 10;
        o.angularStepDeg = 0.2;
      }
      sim::LidarResult r;
      const double wall = medianSeconds(context.quick ? 1 : 3, [&] { r = sim::simulateScan(scene.mesh, o); });
      report(key + ".wall", wall, "s");
      report(key + ".points", double(r.cloud.size()), "points");
      report(key + ".substructure_share", classShares(r.cloud)[1], "%");
      if (spec.kind == sim::SensorKind::Terrestrial)
        report(key + ".per_station", wall / double(r.trajectory.size()), "s");
      else if (spec.kind == sim::SensorKind::Airborne)
        report(key + ".per_strip", wall / 2, "s");
      else
        report(key + ".real_time_factor", r.flightSeconds / wall, "x");
      if (r.cloud.empty())
        return 1;
    }
    return 0;
  }

  std::uint64_t seed_ = 1;
  bool sensorsOnly_ = false;
  int bridges_ = 0;
  double ccDensity_ = 0;
  double flightSeconds_ = 0;
};

} // namespace

TRESTLE_REGISTER_BENCH(SimBench, "sim", 70,
  "Synthetic data: sampling rate, UAV LiDAR speed vs real time, class shares, CloudCompare counts");

} // namespace trestle::bench
