// trestle-bench oracle: strokes a scripted annotator that knows the truth needs to bring a
// held-out simulated UAV bridge to 99 % point accuracy (OracleAnnotator), starting from no
// labels and, when a model file is given or shipped (resources/models/*.tmdl, *.tmodel), from
// that model's prediction. The bridge is simulated here from a scene seed the training sets do
// not use by default (--seed), so the figure is reproducible from the command alone.

#include "BenchCommand.h"
#include "BenchUtil.h"
#include "core/cloud/ClassSchema.h"
#include "core/eval/OracleAnnotator.h"
#include "core/io/CloudIO.h"
#include "core/model/SuperpointTransformer.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionParametersJson.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/LidarSimulator.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace trestle::bench
{
namespace
{

namespace fs = std::filesystem;

/// A model file in the source tree's or the install's models folder, if there is one.
std::optional<fs::path> findShippedModel()
{
  std::error_code ec;
  const fs::path bin = fs::read_symlink("/proc/self/exe", ec).parent_path();
  for (const fs::path& dir : { bin / "../share/trestle/models", bin / "../../resources/models" })
  {
    if (!fs::is_directory(dir, ec))
      continue;
    std::optional<fs::path> found;
    for (const auto& entry : fs::directory_iterator(dir, ec))
    {
      const auto ext = entry.path().extension();
      if ((ext == ".tmdl" || ext == ".tmodel") && (!found || entry.path() < *found))
        found = entry.path();
    }
    if (found)
      return found;
  }
  return std::nullopt;
}

class OracleBench final : public BenchCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--seed", seed_, "Scene seed of the held-out bridge (default 101)");
    app.add_option(
      "--flight",
      flight_,
      "Seconds of UAV flight (default: the whole path, as trestle-cli dataset; quick 15)");
    app.add_option(
      "--output-voxel",
      outputVoxel_,
      "Keep one point per voxel of this size, metres (default 0.05, as trestle-cli dataset)");
    app.add_option("--input", input_, "A labelled cloud file instead of a simulated bridge");
    app.add_option("--model", model_, "Model file (default: resources/models/*.tmdl if any)");
    app.add_flag("--no-model", noModel_, "Only the run from no labels");
    app.add_option("--target", settings_.targetAccuracy, "Point accuracy to reach");
    app.add_option("--radius", settings_.strokeRadius, "Footprint of one stroke, metres");
    app.add_option("--inlier-noise-factor", partitionParameters_.inlierNoiseFactor,
      "Partition of the run from no labels: features from own-plane inliers within this many "
      "times the noise (0 = all neighbours)");
    app.add_option("--contact-strips", partitionParameters_.contactStrips,
      "Partition of the run from no labels: strips dissolved up to this many times the minimum "
      "size (0 = off)");
  }

  int run(const BenchContext& context) override
  {
    PointCloud cloud;
    if (!input_.empty())
      cloud = readCloud(input_);
    else
    {
      // The recipe of `trestle-cli dataset` (the model's training data): the whole flight path,
      // one point per 5 cm voxel. Quick: 15 s of it.
      const double flight = flight_ > 0 ? flight_ : context.quick ? 15.0 : 0.0;
      std::printf("# simulating bridge seed %llu, %s UAV flight, %.3g m output voxels\n",
                  static_cast<unsigned long long>(seed_),
                  flight > 0 ? (std::to_string(int(flight)) + " s of").c_str() : "the whole",
                  outputVoxel_);
      std::fflush(stdout);
      const sim::BridgeScene scene = sim::generateBridgeScene(seed_);
      sim::LidarOptions lo;
      lo.seed = seed_;
      if (flight > 0)
        lo.maxFlightSeconds = flight;
      lo.outputVoxel = outputVoxel_;
      cloud = sim::simulateUavLidar(scene.mesh, lo).cloud;
    }
    if (!cloud.hasLabels())
    {
      std::printf("# the cloud has no labels: nothing to measure\n");
      return 1;
    }
    report("oracle.points", double(cloud.size()), "points");
    const std::vector<std::uint8_t> truth(cloud.labels(), cloud.labels() + cloud.size());
    int failures = 0;

    {
      const Partition partition = computePartition(cloud, partitionParameters_);
      failures += measure("oracle.none.", partition, truth, {});
    }

    std::optional<fs::path> model;
    if (!noModel_)
      model = model_.empty() ? findShippedModel() : std::optional<fs::path>(model_);
    if (!model)
    {
      std::printf("# no model file (resources/models/*.tmdl): the run from a prediction is "
                  "skipped\n");
      return failures;
    }
    std::printf("# model %s\n", model->c_str());
    const SuperpointTransformer net = SuperpointTransformer::load(*model, &ClassSchema::bridge4());
    // The partition the model was trained on, as its file records it.
    const Partition partition =
      computePartition(cloud, readPartitionParametersJson(net.partitionParametersJson()));
    const SuperpointPrediction prediction = net.predict(partition);
    std::vector<std::uint8_t> predicted(cloud.size());
    applyPrediction(partition, prediction, predicted.data(), nullptr);
    failures += measure("oracle.model.", partition, truth, std::move(predicted));
    return failures;
  }

private:
  int measure(const std::string& prefix,
              const Partition& partition,
              const std::vector<std::uint8_t>& truth,
              std::vector<std::uint8_t> labels)
  {
    OracleResult r;
    const double seconds = timeSeconds(
      [&] { r = runOracleAnnotator(partition, truth.data(), truth.size(), labels, settings_); });
    report(prefix + "start_accuracy", r.startAccuracy, "");
    report(prefix + "final_accuracy", r.finalAccuracy, "");
    report(prefix + "strokes", double(r.strokes), "strokes");
    for (std::size_t l = 0; l < r.strokesPerLevel.size(); ++l)
      report(prefix + "strokes_level" + std::to_string(l), double(r.strokesPerLevel[l]), "strokes");
    report(prefix + "time", seconds, "s");
    if (!r.reachedTarget)
      std::printf("# warning: %s did not reach the target accuracy\n", prefix.c_str());
    std::fflush(stdout);
    return r.reachedTarget ? 0 : 1;
  }

  std::uint64_t seed_ = 101;
  double flight_ = 0;
  double outputVoxel_ = 0.05;
  PartitionParameters partitionParameters_; ///< of the run from no labels (defaults)
  std::string input_, model_;
  bool noModel_ = false;
  OracleSettings settings_;
};

} // namespace

TRESTLE_REGISTER_BENCH(
  OracleBench,
  "oracle",
  45,
  "Strokes a truth-knowing annotator needs to reach 99 % accuracy on a held-out bridge");

} // namespace trestle::bench
