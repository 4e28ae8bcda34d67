#include "core/model/SuperpointTransformer.h"

#include "core/model/detail/ModelImpl.h"
#include "core/model/detail/SegmentOps.h"
#include "core/partition/Partition.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <atomic>
#include <thread>

namespace trestle
{
namespace model
{

torch::Device preferredDevice()
{
  return torch::cuda::is_available() ? torch::Device(torch::kCUDA) : torch::Device(torch::kCPU);
}

namespace
{
std::atomic<bool> threadCountChosen{ false };

int coresPresent()
{
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}
} // namespace

void useAllCores()
{
  if (threadCountChosen.exchange(true))
    return;
  int threads = coresPresent();
  // TRESTLE_TORCH_THREADS overrides, e.g. when several jobs share the cores.
  if (const char* env = std::getenv("TRESTLE_TORCH_THREADS"))
    threads = std::max(1, std::atoi(env));
  at::set_num_threads(threads);
}

namespace
{

torch::Tensor longTensor(const std::vector<std::int64_t>& v, torch::Device device)
{
  return torch::from_blob(const_cast<std::int64_t*>(v.data()),
    { static_cast<std::int64_t>(v.size()) }, torch::kInt64)
    .to(device, /*non_blocking=*/false, /*copy=*/true);
}

torch::Tensor floatTensor(const std::vector<float>& v, std::int64_t columns, torch::Device device)
{
  return torch::from_blob(const_cast<float*>(v.data()),
    { static_cast<std::int64_t>(v.size()) / columns, columns }, torch::kFloat32)
    .to(device, false, true);
}

GraphTensors graphTensors(const LevelInputs& level, torch::Device device)
{
  GraphTensors g;
  g.source = longTensor(level.edgeSource, device);
  g.target = longTensor(level.edgeTarget, device);
  g.features = floatTensor(level.edgeFeatures, kEdgeInputCount, device);
  g.offsets = level.edgeOffsets;
  return g;
}

} // namespace

SceneTensors toTensors(const SceneFeatures& scene, torch::Device device)
{
  SceneTensors t;
  t.level1Inputs = floatTensor(scene.level1.features, kSuperpointInputCount, device);
  t.level2Inputs = floatTensor(scene.level2.features, kSuperpointInputCount, device);
  t.graph1 = graphTensors(scene.level1, device);
  t.graph2 = graphTensors(scene.level2, device);
  t.level1Parent = longTensor(scene.level1Parent, device);
  t.level1ByParent = longTensor(scene.level1ByParent, device);
  t.level2Offsets = scene.level2Offsets;
  return t;
}

torch::Tensor pooledPointFeatures(SptNetworkImpl& network, const Partition& partition,
  const SceneFeatures& scene, torch::Device device, Progress* progress)
{
  // Chunks of a few thousand rows keep the MLP's temporaries in cache and reuse one input
  // buffer (fresh multi-GB temporaries are slow here, ARCHITECTURE.md).
  constexpr std::size_t kChunk = 16384;
  const std::size_t voxels = scene.voxelOrder.size();
  const std::uint32_t* parent = partition.levels[0].parent.data();
  torch::InferenceMode inference;
  std::vector<float> inputs(kChunk * kVoxelInputCount);
  torch::Tensor pooled;
  float* pooledData = nullptr;
  std::int64_t width = 0;
  for (std::size_t begin = 0; begin < voxels; begin += kChunk)
  {
    const std::size_t n = std::min(kChunk, voxels - begin);
    const std::uint32_t* ids = scene.voxelOrder.data() + begin;
    assembleVoxelInputs(partition, scene, ids, n, inputs.data());
    torch::Tensor rows = torch::from_blob(inputs.data(),
      { static_cast<std::int64_t>(n), kVoxelInputCount }, torch::kFloat32);
    torch::Tensor features = network.pointStage(rows.to(device)).to(torch::kCPU).contiguous();
    if (!pooled.defined())
    {
      width = features.size(1);
      // The point MLP ends in a ReLU, so 0 is both the identity of the max and the value of a
      // superpoint without voxels (as in segmentMax).
      pooled = torch::zeros({ static_cast<std::int64_t>(scene.level1.count), width });
      pooledData = pooled.data_ptr<float>();
    }
    const float* f = features.data_ptr<float>();
    for (std::size_t i = 0; i < n; ++i)
    {
      float* target = pooledData + static_cast<std::int64_t>(parent[ids[i]]) * width;
      const float* row = f + static_cast<std::int64_t>(i) * width;
      for (std::int64_t c = 0; c < width; ++c)
        target[c] = std::max(target[c], row[c]);
    }
    reportProgress(progress, 0.9 * static_cast<double>(begin + n) / static_cast<double>(voxels));
  }
  return pooled.to(device);
}

} // namespace model

void setModelThreadCount(int threads)
{
  model::threadCountChosen = true;
  at::set_num_threads(threads > 0 ? threads : model::coresPresent());
}

SuperpointTransformer::SuperpointTransformer(const ClassSchema& schema, const ModelConfig& config,
  std::uint64_t seed)
  : impl_(std::make_unique<Impl>())
{
  if (config.dim % config.heads != 0)
    throw Error("model: dim " + std::to_string(config.dim) + " is not a multiple of heads " +
      std::to_string(config.heads));
  model::useAllCores();
  impl_->schema = schema;
  impl_->config = config;
  torch::manual_seed(seed);
  impl_->network = model::SptNetwork(config, static_cast<int>(schema.size()));
  impl_->device = model::preferredDevice();
  impl_->network->to(impl_->device);
}

SuperpointTransformer::SuperpointTransformer(std::unique_ptr<Impl> impl)
  : impl_(std::move(impl))
{
}

SuperpointTransformer::~SuperpointTransformer() = default;
SuperpointTransformer::SuperpointTransformer(SuperpointTransformer&&) noexcept = default;
SuperpointTransformer& SuperpointTransformer::operator=(SuperpointTransformer&&) noexcept = default;

const ClassSchema& SuperpointTransformer::schema() const noexcept { return impl_->schema; }
const ModelConfig& SuperpointTransformer::config() const noexcept { return impl_->config; }

std::size_t SuperpointTransformer::parameterCount() const
{
  std::size_t n = 0;
  for (const auto& p : impl_->network->parameters())
    n += static_cast<std::size_t>(p.numel());
  return n;
}

std::vector<float> SuperpointTransformer::flatParameters() const
{
  std::vector<float> out;
  out.reserve(parameterCount());
  for (const auto& p : impl_->network->parameters())
  {
    const torch::Tensor c = p.detach().to(torch::kCPU).contiguous();
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return out;
}

SuperpointPrediction SuperpointTransformer::predict(const Partition& partition,
  Progress* progress) const
{
  const SceneFeatures scene = assembleScene(partition, static_cast<int>(impl_->schema.size()),
    impl_->config.elevationScale);
  model::SptNetworkImpl& network = *impl_->network;
  network.eval();
  const torch::Tensor pooled =
    model::pooledPointFeatures(network, partition, scene, impl_->device, progress);
  torch::InferenceMode inference;
  const model::SceneTensors tensors = model::toTensors(scene, impl_->device);
  const torch::Tensor probabilities =
    torch::softmax(network.forward(pooled, tensors).level1Logits, 1).to(torch::kCPU).contiguous();
  SuperpointPrediction out;
  out.classCount = static_cast<int>(impl_->schema.size());
  const float* p = probabilities.data_ptr<float>();
  out.probabilities.assign(p, p + probabilities.numel());
  out.classId.resize(scene.level1.count);
  out.confidence.resize(scene.level1.count);
  for (std::uint32_t s = 0; s < scene.level1.count; ++s)
  {
    const float* row = p + static_cast<std::size_t>(s) * out.classCount;
    const int best = static_cast<int>(std::max_element(row, row + out.classCount) - row);
    out.classId[s] = impl_->schema.classes()[best].id;
    out.confidence[s] = row[best];
  }
  reportProgress(progress, 1.0);
  return out;
}

const std::string& SuperpointTransformer::partitionParametersJson() const noexcept
{
  return impl_->partitionParameters;
}
void SuperpointTransformer::setPartitionParametersJson(std::string json)
{
  impl_->partitionParameters = std::move(json);
}
const std::string& SuperpointTransformer::trainingManifestJson() const noexcept
{
  return impl_->trainingManifest;
}
void SuperpointTransformer::setTrainingManifestJson(std::string json)
{
  impl_->trainingManifest = std::move(json);
}
const std::string& SuperpointTransformer::validationMetricsJson() const noexcept
{
  return impl_->validationMetrics;
}
void SuperpointTransformer::setValidationMetricsJson(std::string json)
{
  impl_->validationMetrics = std::move(json);
}

void applyPrediction(const Partition& partition, const SuperpointPrediction& prediction,
  std::uint8_t* pointClass, float* pointConfidence)
{
  const auto& toVoxel = partition.voxels.pointToVoxel;
  const auto& parent = partition.levels.at(0).parent;
  if (prediction.classId.size() != partition.levels[0].count)
    throw Error("prediction does not belong to this partition (superpoint counts differ)");
  for (std::size_t i = 0; i < toVoxel.size(); ++i)
  {
    const std::uint32_t s = parent[toVoxel[i]];
    if (pointClass)
      pointClass[i] = prediction.classId[s];
    if (pointConfidence)
      pointConfidence[i] = prediction.confidence[s];
  }
}

std::string partitionParametersToJson(const PartitionParameters& p)
{
  return nlohmann::json{ { "voxel_size", p.voxelSize }, { "knn", p.knn },
    { "adjacency_k", p.adjacencyK }, { "lambdas", p.lambdas },
    { "spatial_weights", p.spatialWeights }, { "min_sizes", p.minSizes },
    { "max_iterations", p.maxIterations } }
    .dump();
}

} // namespace trestle
