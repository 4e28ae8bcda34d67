// trestle-cli infer CLOUD [--model MODEL] [--partition P.tpart] --out PRED.ply: partitions the
// cloud with the model's partition parameters (unless a partition is given), runs the
// Superpoint Transformer and writes the cloud with per-point `pred` and `confidence` columns.

#include "CliCommand.h"
#include "ModelInputs.h"
#include "TerminalProgress.h"

#include "core/io/CloudIO.h"
#include "core/model/CloudSegmentation.h"
#include "core/model/SuperpointTransformer.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionFile.h"
#include "core/util/DataPaths.h"
#include "core/util/Error.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace trestle::cli
{
namespace
{

class InferCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("CLOUD", cloud_, "Point cloud to segment")->required();
    app.add_option("--model,-m", model_, "Model file (default: the shipped bridge model)");
    app.add_option("--partition", partition_, "Use this partition of CLOUD (.tpart)");
    app.add_option("--out,-o", out_, "Cloud to write with pred and confidence columns")
      ->required();
    app.add_option("--threads", threads_, "LibTorch threads (0 = all cores)");
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    setModelThreadCount(threads_);
    retainFreedMemory();
    const auto started = std::chrono::steady_clock::now();
    const std::filesystem::path modelFile = requireModelFile(model_, "infer");
    const SuperpointTransformer model =
      SuperpointTransformer::load(modelFile, &ClassSchema::bridge4());
    if (const std::string warning = modelRecipeWarning(model); !warning.empty())
      std::fprintf(stderr, "trestle-cli infer: warning: %s\n", warning.c_str());
    PointCloud cloud;
    Partition partition;
    if (!partition_.empty())
    {
      {
        TerminalProgress progress(quiet_);
        cloud = readCloud(cloud_, {}, &progress);
      }
      partition = readPartition(partition_);
      const std::string differences =
        partitionRecipeDifferences(partition.parameters, modelPartitionParameters(model));
      if (!differences.empty())
        std::fprintf(stderr,
          "trestle-cli infer: warning: %s was not partitioned the way the model was trained: %s; "
          "predictions may be poorer. Leave out --partition to partition as the model expects.\n",
          partition_.c_str(), differences.c_str());
    }
    else
      partition = partitionFor(cloud_, modelPartitionParameters(model), quiet_, &cloud);
    if (!cloud.empty() && !cloud.intensityColumn())
      std::fprintf(stderr,
        "trestle-cli infer: note: '%s' has no intensity column; the model reads none there "
        "(it was trained with intensity hidden, shuffled or remapped in part of its steps)\n",
        cloud_.c_str());
    if (cloud.empty())
      throw FileError(cloud_, "holds no points");
    if (partition.voxels.pointToVoxel.size() != cloud.size())
      throw Error("infer: the partition covers " +
        std::to_string(partition.voxels.pointToVoxel.size()) + " points but '" + cloud_ +
        "' has " + std::to_string(cloud.size()) + "; it belongs to another cloud");
    const auto partitioned = std::chrono::steady_clock::now();
    SuperpointPrediction prediction;
    {
      TerminalProgress progress(quiet_);
      progress.setStage("Predicting");
      prediction = model.predict(partition, &progress);
      progress.finish();
    }
    addPredictionColumns(cloud, partition, prediction);
    const auto predicted = std::chrono::steady_clock::now();
    {
      TerminalProgress progress(quiet_);
      progress.setStage("Writing " + out_);
      writeCloud(cloud, out_, {}, &progress);
    }
    std::array<std::uint64_t, 256> counts{};
    for (std::size_t i = 0; i < cloud.size(); ++i)
      ++counts[cloud.prediction()[i]];
    std::printf("%zu points, %u level-1 superpoints; model %s\n", cloud.size(),
      partition.levels[0].count, modelFile.string().c_str());
    for (const ClassInfo& c : model.schema().classes())
      std::printf("  %-16s %12llu  %6.2f %%\n", c.name.c_str(),
        static_cast<unsigned long long>(counts[c.id]),
        100.0 * static_cast<double>(counts[c.id]) / static_cast<double>(cloud.size()));
    auto seconds = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
    std::printf("load + partition %.2f s, prediction %.2f s\n", seconds(started, partitioned),
      seconds(partitioned, predicted));
    return 0;
  }

private:
  std::string cloud_, model_, partition_, out_;
  int threads_ = 0;
  bool quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(InferCommand, "infer");

} // namespace trestle::cli
