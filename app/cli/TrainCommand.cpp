// trestle-cli train --train LIST --val LIST [--init MODEL [--resume]] --epochs N --out MODEL:
// trains the Superpoint Transformer (Eq. 4, AdamW, cosine schedule, augmentation), prints loss
// and validation mIoU every epoch, keeps the best-on-validation model in --out and the latest in
// --out + ".last" (for --resume; the optimizer's moments are not kept, only the schedule).

#include "CliCommand.h"
#include "ModelInputs.h"

#include "core/eval/SegmentationMetrics.h"
#include "core/model/Calibration.h"
#include "core/model/ModelTrainer.h"
#include "core/model/PartitionEvaluation.h"
#include "core/model/SuperpointTransformer.h"
#include "core/model/TrainingCrop.h"
#include "core/util/Error.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>

namespace trestle::cli
{
namespace
{

class TrainCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--train", train_, "Training clouds or partitions (.tpart), or .txt lists")
      ->required();
    app.add_option("--val", val_, "Validation clouds or partitions, or .txt lists");
    app.add_option("--init", init_, "Start from this model file");
    app.add_flag("--resume", resume_, "Continue --init's cosine schedule where it stopped");
    app.add_option("--epochs", options_.epochs, "Epochs (length of the cosine schedule)")
      ->check(CLI::Range(1, 100000));
    app.add_option("--out,-o", out_, "Model file to write (best on validation)")->required();
    app.add_option("--lr", options_.learningRate, "Peak learning rate (AdamW)");
    app.add_option("--weight-decay", options_.weightDecay, "AdamW weight decay");
    app.add_option("--mu", options_.mu, "Weight of the level-2 loss of Eq. 4");
    app.add_option("--seed", options_.seed, "Seed of weights, augmentation and sampling");
    app.add_option("--max-voxels", config_.voxelsPerSuperpoint,
      "Voxels per level-1 superpoint for the point MLP, in training and prediction (new models)");
    app.add_flag("--no-augment", noAugment_, "No rotation, scaling, jitter or intensity dropout");
    app.add_option("--intensity-dropout", options_.intensityDropout,
      "Probability that a cloud's intensity is hidden for a step")
      ->check(CLI::Range(0.0, 1.0));
    app.add_option("--crop-radius", options_.cropRadius,
      "Train on crops of this radius (m, XY) around random level-2 superpoints (0 = whole clouds)");
    app.add_option("--crops-per-cloud", options_.cropsPerCloud, "Crops per cloud and epoch")
      ->check(CLI::Range(1, 1000));
    app.add_flag("--no-balance", noBalance_, "No class weights (rare classes weigh as much)");
    app.add_option("--neighbours", config_.maxNeighbours,
      "Nearest graph neighbours each superpoint attends to (new models; 0 = all)");
    app.add_option("--dim", config_.dim, "Width of the transformer stages");
    app.add_option("--heads", config_.heads, "Attention heads");
    app.add_option("--threads", threads_, "LibTorch threads (0 = all cores)");
    app.add_option("--voxel", partition_.voxelSize, "Voxel size when partitioning clouds");
    app.add_option("--lambda", partition_.lambdas, "Regularisation per level when partitioning")
      ->delimiter(',');
    app.add_flag("--no-calibrate", noCalibrate_,
      "Keep the softmax uncalibrated (by default the best model's temperature is fitted on the "
      "validation clouds)");
    app.add_flag("--quiet,-q", quiet_, "No progress output");
  }

  int run() override
  {
    options_.augment = !noAugment_;
    options_.balanceClasses = !noBalance_;
    setModelThreadCount(threads_);
    retainFreedMemory();
    const ClassSchema& schema = ClassSchema::bridge4();
    const std::vector<std::string> trainFiles = expandCloudList(train_);
    const std::vector<std::string> valFiles = expandCloudList(val_);
    if (trainFiles.empty())
      throw Error("train: no training clouds");

    SuperpointTransformer model = init_.empty()
      ? SuperpointTransformer(schema, config_, options_.seed)
      : SuperpointTransformer::load(init_, &schema);
    if (!init_.empty() && model.partitionParametersJson() != "{}")
      partition_ = partitionParametersFromJson(model.partitionParametersJson());

    std::vector<Partition> trainSet, valSet;
    for (const std::string& f : trainFiles)
      trainSet.push_back(load(f, true));
    for (const std::string& f : valFiles)
      valSet.push_back(load(f, true));
    // The model records how its partitions were made (read from .tpart files, or partition_
    // for clouds partitioned here), so that infer partitions a new cloud the same way.
    const std::string used = comparableParameters(trainSet.front().parameters);
    for (std::size_t i = 0; i < trainSet.size() + valSet.size(); ++i)
    {
      const Partition& p = i < trainSet.size() ? trainSet[i] : valSet[i - trainSet.size()];
      const std::string& file =
        i < trainSet.size() ? trainFiles[i] : valFiles[i - trainSet.size()];
      if (comparableParameters(p.parameters) != used)
        throw Error("train: '" + file + "' was partitioned with " +
          comparableParameters(p.parameters) + ", '" + trainFiles.front() + "' with " + used +
          "; one model needs one partition recipe");
    }
    if (!init_.empty() && model.partitionParametersJson() != "{}" &&
      comparableParameters(partitionParametersFromJson(model.partitionParametersJson())) != used)
      throw Error("train: the partitions were made with other parameters than --init's model "
                  "was trained on: " + used + " vs " + model.partitionParametersJson());
    model.setPartitionParametersJson(partitionParametersToJson(trainSet.front().parameters));
    std::vector<const Partition*> trainPointers;
    for (const Partition& p : trainSet)
      trainPointers.push_back(&p);

    ModelTrainer trainer(model, options_);
    int startEpoch = 0;
    double best = -1;
    double previousSeconds = 0; // training time of the run being resumed
    if (resume_ && !init_.empty())
    {
      const nlohmann::json manifest = nlohmann::json::parse(model.trainingManifestJson());
      startEpoch = manifest.value("epochs_done", 0);
      best = manifest.value("best_validation_miou", -1.0);
      previousSeconds = manifest.value("training_seconds", 0.0);
      trainer.setEpochsDone(startEpoch);
    }
    std::printf("model: %zu parameters; %zu training, %zu validation clouds\n",
      model.parameterCount(), trainSet.size(), valSet.size());
    const auto started = std::chrono::steady_clock::now();
    auto epochStarted = started;
    for (int epoch = startEpoch; epoch < options_.epochs; ++epoch)
    {
      const EpochStats stats = trainer.trainEpoch(trainPointers);
      std::string classIous;
      std::optional<double> miou;
      nlohmann::json metrics;
      if (!valSet.empty())
      {
        ConfusionMatrix total(schema);
        for (const Partition& p : valSet)
          total.merge(evaluateOnPartition(p, model.predict(p), schema));
        const SegmentationMetrics m = SegmentationMetrics::fromMatrix(total);
        miou = m.meanIou;
        metrics["miou"] = m.meanIou ? nlohmann::json(*m.meanIou) : nlohmann::json(nullptr);
        metrics["overall_accuracy"] =
          m.overallAccuracy ? nlohmann::json(*m.overallAccuracy) : nlohmann::json(nullptr);
        for (const ClassMetrics& c : m.classes)
        {
          metrics["iou"][c.name] = c.iou ? nlohmann::json(*c.iou) : nlohmann::json(nullptr);
          char cell[64];
          if (c.iou)
            std::snprintf(cell, sizeof cell, "%s%s %.2f", classIous.empty() ? "" : ", ",
              c.name.c_str(), 100.0 * *c.iou);
          else
            std::snprintf(cell, sizeof cell, "%s%s n/a", classIous.empty() ? "" : ", ",
              c.name.c_str());
          classIous += cell;
        }
        metrics["epoch"] = stats.epoch;
      }
      const auto now = std::chrono::steady_clock::now();
      const double seconds =
        previousSeconds + std::chrono::duration<double>(now - started).count();
      const double epochSeconds = std::chrono::duration<double>(now - epochStarted).count();
      epochStarted = now;
      std::printf("epoch %4d  lr %.2e  loss %.4f (level 1 %.4f, level 2 %.4f)  train acc %.2f %%",
        stats.epoch, stats.learningRate, stats.loss, stats.level1Loss, stats.level2Loss,
        100.0 * stats.level1Accuracy);
      if (!valSet.empty())
      {
        if (miou)
          std::printf("  val mIoU %.2f (%s)", 100.0 * *miou, classIous.c_str());
        else
          std::printf("  val mIoU n/a (%s)", classIous.c_str());
      }
      std::printf("  %.0f s (total %.0f s)\n", epochSeconds, seconds);
      std::fflush(stdout);

      nlohmann::json manifest{ { "train", trainFiles }, { "validation", valFiles },
        { "epochs", options_.epochs }, { "epochs_done", stats.epoch },
        { "learning_rate", options_.learningRate }, { "mu", options_.mu },
        { "seed", options_.seed }, { "augment", options_.augment },
        { "voxels_per_superpoint", model.config().voxelsPerSuperpoint },
        { "intensity_dropout", options_.augment ? options_.intensityDropout : 0.0 },
        { "intensity_shuffle", options_.augment ? options_.intensityShuffle : 0.0 },
        { "intensity_remap", options_.augment ? options_.intensityRemap : 0.0 },
        { "mirror", options_.augment && options_.mirror },
        { "class_weights", trainer.classWeights() },
        { "weight_decay", options_.weightDecay }, { "crop_radius", options_.cropRadius },
        { "crops_per_cloud", options_.cropRadius > 0 ? options_.cropsPerCloud : 0 },
        { "max_neighbours", model.config().maxNeighbours },
        { "init", init_ }, { "training_seconds", seconds } };
      const bool improved = valSet.empty() || (miou && *miou > best);
      if (improved)
      {
        best = miou ? *miou : best;
        manifest["best_epoch"] = stats.epoch;
      }
      manifest["best_validation_miou"] = best;
      model.setTrainingManifestJson(manifest.dump());
      model.setValidationMetricsJson(metrics.is_null() ? "{}" : metrics.dump());
      model.save(out_ + ".last");
      if (improved)
        model.save(out_);
    }
    std::printf("best validation mIoU %s; model: %s\n",
      best >= 0 ? std::to_string(100.0 * best).c_str() : "n/a", out_.c_str());
    if (!valSet.empty() && !noCalibrate_)
      calibrate(valSet, schema);
    return 0;
  }

private:
  /// Fits the saved best model's softmax temperature on the validation clouds (Calibration.h)
  /// and saves it again with the fit in its validation metrics.
  void calibrate(const std::vector<Partition>& valSet, const ClassSchema& schema) const
  {
    SuperpointTransformer best = SuperpointTransformer::load(out_, &schema);
    best.setTemperature(1.0);
    CalibrationData data;
    for (const Partition& p : valSet)
      addCalibrationData(p, best.predict(p), schema, data);
    const TemperatureFit fit = fitTemperature(data);
    best.setTemperature(fit.temperature);
    nlohmann::json metrics = nlohmann::json::parse(best.validationMetricsJson());
    metrics["calibration"] = { { "temperature", fit.temperature },
      { "ece_before", fit.eceBefore }, { "ece_after", fit.eceAfter },
      { "nll_before", fit.nllBefore }, { "nll_after", fit.nllAfter } };
    best.setValidationMetricsJson(metrics.dump());
    best.save(out_);
    std::printf("calibration on the validation clouds: temperature %.3f, expected calibration "
                "error %.2f %% -> %.2f %%\n",
      fit.temperature, 100.0 * fit.eceBefore, 100.0 * fit.eceAfter);
  }

  /// The partition recipe as JSON, without the thread count (it does not change the recipe).
  static std::string comparableParameters(PartitionParameters p)
  {
    p.threads = 0;
    return partitionParametersToJson(p);
  }

  Partition load(const std::string& file, bool needLabels)
  {
    Partition p = partitionFor(file, partition_, quiet_);
    if (needLabels && p.voxels.labelHistogram.empty())
      throw FileError(file, "has no class labels to train or validate on");
    // Training reads at most voxelsPerSuperpoint voxels of a superpoint per step; keeping half
    // as many again leaves it a random choice and fits many bridges in memory.
    const int perSuperpoint = config_.voxelsPerSuperpoint > 0 ? config_.voxelsPerSuperpoint : 16;
    compactForTraining(p, std::max(24, perSuperpoint + perSuperpoint / 2));
    return p;
  }

  std::vector<std::string> train_, val_;
  std::string init_, out_;
  bool resume_ = false;
  bool noAugment_ = false;
  bool noBalance_ = false;
  bool noCalibrate_ = false;
  bool quiet_ = false;
  int threads_ = 0;
  TrainingOptions options_;
  ModelConfig config_;
  PartitionParameters partition_;
};

} // namespace

TRESTLE_REGISTER_COMMAND(TrainCommand, "train");

} // namespace trestle::cli
