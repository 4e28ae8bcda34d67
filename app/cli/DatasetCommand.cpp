// trestle-cli dataset --count N --seed S --out DIR: a whole synthetic training set — generated
// bridge scenes, their simulated (or sampled) clouds, a manifest and a per-class point-count
// table like the paper's Table 3. The same seed gives identical bytes.

#include "CliCommand.h"
#include "PreviewImage.h"
#include "TerminalProgress.h"

#include "core/cloud/ClassSchema.h"
#include "core/io/CloudIO.h"
#include "core/mesh/MeshIO.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/LidarSimulator.h"
#include "core/sim/ScannerSimulator.h"
#include "core/sim/SurfaceSampler.h"
#include "core/util/Error.h"

#include <array>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <map>

namespace trestle::cli
{
namespace
{

std::string jsonEscape(const std::string& s)
{
  std::string o;
  for (char c : s)
  {
    if (c == '"' || c == '\\')
      o += '\\';
    o += c;
  }
  return o;
}

void writeFile(const std::filesystem::path& file, const std::string& text)
{
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out || !(out << text) || !out.flush())
    throw FileError(file, "could not be written");
}

/// How often each choice was drawn, and the class shares of each sensor's clouds: the table a
/// person reads to see that a set covers what it should.
struct DrawTally
{
  std::map<std::string, std::map<std::string, int>> counts; ///< category -> choice -> bridges
  std::map<std::string, std::array<std::uint64_t, 4>> pointsBySensor;

  void add(const sim::BridgeParameters& p, const std::string& sensor, const std::array<std::uint64_t, 4>& n)
  {
    ++counts["family"][sim::girderTypeName(p.girderType)];
    ++counts["parapet"][sim::parapetTypeName(p.parapetType)];
    ++counts["piers"][sim::pierTypeName(p.pierType)];
    ++counts["abutments"][sim::abutmentTypeName(p.abutmentType)];
    ++counts["crossing"][sim::crossingName(p.crossing)];
    ++counts["alignment"][p.alignmentName()];
    ++counts["sensor"][sensor];
    auto& s = pointsBySensor[sensor];
    for (int c = 0; c < 4; ++c)
      s[c] += n[c];
  }

  std::string text() const
  {
    std::string out;
    char line[256];
    for (const auto& [category, choices] : counts)
    {
      out += category + ":";
      for (const auto& [name, k] : choices)
        out += " " + name + " " + std::to_string(k) + ";";
      out.back() = '\n';
    }
    out += "class shares by sensor (background / substructure / superstructure / parapet, %):\n";
    for (const auto& [sensor, n] : pointsBySensor)
    {
      const double t = double(n[0] + n[1] + n[2] + n[3]);
      std::snprintf(line, sizeof line, "  %-14s %5.1f %5.1f %5.1f %5.1f\n", sensor.c_str(), 100 * n[0] / t,
        100 * n[1] / t, 100 * n[2] / t, 100 * n[3] / t);
      out += line;
    }
    return out;
  }
};

/// The schema's class colours as swatches, for the contact sheet.
std::string legend()
{
  const ClassSchema& schema = ClassSchema::bridge4();
  std::string html = "<p>";
  for (int id = 0; id < 4; ++id)
  {
    const auto c = schema.color(static_cast<std::uint8_t>(id));
    char swatch[160];
    std::snprintf(swatch, sizeof swatch,
                  "<span style=\"background:#%02x%02x%02x;padding:0 10px;margin:0 4px 0 12px\"></span>",
                  c[0], c[1], c[2]);
    html += swatch + schema.label(static_cast<std::uint8_t>(id));
  }
  return html + "</p>\n";
}

class DatasetCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--count", count_, "Number of bridges")->check(CLI::Range(1, 10000));
    app.add_option("--seed", seed_, "Seed of the first bridge; bridge i uses seed + i");
    app.add_option("--out", out_, "Output folder (created)")->required();
    app.add_option("--mode", mode_, "uav (simulated LiDAR: the VLP-16 unless --sensor or --mix says otherwise) or sampling")
      ->check(CLI::IsMember({ "uav", "sampling" }));
    app.add_option("--voxel", voxel_, "uav: output voxel (m) of the VLP-16 clouds (default 0.05; --sensor and --mix draw their own)");
    app.add_option("--density", density_, "sampling: points per m² (default 100)");
    app.add_option("--mesh-format", meshFormat_, "Scene mesh files: ply (default) or obj")
      ->check(CLI::IsMember({ "ply", "obj" }));
    app.add_option("--sensor", sensor_, "uav: every bridge scanned by this sensor (" +
                     sim::sensorNames() + "), its settings drawn per bridge");
    app.add_option("--mix", mix_, "uav: 'default' draws the bridge family, the sensor and its settings per bridge")
      ->check(CLI::IsMember({ "default" }));
    app.add_option("--family", family_, "Every bridge of this superstructure family (" +
                     sim::girderTypeNames() + "), the rest of it drawn as --mix does");
    app.add_option("--preview", preview_, "Also a picture of every bridge's cloud (class colours) "
                   "and an index.html contact sheet in this folder");
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    if (!sensor_.empty() && !sim::findSensor(sensor_))
      throw Error("unknown sensor '" + sensor_ + "' (known: " + sim::sensorNames() + ")");
    if (!sensor_.empty() && !mix_.empty())
      throw Error("--sensor pins one sensor and --mix draws them: give one of the two");
    sim::BridgeParameters::draw(seed_, !mix_.empty(), family_); // a bad family fails before any file
    std::filesystem::create_directories(out_);
    TerminalProgress progress(quiet_);
    std::string bridgesJson, csv = "bridge,seed,background,substructure,superstructure,parapet,total\n";
    std::array<std::uint64_t, 4> sum{};
    std::string table, sheet;
    DrawTally tally;
    char line[512];
    for (int i = 0; i < count_; ++i)
    {
      const std::uint64_t seed = seed_ + std::uint64_t(i);
      char stem[32];
      std::snprintf(stem, sizeof stem, "bridge_%03d", i);
      progress.setStage(std::string("Bridge ") + stem);
      ProgressSpan span(&progress, double(i) / count_, double(i + 1) / count_);
      // The mix draws the widened bridge families too; without it, the paper's PSC bridges.
      const sim::BridgeScene scene =
        sim::generateBridgeScene(sim::BridgeParameters::draw(seed, !mix_.empty(), family_));
      std::string sensor = mode_ == "sampling" ? "sampling" : "vlp16";
      const std::string sceneFile = std::string(stem) + ".scene." + meshFormat_;
      writeMesh(scene.mesh, out_ / sceneFile);
      PointCloud cloud;
      std::string extra;
      if (mode_ == "sampling")
      {
        sim::SamplingOptions so;
        so.seed = seed;
        so.density = density_;
        cloud = sim::sampleMesh(scene.mesh, so, &span);
      }
      else if (!sensor_.empty() || !mix_.empty())
      {
        const sim::ScanOptions so = sim::drawScanOptions(seed, sensor_);
        sensor = so.sensor;
        sim::LidarResult r = sim::simulateScan(scene.mesh, so, &span);
        cloud = std::move(r.cloud);
        const std::string traj = std::string(stem) + ".trajectory.csv";
        writeFile(out_ / traj, sim::trajectoryCsv(r.trajectory));
        std::snprintf(line, sizeof line, ", \"trajectory\": \"%s\", \"scan_seconds\": %.1f, ",
          traj.c_str(), r.flightSeconds);
        extra = line + sim::describeScan(so);
      }
      else
      {
        sim::LidarOptions lo;
        lo.seed = seed;
        lo.outputVoxel = voxel_;
        sim::LidarResult r = sim::simulateUavLidar(scene.mesh, lo, &span);
        cloud = std::move(r.cloud);
        const std::string traj = std::string(stem) + ".trajectory.csv";
        writeFile(out_ / traj, sim::trajectoryCsv(r.trajectory));
        std::snprintf(line, sizeof line, ", \"trajectory\": \"%s\", \"flight_seconds\": %.1f, \"path_metres\": %.1f, \"path_warnings\": %zu",
          traj.c_str(), r.flightSeconds, r.path.length(), r.warnings.size());
        extra = line;
      }
      const std::string cloudFile = std::string(stem) + ".ply";
      writeCloud(cloud, out_ / cloudFile);
      if (!preview_.empty())
      {
        std::filesystem::create_directories(preview_);
        writePng(renderBridgeSheet(cloud, ClassSchema::bridge4(), 640),
                 preview_ / (std::string(stem) + ".png"));
        const auto found = cloud.metadata().find("synthetic.sensor");
        sheet += "<figure><img src=\"" + std::string(stem) + ".png\" width=\"640\" height=\"640\">"
                 "<figcaption>" + std::string(stem) + " &middot; seed " + std::to_string(seed) + " &middot; " +
                 (found != cloud.metadata().end() ? found->second : mode_) + " &middot; " +
                 std::to_string(cloud.size()) + " points<br>" + jsonEscape(scene.parameters.describe()) +
                 "</figcaption></figure>\n";
      }
      std::array<std::uint64_t, 4> n{};
      for (std::size_t k = 0; k < cloud.size(); ++k)
        if (cloud.labels()[k] < 4)
          ++n[cloud.labels()[k]];
      const std::uint64_t total = n[0] + n[1] + n[2] + n[3];
      for (int c = 0; c < 4; ++c)
        sum[c] += n[c];
      tally.add(scene.parameters, sensor, n);
      std::snprintf(line, sizeof line, "%s,%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 ",%" PRIu64 "\n",
        stem, seed, n[0], n[1], n[2], n[3], total);
      csv += line;
      std::snprintf(line, sizeof line, "%-11s %12" PRIu64 " %12" PRIu64 " %12" PRIu64 " %12" PRIu64 " %13" PRIu64
        "   %5.1f %5.1f %5.1f %5.1f\n", stem, n[0], n[1], n[2], n[3], total,
        100.0 * n[0] / total, 100.0 * n[1] / total, 100.0 * n[2] / total, 100.0 * n[3] / total);
      table += line;
      std::snprintf(line, sizeof line,
        "%s    {\"name\": \"%s\", \"seed\": %" PRIu64 ", \"scene\": \"%s\", \"cloud\": \"%s\", \"points\": %" PRIu64
        ", \"classes\": {\"background\": %" PRIu64 ", \"substructure\": %" PRIu64 ", \"superstructure\": %" PRIu64
        ", \"parapet\": %" PRIu64 "}",
        i ? ",\n" : "", stem, seed, sceneFile.c_str(), cloudFile.c_str(), total, n[0], n[1], n[2], n[3]);
      bridgesJson += line;
      bridgesJson += extra + ", \"description\": \"" + jsonEscape(scene.parameters.describe()) +
        "\", \"draw\": " + scene.parameters.toJson() + "}";
    }
    progress.finish();
    const std::uint64_t all = sum[0] + sum[1] + sum[2] + sum[3];
    std::snprintf(line, sizeof line, "%-11s %12" PRIu64 " %12" PRIu64 " %12" PRIu64 " %12" PRIu64 " %13" PRIu64
      "   %5.1f %5.1f %5.1f %5.1f\n", "all", sum[0], sum[1], sum[2], sum[3], all,
      100.0 * sum[0] / all, 100.0 * sum[1] / all, 100.0 * sum[2] / all, 100.0 * sum[3] / all);
    const std::string header = "bridge        background  substructure superstructure  parapet        total   back%  sub% super% para%\n";
    const std::string fullTable = header + table + line;
    writeFile(out_ / "classes.csv", csv);
    if (!preview_.empty())
      writeFile(preview_ / "index.html",
                "<!doctype html><meta charset=\"utf-8\"><title>Trestle dataset " + out_.string() +
                  "</title><style>body{background:#222;color:#ddd;font:13px sans-serif}"
                  "figure{display:inline-block;margin:6px;width:640px;vertical-align:top}</style>\n" +
                  legend() + sheet);
    writeFile(out_ / "classes.txt", fullTable);
    writeFile(out_ / "draws.txt", tally.text());
    std::snprintf(line, sizeof line,
      "{\n  \"generator\": \"trestle dataset\",\n  \"schema\": \"bridge-4class\",\n  \"mode\": \"%s\",\n"
      "  \"first_seed\": %" PRIu64 ",\n  \"count\": %d,\n  \"voxel\": %g,\n  \"density\": %g,\n  \"bridges\": [\n",
      mode_.c_str(), seed_, count_, mode_ == "uav" ? voxel_ : 0.0, mode_ == "sampling" ? density_ : 0.0);
    writeFile(out_ / "manifest.json", std::string(line) + bridgesJson + "\n  ]\n}\n");
    if (!quiet_)
      std::printf("%s\n%s", fullTable.c_str(), tally.text().c_str());
    if (!preview_.empty())
      std::printf("contact sheet: %s\n", (preview_ / "index.html").c_str());
    return 0;
  }

private:
  int count_ = 8;
  std::uint64_t seed_ = 1;
  std::filesystem::path out_, preview_;
  std::string mode_ = "uav", meshFormat_ = "ply", sensor_, mix_, family_;
  double voxel_ = 0.05, density_ = 100;
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(DatasetCommand, "dataset");

} // namespace trestle::cli
