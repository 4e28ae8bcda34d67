// trestle-cli simulate SCENE --mode uav|sampling --out cloud.ply: a synthetic labelled cloud from
// a labelled mesh scene, by simulated UAV LiDAR or by area-weighted surface sampling.

#include "CliCommand.h"
#include "TerminalProgress.h"

#include "core/cloud/ClassSchema.h"
#include "core/io/CloudIO.h"
#include "core/mesh/MeshIO.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/LidarSimulator.h"
#include "core/sim/ScannerSimulator.h"
#include "core/sim/RayCaster.h"
#include "core/sim/SurfaceSampler.h"
#include "core/util/Error.h"

#include <array>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace trestle::cli
{
namespace
{

/// Keeps only the named attribute columns (labels always stay).
void keepColumns(PointCloud& cloud, const std::vector<std::string>& names)
{
  auto& cols = cloud.columns();
  for (const auto& n : names)
    if (!cloud.findColumn(n))
      throw Error("--columns names '" + n + "' but the cloud has no such column");
  cols.erase(std::remove_if(cols.begin(), cols.end(),
               [&](const Column& c) { return std::find(names.begin(), names.end(), c.name()) == names.end(); }),
    cols.end());
}

/// Waypoints from a CSV file: "x,y,z" (or space separated) per line; a header line is skipped.
sim::FlightPath readPath(const std::string& file, double speed)
{
  std::ifstream in(file);
  if (!in)
    throw FileError(file, "cannot open the flight path file");
  std::vector<sim::Point3> w;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line))
  {
    ++lineNo;
    for (char& c : line)
      if (c == ',' || c == ';' || c == '\t')
        c = ' ';
    std::istringstream words(line);
    sim::Point3 p{};
    if (!(words >> p[0] >> p[1] >> p[2]))
    {
      if (lineNo == 1 || line.find_first_not_of(' ') == std::string::npos)
        continue; // header or blank
      throw FileError(file, "line " + std::to_string(lineNo) + " is not 'x,y,z'");
    }
    w.push_back(p);
  }
  if (w.size() < 2)
    throw FileError(file, "a flight path needs at least two waypoints");
  return sim::FlightPath(std::move(w), speed);
}

void printClassTable(const PointCloud& cloud)
{
  std::array<std::uint64_t, 256> counts{};
  for (std::size_t i = 0; i < cloud.size(); ++i)
    ++counts[cloud.labels()[i]];
  const ClassSchema& schema = ClassSchema::bridge4();
  for (int id = 0; id < 256; ++id)
    if (counts[id])
      std::printf("  %3d %-16s %12" PRIu64 "  %6.2f %%\n", id, schema.label(std::uint8_t(id)).c_str(),
        counts[id], 100.0 * double(counts[id]) / double(cloud.size()));
}

class SimulateCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("SCENE", scene_,
      "Labelled mesh (.obj with groups/materials, .ply with face class, .off/.stl) or "
      "'seed:N' for the generated scene of seed N")->required();
    app.add_option("--mode", mode_, "uav (simulated LiDAR: the sensor of --sensor on its own plan) or sampling")
      ->check(CLI::IsMember({ "uav", "lidar", "sampling" }));
    std::string sensors;
    for (const auto& spec : sim::sensorCatalogue())
      sensors += std::string("\n  ") + spec.name + ": " + spec.description;
    app.add_option("--sensor", sensor_, "uav: the LiDAR and its plan (default vlp16):" + sensors);
    app.add_option("--altitude", altitude_, "livox, als: flight height above the deck, m (default 45, 600)");
    app.add_option("--angular-step", angularStep_, "tls: angular step of the stations, degrees (default 0.05)");
    app.add_flag("--no-intensity", noIntensity_, "uav: write no intensity column");
    app.add_option("--points", points_, "sampling: about this many points in total");
    app.add_option("--density", density_, "sampling: points per m² (default 100); als: points per m² (default 15)");
    app.add_option("--seed", seed_, "Seed of the noise, sampling and flight (same seed, same bytes)");
    app.add_option("--voxel", voxel_, "uav: keep the first point per voxel of this size (m); 0 = all");
    app.add_option("--max-seconds", maxSeconds_, "uav: stop the flight after this many seconds");
    app.add_option("--path", pathFile_, "uav: fly these waypoints (CSV x,y,z per line) instead of the paper's path");
    app.add_option("--speed", speed_, "uav: flight speed in m/s (default 2.5)");
    app.add_option("--mount-pitch", mountPitch_, "uav: tilt of the sensor spin axis from vertical, degrees");
    app.add_flag("--no-registration-error", noRegistration_, "uav: a perfectly registered cloud");
    app.add_option("--trajectory", trajectory_, "uav: trajectory CSV (default: OUT with .trajectory.csv)");
    app.add_option("--mapping", mapping_, "OBJ: class mapping file (default: SCENE.classes.txt beside it)");
    app.add_option("--class", fileClass_, "OFF/STL: the class of every face (a name or an id)");
    app.add_option("--columns", columns_, "Attribute columns to keep (default all), e.g. intensity")
      ->delimiter(',');
    app.add_option("--crop", crop_, "Keep only points within this many metres of the bridge footprint");
    app.add_option("--out", out_, "Output cloud (.ply, .las, .pcd, .xyz)")->required();
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    const ClassSchema& schema = ClassSchema::bridge4();
    LabelledMesh mesh;
    if (scene_.rfind("seed:", 0) == 0)
      mesh = sim::generateBridgeScene(std::stoull(scene_.substr(5))).mesh;
    else
    {
      MeshReadOptions ro;
      if (!mapping_.empty())
        ro.mapping = ClassMapping::fromFile(mapping_, schema);
      if (!fileClass_.empty())
        ro.defaultClass = ClassMapping::parse("x " + fileClass_, schema, "--class").rules()[0].classId;
      mesh = readMesh(scene_, ro);
    }
    TerminalProgress progress(quiet_);
    const auto start = std::chrono::steady_clock::now();
    PointCloud cloud;
    std::string summary;
    if (mode_ == "sampling")
    {
      sim::SamplingOptions so;
      so.seed = seed_;
      if (points_)
        so.count = points_;
      if (density_ > 0)
        so.density = density_;
      progress.setStage("Sampling");
      cloud = sim::sampleMesh(mesh, so, &progress);
    }
    else if (sensor_ != "vlp16" || altitude_ > 0 || noIntensity_)
    {
      if (!pathFile_.empty() && sensor_ != "vlp16" && sensor_ != "hdl32")
        throw Error("--path is for the spinning sensors (vlp16, hdl32); " + sensor_ +
                    " flies its own plan");
      sim::ScanOptions so;
      so.sensor = sensor_;
      so.seed = seed_;
      so.density = density_;
      so.altitude = altitude_;
      so.angularStepDeg = angularStep_;
      so.intensity = !noIntensity_;
      so.outputVoxel = voxel_;
      if (maxSeconds_ > 0)
        so.maxSeconds = maxSeconds_;
      so.uav.motion.mountPitchDeg = mountPitch_;
      so.uav.registration.enabled = !noRegistration_;
      if (speed_ > 0)
        so.uav.plan.speed = speed_;
      if (!sim::findSensor(sensor_))
        throw Error("unknown sensor '" + sensor_ + "' (known: " + sim::sensorNames() + ")");
      progress.setStage("Simulating " + sensor_);
      sim::LidarResult r = sim::simulateScan(mesh, so, &progress);
      cloud = std::move(r.cloud);
      std::ostringstream text;
      text << sensor_ << ", " << r.flightSeconds << " s of scanning, " << r.raysCast << " rays";
      summary = text.str();
    }
    else
    {
      sim::LidarOptions lo;
      lo.seed = seed_;
      lo.outputVoxel = voxel_;
      if (maxSeconds_ > 0)
        lo.maxFlightSeconds = maxSeconds_;
      if (speed_ > 0)
        lo.plan.speed = speed_;
      lo.motion.mountPitchDeg = mountPitch_;
      lo.registration.enabled = !noRegistration_;
      progress.setStage("Simulating UAV LiDAR");
      sim::LidarResult r;
      if (pathFile_.empty())
        r = sim::simulateUavLidar(mesh, lo, &progress);
      else
      {
        const sim::RayCaster caster(mesh);
        r = sim::simulateLidarAlong(caster, readPath(pathFile_, lo.plan.speed), lo, &progress);
      }
      cloud = std::move(r.cloud);
      std::ostringstream s;
      s << "flight " << r.flightSeconds << " s over " << r.path.length() << " m, " << r.raysCast
        << " rays";
      summary = s.str();
      std::filesystem::path traj = trajectory_;
      if (traj.empty())
        traj = std::filesystem::path(out_).replace_extension(".trajectory.csv");
      std::ofstream(traj) << sim::trajectoryCsv(r.trajectory);
    }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!columns_.empty())
      keepColumns(cloud, columns_);
    if (crop_ > 0)
      cloud = sim::cropToBridge(cloud, mesh, crop_);
    progress.setStage("Writing " + out_);
    writeCloud(cloud, out_);
    progress.finish();
    if (!quiet_)
    {
      std::printf("%s: %zu points in %.2f s%s%s\n", mode_.c_str(), cloud.size(), seconds,
        summary.empty() ? "" : "; ", summary.c_str());
      printClassTable(cloud);
    }
    return 0;
  }

private:
  std::string scene_, mode_ = "uav", out_, trajectory_, mapping_, fileClass_, pathFile_;
  std::size_t points_ = 0;
  double density_ = 0, voxel_ = 0, crop_ = 0, maxSeconds_ = 0, speed_ = 0, mountPitch_ = 0;
  double altitude_ = 0, angularStep_ = 0;
  std::string sensor_ = "vlp16";
  bool noIntensity_ = false;
  std::uint64_t seed_ = 1;
  bool noRegistration_ = false, quiet_ = false;
  std::vector<std::string> columns_;
};

} // namespace

TRESTLE_REGISTER_COMMAND(SimulateCommand, "simulate");

} // namespace trestle::cli
