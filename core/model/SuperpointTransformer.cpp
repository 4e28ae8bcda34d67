#include "core/model/SuperpointTransformer.h"

#include "core/model/detail/ModelImpl.h"
#include "core/model/detail/SegmentOps.h"
#include "core/partition/Partition.h"
#include "core/partition/PartitionParametersJson.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <nlohmann/json.hpp>
#include <torch/csrc/autograd/profiler_legacy.h>

#include <malloc.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <atomic>
#include <chrono>
#include <cstdio>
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

namespace
{

/// In place: LayerNorm (torch's definition: biased variance, eps inside the root) then ReLU,
/// row by row, in parallel.
void layerNormRelu(float* rows, std::int64_t n, std::int64_t width, const float* gamma,
  const float* beta, double eps)
{
  at::parallel_for(0, n, 1024,
    [&](std::int64_t begin, std::int64_t end)
    {
      for (std::int64_t r = begin; r < end; ++r)
      {
        float* x = rows + r * width;
        // Float sums in plain loops so the compiler vectorises them (width is 32 or 64).
        float mean = 0;
        for (std::int64_t c = 0; c < width; ++c)
          mean += x[c];
        mean /= static_cast<float>(width);
        float square = 0;
        for (std::int64_t c = 0; c < width; ++c)
          square += (x[c] - mean) * (x[c] - mean);
        const float inv = 1.0f / std::sqrt(square / static_cast<float>(width) + static_cast<float>(eps));
        for (std::int64_t c = 0; c < width; ++c)
          x[c] = std::max(0.0f, (x[c] - mean) * inv * gamma[c] + beta[c]);
      }
    });
}

} // namespace

torch::Tensor pooledPointFeatures(SptNetworkImpl& network, const Partition& partition,
  const SceneFeatures& scene, const std::uint32_t* voxelIds, std::size_t voxelCount,
  torch::Device device, Progress* progress)
{
  torch::InferenceMode inference;
  const Mlp& mlp = network.pointMlp();
  if (device.type() != torch::kCPU)
  {
    // Accelerators: plain module calls per chunk, max-pooled on the host.
    constexpr std::size_t kChunk = 1 << 18;
    std::vector<std::uint32_t> ids;
    std::vector<float> inputs;
    torch::Tensor pooled;
    for (std::size_t begin = 0; begin < voxelCount; begin += kChunk)
    {
      const std::size_t n = std::min(kChunk, voxelCount - begin);
      inputs.resize(n * kVoxelInputCount);
      assembleVoxelInputs(partition, scene, voxelIds + begin, n, inputs.data());
      const torch::Tensor rows = torch::from_blob(inputs.data(),
        { static_cast<std::int64_t>(n), kVoxelInputCount }, torch::kFloat32).to(device);
      const torch::Tensor f = network.pointStage(rows);
      const torch::Tensor segment = torch::from_blob(
        const_cast<std::uint32_t*>(partition.levels[0].parent.data()),
        { static_cast<std::int64_t>(partition.levels[0].parent.size()) }, torch::kInt32)
        .to(torch::kInt64).index_select(0, torch::from_blob(
          const_cast<std::uint32_t*>(voxelIds + begin),
          { static_cast<std::int64_t>(n) }, torch::kInt32).to(torch::kInt64)).to(device);
      if (!pooled.defined())
        pooled = torch::zeros({ static_cast<std::int64_t>(scene.level1.count), f.size(1) },
          f.options());
      pooled = pooled.scatter_reduce(0, segment.unsqueeze(1).expand_as(f), f, "amax");
    }
    return pooled;
  }

  // CPU: the point MLP by hand on buffers reused for every chunk (fresh multi-MB temporaries
  // per chunk cost more in page faults than the arithmetic, ARCHITECTURE.md); GEMMs through
  // addmm_out, LayerNorm + ReLU and the max-pool fused in parallel loops — on LibTorch's own
  // pool (OpenMP), not TBB: mixing the two makes OpenMP's idle workers spin against TBB's.
  constexpr std::int64_t kChunk = 4096; // 4096 x 64 floats = 1 MB: stays in L2
  const std::size_t voxels = voxelCount;
  const std::uint32_t* parent = partition.levels[0].parent.data();
  const auto& linears = mlp->linears();
  const auto& norms = mlp->norms();
  std::vector<torch::Tensor> weightsT, biases, gammas, betas;
  std::vector<std::int64_t> widths{ kVoxelInputCount };
  for (std::size_t l = 0; l < linears.size(); ++l)
  {
    weightsT.push_back(linears[l]->weight.t().contiguous());
    biases.push_back(linears[l]->bias.contiguous());
    gammas.push_back(norms[l]->weight.contiguous());
    betas.push_back(norms[l]->bias.contiguous());
    widths.push_back(linears[l]->weight.size(0));
  }
  std::vector<torch::Tensor> buffers;
  for (std::int64_t w : widths)
    buffers.push_back(torch::empty({ kChunk, w }, torch::kFloat32));
  const std::int64_t width = widths.back();
  torch::Tensor pooled = torch::zeros({ static_cast<std::int64_t>(scene.level1.count), width });
  float* pooledData = pooled.data_ptr<float>();
  for (std::size_t begin = 0; begin < voxels; begin += kChunk)
  {
    const std::int64_t n = static_cast<std::int64_t>(std::min<std::size_t>(kChunk, voxels - begin));
    const std::uint32_t* ids = voxelIds + begin;
    float* in = buffers[0].data_ptr<float>();
    at::parallel_for(0, n, 2048,
      [&](std::int64_t b, std::int64_t e)
      {
        assembleVoxelInputs(partition, scene, ids + b, static_cast<std::size_t>(e - b),
          in + b * kVoxelInputCount);
      });
    for (std::size_t l = 0; l < linears.size(); ++l)
    {
      torch::Tensor x = buffers[l].narrow(0, 0, n);
      torch::Tensor y = buffers[l + 1].narrow(0, 0, n);
      at::addmm_out(y, biases[l], x, weightsT[l]);
      layerNormRelu(y.data_ptr<float>(), n, widths[l + 1], gammas[l].data_ptr<float>(),
        betas[l].data_ptr<float>(), norms[l]->options.eps());
    }
    // Max-pool by channel blocks: threads never write the same superpoint channel. The MLP ends
    // in a ReLU, so 0 is the identity and the value of a superpoint without voxels.
    const float* f = buffers.back().data_ptr<float>();
    at::parallel_for(0, width, std::max<std::int64_t>(8, width / 2),
      [&](std::int64_t c0, std::int64_t c1)
      {
        for (std::int64_t i = 0; i < n; ++i)
        {
          float* target = pooledData + static_cast<std::int64_t>(parent[ids[i]]) * width;
          const float* row = f + i * width;
          for (std::int64_t c = c0; c < c1; ++c)
            target[c] = std::max(target[c], row[c]);
        }
      });
    reportProgress(progress, 0.9 * static_cast<double>(begin + n) / static_cast<double>(voxels));
  }
  return pooled;
}

} // namespace model

void retainFreedMemory()
{
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
}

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

void SuperpointTransformer::setTemperature(double temperature)
{
  if (!(temperature >= 0.01 && temperature <= 100.0))
    throw Error("a softmax temperature must lie in [0.01, 100]");
  impl_->config.temperature = temperature;
}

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
  // TRESTLE_MODEL_TRACE=1 prints the wall time of each stage to stderr.
  static const bool trace = std::getenv("TRESTLE_MODEL_TRACE") != nullptr;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage)
  {
    if (!trace)
      return;
    const auto now = std::chrono::steady_clock::now();
    std::fprintf(stderr, "predict: %-14s %.3f s\n", stage,
      std::chrono::duration<double>(now - clock).count());
    clock = now;
  };
  const SceneFeatures scene = assembleScene(partition, impl_->schema,
    impl_->config.elevationScale, {}, impl_->config.maxNeighbours, impl_->config.featureVersion);
  lap("assembly");
  model::SptNetworkImpl& network = *impl_->network;
  network.eval();
  const std::vector<std::uint32_t> sampled =
    spreadVoxelSample(scene, impl_->config.voxelsPerSuperpoint);
  const torch::Tensor pooled = model::pooledPointFeatures(network, partition, scene,
    sampled.data(), sampled.size(), impl_->device, progress);
  lap("point stage");
  torch::InferenceMode inference;
  const model::SceneTensors tensors = model::toTensors(scene, impl_->device);
  std::unique_ptr<torch::autograd::profiler::RecordProfile> profile;
  if (const char* file = std::getenv("TRESTLE_MODEL_PROFILE"))
    profile = std::make_unique<torch::autograd::profiler::RecordProfile>(file);
  const torch::Tensor probabilities =
    torch::softmax(network.forward(pooled, tensors).level1Logits / impl_->config.temperature, 1)
      .to(torch::kCPU)
      .contiguous();
  profile.reset();
  lap("transformer");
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
  return writePartitionParametersJson(p);
}

PartitionParameters partitionParametersFromJson(const std::string& text)
{
  try
  {
    return readPartitionParametersJson(text);
  }
  catch (const Error& e)
  {
    throw Error(std::string("the model's partition parameters cannot be used: ") + e.what());
  }
}

} // namespace trestle
