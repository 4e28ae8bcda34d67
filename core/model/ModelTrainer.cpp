#include "core/model/ModelTrainer.h"

#include "core/model/detail/ModelImpl.h"
#include "core/model/TrainingCrop.h"
#include "core/model/detail/SegmentOps.h"
#include "core/partition/Partition.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <array>
#include <map>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <random>

namespace trestle
{

struct ModelTrainer::State
{
  SuperpointTransformer& model;
  TrainingOptions options;
  std::unique_ptr<torch::optim::AdamW> optimizer;
  int epochsDone = 0;
  std::mt19937_64 rng;
  std::vector<double> classWeights;
  bool weightsChosen = false;
  std::map<const Partition*, std::array<double, 4>> spheres; ///< per cloud, for crops

  State(SuperpointTransformer& m, const TrainingOptions& o)
    : model(m)
    , options(o)
    , rng(o.seed)
  {
  }
};

namespace
{

/// One step's random augmentation (the cloud sphere of a crop is set by the caller).
void drawAugmentation(const TrainingOptions& o, std::mt19937_64& rng, Augmentation& aug)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  aug.rotation = 2.0 * 3.141592653589793 * unit(rng);
  aug.scale = 1.0 + o.maxScaleChange * (2.0 * unit(rng) - 1.0);
  aug.jitter = o.jitter;
  aug.seed = rng();
  aug.dropIntensity = unit(rng) < o.intensityDropout;
  const double change = unit(rng);
  aug.shuffleIntensity = change < o.intensityShuffle;
  aug.remapIntensity =
    !aug.shuffleIntensity && change < o.intensityShuffle + o.intensityRemap ? rng() | 1 : 0;
  aug.mirror = o.mirror && unit(rng) < 0.5;
}

/// Up to `cap` random voxels of every level-1 superpoint, grouped by superpoint.
void sampleVoxels(const SceneFeatures& scene, int cap, std::mt19937_64& rng,
  std::vector<std::uint32_t>& voxels, std::vector<std::int64_t>& offsets)
{
  voxels.clear();
  offsets.assign(1, 0);
  std::vector<std::uint32_t> pool;
  for (std::uint32_t s = 0; s < scene.level1.count; ++s)
  {
    const auto begin = scene.voxelOrder.begin() + scene.voxelOffsets[s];
    const auto end = scene.voxelOrder.begin() + scene.voxelOffsets[s + 1];
    const std::size_t n = static_cast<std::size_t>(end - begin);
    if (cap <= 0 || n <= static_cast<std::size_t>(cap))
      voxels.insert(voxels.end(), begin, end);
    else
    {
      pool.assign(begin, end);
      // Partial Fisher-Yates with our own draws: std::shuffle's use of the engine is not
      // specified, which would make runs differ between standard libraries.
      for (int i = 0; i < cap; ++i)
      {
        const std::size_t j = i + static_cast<std::size_t>(rng() % (n - i));
        std::swap(pool[i], pool[j]);
      }
      voxels.insert(voxels.end(), pool.begin(), pool.begin() + cap);
    }
    offsets.push_back(static_cast<std::int64_t>(voxels.size()));
  }
}

} // namespace

ModelTrainer::ModelTrainer(SuperpointTransformer& model, const TrainingOptions& options)
  : state_(std::make_unique<State>(model, options))
{
  auto& network = model.impl().network;
  state_->optimizer = std::make_unique<torch::optim::AdamW>(network->parameters(),
    torch::optim::AdamWOptions(options.learningRate).weight_decay(options.weightDecay));
}

ModelTrainer::~ModelTrainer() = default;

int ModelTrainer::epochsDone() const noexcept { return state_->epochsDone; }
void ModelTrainer::setEpochsDone(int epochs) noexcept { state_->epochsDone = epochs; }
const std::vector<double>& ModelTrainer::classWeights() const noexcept
{
  return state_->classWeights;
}

namespace
{

/// 1 / sqrt(share) per schema class over the labelled voxels of all clouds, scaled so that
/// sum(share * weight) = 1; classes absent from the data get weight 1.
std::vector<double> balancedClassWeights(const std::vector<const Partition*>& clouds,
  const ClassSchema& schema)
{
  const std::size_t k = schema.size();
  std::vector<double> count(k, 0.0);
  for (const Partition* p : clouds)
  {
    const VoxelSet& v = p->voxels;
    if (v.labelHistogram.empty())
      continue;
    const std::size_t stride = static_cast<std::size_t>(v.classCount) + 1;
    for (std::size_t c = 0; c < k; ++c)
    {
      const int id = schema.classes()[c].id;
      if (id >= v.classCount)
        continue;
      for (std::size_t i = 0; i < v.count; ++i)
        count[c] += v.labelHistogram[i * stride + static_cast<std::size_t>(id)];
    }
  }
  double total = 0;
  for (double n : count)
    total += n;
  std::vector<double> weight(k, 1.0);
  if (total <= 0)
    return weight;
  double mean = 0;
  for (std::size_t c = 0; c < k; ++c)
    if (count[c] > 0)
    {
      weight[c] = 1.0 / std::sqrt(count[c] / total);
      mean += count[c] / total * weight[c];
    }
  for (std::size_t c = 0; c < k; ++c)
    if (count[c] > 0)
      weight[c] /= mean;
  return weight;
}

/// TRESTLE_MODEL_TRACE=1 prints the wall time of each stage of a training step to stderr.
class StepTrace
{
public:
  void lap(const char* stage)
  {
    if (!enabled_)
      return;
    const auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "train: %-12s %.3f s\n", stage, std::chrono::duration<double>(now - clock_).count());
    clock_ = now;
  }
  bool enabled() const { return enabled_; }

private:
  bool enabled_ = std::getenv("TRESTLE_MODEL_TRACE") != nullptr;
  std::chrono::steady_clock::time_point clock_ = std::chrono::steady_clock::now();
};

/// Eq. 4's loss of one step and what the epoch's statistics add from it.
struct StepLoss
{
  bool taught = false; ///< false: the crop had no labelled point
  double loss = 0, level1 = 0, level2 = 0, correct = 0, labelled = 0;
};

/// Eq. 4 on the network's output for `scene`: cross-entropy on each level-1 superpoint's
/// majority label weighted by its size, plus mu times the level-2 term against the label
/// distribution. Sizes count labelled raw points only; |C| is the crop's labelled point count.
StepLoss backpropagate(const SceneFeatures& scene, const model::NetworkOutput& out,
  const torch::Tensor& classWeight, int classCount, double mu, torch::optim::AdamW& optimizer,
  const torch::Device& device)
{
  StepLoss result;
  const torch::Tensor hist1 = torch::from_blob(const_cast<float*>(scene.level1.labelHistogram.data()),
    { static_cast<std::int64_t>(scene.level1.count), classCount }, torch::kFloat32)
                                .to(device);
  const torch::Tensor hist2 = torch::from_blob(const_cast<float*>(scene.level2.labelHistogram.data()),
    { static_cast<std::int64_t>(scene.level2.count), classCount }, torch::kFloat32)
                                .to(device);
  const torch::Tensor size1 = hist1.sum(1);
  const torch::Tensor size2 = hist2.sum(1);
  const double total = size1.sum().item<double>();
  if (total <= 0)
    return result; // a cloud without a single labelled point teaches nothing
  const torch::Tensor majority = hist1.argmax(1);
  const torch::Tensor logp1 = torch::log_softmax(out.level1Logits, 1);
  const torch::Tensor ce1 = -logp1.gather(1, majority.unsqueeze(1)).squeeze(1);
  const torch::Tensor loss1 = (size1 * classWeight.index_select(0, majority) * ce1).sum() / total;
  const torch::Tensor distribution = hist2 / size2.clamp_min(1.0).unsqueeze(1);
  const torch::Tensor ce2 =
    -(distribution * classWeight.unsqueeze(0) * torch::log_softmax(out.level2Logits, 1)).sum(1);
  const torch::Tensor loss2 = (size2 * ce2).sum() / total;
  const torch::Tensor loss = loss1 + mu * loss2;

  optimizer.zero_grad();
  loss.backward();
  optimizer.step();

  result.taught = true;
  result.loss = loss.item<double>();
  result.level1 = loss1.item<double>();
  result.level2 = loss2.item<double>();
  torch::NoGradGuard noGrad;
  const torch::Tensor hit = out.level1Logits.argmax(1).eq(majority).to(torch::kFloat32);
  result.correct = (hit * hist1.gather(1, majority.unsqueeze(1)).squeeze(1)).sum().item<double>();
  result.labelled = total;
  return result;
}

} // namespace

/// Sets the cosine schedule's learning rate for epoch `epoch` (1-based) on every group.
double ModelTrainer::scheduleLearningRate(int epoch)
{
  State& st = *state_;
  const TrainingOptions& o = st.options;
  const double t = std::min(1.0, static_cast<double>(epoch - 1) / std::max(1, o.epochs - 1));
  const double rate = o.finalLearningRate +
    0.5 * (o.learningRate - o.finalLearningRate) * (1.0 + std::cos(3.141592653589793 * t));
  for (auto& group : st.optimizer->param_groups())
    static_cast<torch::optim::AdamWOptions&>(group.options()).lr(rate);
  return rate;
}

EpochStats ModelTrainer::trainEpoch(const std::vector<const Partition*>& clouds,
  Progress* progress)
{
  State& st = *state_;
  const TrainingOptions& o = st.options;
  SuperpointTransformer::Impl& impl = st.model.impl();
  model::SptNetworkImpl& network = *impl.network;
  const int classCount = static_cast<int>(impl.schema.size());
  const torch::Device device = impl.device;

  if (!st.weightsChosen)
  {
    st.classWeights = o.balanceClasses ? balancedClassWeights(clouds, impl.schema)
                                       : std::vector<double>(impl.schema.size(), 1.0);
    st.weightsChosen = true;
  }
  std::vector<float> weightValues(st.classWeights.begin(), st.classWeights.end());
  const torch::Tensor classWeight =
    torch::from_blob(weightValues.data(), { classCount }, torch::kFloat32).to(device);

  EpochStats stats;
  stats.epoch = ++st.epochsDone;
  stats.learningRate = scheduleLearningRate(stats.epoch);

  // Visit clouds (each cropsPerCloud times when cropping) in a seeded random order.
  const std::size_t visits = o.cropRadius > 0 ? static_cast<std::size_t>(std::max(1, o.cropsPerCloud)) : 1;
  std::vector<std::size_t> order(clouds.size() * visits);
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i % clouds.size();
  for (std::size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[st.rng() % i]);

  network.train();
  StepTrace trace;
  double correct = 0, labelled = 0;
  std::vector<std::uint32_t> voxels;
  std::vector<std::int64_t> offsets;
  std::vector<float> rows;
  for (std::size_t step = 0; step < order.size(); ++step)
  {
    Partition crop;
    Augmentation aug;
    const Partition& partition = stepCloud(*clouds[order[step]], crop, aug);
    const SceneFeatures scene =
      assembleScene(partition, impl.schema, impl.config.elevationScale, aug,
        impl.config.maxNeighbours, impl.config.featureVersion);
    if (scene.level1.labelHistogram.empty())
      throw Error("training needs labelled clouds; a partition has no label histograms");
    trace.lap("assembly");
    if (trace.enabled())
      std::fprintf(stderr, "train: %u + %u superpoints, %zu + %zu directed edges\n",
        scene.level1.count, scene.level2.count, scene.level1.edgeCount(),
        scene.level2.edgeCount());
    sampleVoxels(scene, impl.config.voxelsPerSuperpoint, st.rng, voxels, offsets);
    rows.resize(voxels.size() * kVoxelInputCount);
    assembleVoxelInputs(partition, scene, voxels.data(), voxels.size(), rows.data());
    const torch::Tensor inputs = torch::from_blob(rows.data(),
      { static_cast<std::int64_t>(voxels.size()), kVoxelInputCount }, torch::kFloat32)
                                   .to(device);
    const model::SceneTensors tensors = model::toTensors(scene, device);
    trace.lap("voxel rows");
    const torch::Tensor pooled = model::segmentMax(network.pointStage(inputs), offsets);
    trace.lap("point stage");
    const model::NetworkOutput out = network.forward(pooled, tensors);
    trace.lap("transformer");
    const StepLoss l = backpropagate(scene, out, classWeight, classCount, o.mu, *st.optimizer, device);
    trace.lap("backward");
    if (!l.taught)
      continue;
    stats.loss += l.loss;
    stats.level1Loss += l.level1;
    stats.level2Loss += l.level2;
    correct += l.correct;
    labelled += l.labelled;
    reportProgress(progress, static_cast<double>(step + 1) / static_cast<double>(order.size()));
  }
  const double n = std::max<std::size_t>(1, order.size());
  stats.loss /= n;
  stats.level1Loss /= n;
  stats.level2Loss /= n;
  stats.level1Accuracy = labelled > 0 ? correct / labelled : 0.0;
  return stats;
}

/// The cloud one step trains on: a crop of `whole` around a random level-2 superpoint when
/// cropping (kept in `crop`), else the whole cloud; and the step's augmentation draw.
const Partition& ModelTrainer::stepCloud(const Partition& whole, Partition& crop, Augmentation& aug)
{
  State& st = *state_;
  const TrainingOptions& o = st.options;
  if (o.cropRadius > 0)
  {
    auto sphere = st.spheres.find(&whole);
    if (sphere == st.spheres.end())
      sphere = st.spheres.emplace(&whole, cloudSphereOf(whole)).first;
    aug.cloudSphere = sphere->second;
    const PartitionLevel& l2 = whole.levels.at(1);
    const std::size_t q = static_cast<std::size_t>(st.rng() % std::max<std::uint32_t>(1, l2.count));
    crop = cropPartition(whole, l2.centroid[3 * q], l2.centroid[3 * q + 1], o.cropRadius);
  }
  if (o.augment)
    drawAugmentation(o, st.rng, aug);
  return o.cropRadius > 0 ? crop : whole;
}

} // namespace trestle
