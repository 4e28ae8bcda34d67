#pragma once
// Trains a SuperpointTransformer on partitioned, labelled clouds: the loss of Eq. 4 (level-1
// cross-entropy on each superpoint's majority label weighted by its size, plus mu times the
// level-2 cross-entropy against each superpoint's label distribution), AdamW with a cosine
// learning-rate schedule, rotation about z, scaling and jitter, one cloud per step (batch 1, as
// in the paper). The point MLP sees a random sample of the model's voxelsPerSuperpoint voxels of
// every level-1 superpoint. Deterministic on the CPU: the same seed trains the same weights.

#include <cstdint>
#include <memory>
#include <vector>

namespace trestle
{

struct Augmentation;
struct Partition;
class Progress;
class SuperpointTransformer;

struct TrainingOptions
{
  int epochs = 200; ///< length of the cosine schedule
  double learningRate = 3e-3;
  double finalLearningRate = 3e-5;
  double weightDecay = 1e-4;
  double mu = 0.5; ///< weight of the level-2 term of Eq. 4
  bool augment = true;
  double maxScaleChange = 0.1; ///< scale drawn from [1 - x, 1 + x]
  double jitter = 0.01; ///< std-dev of noise on voxel inputs
  /// Probability that a cloud's intensity input is zeroed for a step (augmentation).
  double intensityDropout = 0.3;
  /// Probabilities that a step's intensity is shuffled between voxels, or passed through a random
  /// non-monotone map (another sensor's idea of brightness); drawn after the dropout.
  double intensityShuffle = 0.1;
  double intensityRemap = 0.3;
  /// Mirror half of the steps (y -> -y).
  bool mirror = true;
  /// Weights each class's terms of Eq. 4 by 1 / sqrt(its share of the labelled training points)
  /// (normalised so the point-weighted mean weight is 1): rare parapets count for more.
  bool balanceClasses = true;
  /// > 0: every step trains on a crop (TrainingCrop.h) of this radius in metres (XY) around a
  /// random level-2 superpoint instead of the whole cloud, cropsPerCloud steps per cloud and
  /// epoch. Many more optimiser steps for the same CPU time.
  double cropRadius = 0;
  int cropsPerCloud = 1;
  std::uint64_t seed = 0;
};

struct EpochStats
{
  int epoch = 0; ///< 1-based
  double loss = 0; ///< mean over the epoch's clouds
  double level1Loss = 0;
  double level2Loss = 0;
  double learningRate = 0;
  double level1Accuracy = 0; ///< share of labelled points whose superpoint got its majority label
};

class ModelTrainer
{
public:
  ModelTrainer(SuperpointTransformer& model, const TrainingOptions& options);
  ~ModelTrainer();

  /// One pass over the clouds (each must be partitioned with labels). Throws Error when one has
  /// no labels or another class count.
  EpochStats trainEpoch(const std::vector<const Partition*>& clouds, Progress* progress = nullptr);
  int epochsDone() const noexcept;
  /// Continues a schedule (resume): the next epoch is `epochs + 1`.
  void setEpochsDone(int epochs) noexcept;
  /// Class weights of the loss in schema order (all 1 until the first epoch, or without
  /// balanceClasses).
  const std::vector<double>& classWeights() const noexcept;

private:
  /// The cosine schedule's rate for `epoch` (1-based), set on the optimizer.
  double scheduleLearningRate(int epoch);
  /// What one step trains on (a crop of `whole`, kept in `crop`, or `whole`) and its
  /// augmentation draw.
  const Partition& stepCloud(const Partition& whole, Partition& crop, Augmentation& aug);

  struct State;
  std::unique_ptr<State> state_;
};

} // namespace trestle
