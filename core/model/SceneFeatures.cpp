#include "core/model/SceneFeatures.h"

#include "core/partition/Partition.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace trestle
{
namespace
{

constexpr int kF = kVoxelFeatureCount;

void require(bool ok, const std::string& what)
{
  if (!ok)
    throw Error("partition is incomplete or inconsistent: " + what);
}

/// Groups the elements 0..n-1 by their group id (counting sort, stable).
void groupBy(const std::uint32_t* groupOf, std::size_t n, std::uint32_t groups,
  std::vector<std::int64_t>& offsets, std::vector<std::int64_t>* order64,
  std::vector<std::uint32_t>* order32)
{
  offsets.assign(static_cast<std::size_t>(groups) + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    ++offsets[groupOf[i] + 1];
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<std::int64_t> cursor(offsets.begin(), offsets.end() - 1);
  if (order64)
    order64->resize(n);
  if (order32)
    order32->resize(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::int64_t slot = cursor[groupOf[i]]++;
    if (order64)
      (*order64)[slot] = static_cast<std::int64_t>(i);
    if (order32)
      (*order32)[slot] = static_cast<std::uint32_t>(i);
  }
}

/// SplitMix64 finaliser.
std::uint64_t mix64(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// A counter-based hash of (seed, index): augmentation that does not depend on evaluation order.
std::uint64_t counterHash(std::uint64_t seed, std::uint64_t index)
{
  return mix64(seed ^ mix64(index));
}

/// A counter-based hash → standard normal.
float gaussianNoise(std::uint64_t seed, std::uint64_t index, int channel)
{
  const std::uint64_t a = counterHash(seed, index * 16 + static_cast<std::uint64_t>(channel));
  const std::uint64_t b = mix64(a);
  const double u1 = (static_cast<double>(a >> 11) + 0.5) / 9007199254740992.0;
  const double u2 = static_cast<double>(b >> 11) / 9007199254740992.0;
  return static_cast<float>(std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2));
}

/// Directed edges with self loops and adjacency features for one level; with maxNeighbours > 0
/// each superpoint keeps only its maxNeighbours nearest neighbours (centroid distance).
void buildEdges(const PartitionLevel& level, const LevelInputs& inputs, const Augmentation& aug,
  int maxNeighbours, LevelInputs& out)
{
  const std::size_t undirected = level.graph.edgeCount();
  const std::uint32_t n = level.count;
  std::vector<std::uint32_t> src, dst;
  src.reserve(2 * undirected + n);
  dst.reserve(2 * undirected + n);
  for (std::uint32_t s = 0; s < n; ++s)
  {
    src.push_back(s);
    dst.push_back(s);
  }
  for (std::size_t e = 0; e < undirected; ++e)
  {
    const std::uint32_t a = level.graph.source[e], b = level.graph.target[e];
    if (a == b)
      continue;
    src.push_back(a);
    dst.push_back(b);
    src.push_back(b);
    dst.push_back(a);
  }
  std::vector<std::int64_t> order;
  groupBy(src.data(), src.size(), n, out.edgeOffsets, &order, nullptr);
  if (maxNeighbours > 0)
  {
    // Per source: the self edge (first: it was pushed first and the grouping is stable), then
    // the nearest maxNeighbours others; ties broken by target id so the result is unique.
    auto distance2 = [&](std::int64_t e)
    {
      const float* ca = &inputs.centroid[3 * static_cast<std::size_t>(src[e])];
      const float* cb = &inputs.centroid[3 * static_cast<std::size_t>(dst[e])];
      const float dx = cb[0] - ca[0], dy = cb[1] - ca[1], dz = cb[2] - ca[2];
      return dx * dx + dy * dy + dz * dz;
    };
    std::vector<std::int64_t> kept, offsets(1, 0);
    kept.reserve(std::min(order.size(), static_cast<std::size_t>(n) * (maxNeighbours + 1)));
    for (std::uint32_t s = 0; s < n; ++s)
    {
      const auto begin = order.begin() + out.edgeOffsets[s];
      const auto end = order.begin() + out.edgeOffsets[s + 1];
      kept.push_back(*begin);
      if (end - begin - 1 > maxNeighbours)
        std::partial_sort(begin + 1, begin + 1 + maxNeighbours, end,
          [&](std::int64_t a, std::int64_t b)
          {
            const float da = distance2(a), db = distance2(b);
            return da < db || (da == db && dst[a] < dst[b]);
          });
      const auto last = begin + 1 + std::min<std::int64_t>(maxNeighbours, end - begin - 1);
      kept.insert(kept.end(), begin + 1, last);
      offsets.push_back(static_cast<std::int64_t>(kept.size()));
    }
    order = std::move(kept);
    out.edgeOffsets = std::move(offsets);
  }
  const std::size_t m = order.size();
  out.edgeSource.resize(m);
  out.edgeTarget.resize(m);
  out.edgeFeatures.assign(m * kEdgeInputCount, 0.0f);
  const double c = std::cos(aug.rotation), s = std::sin(aug.rotation);
  parallelForBlocks(
    m,
    [&](std::size_t begin, std::size_t end)
    {
      for (std::size_t i = begin; i < end; ++i)
      {
        const std::uint32_t a = src[order[i]], b = dst[order[i]];
        out.edgeSource[i] = a;
        out.edgeTarget[i] = b;
        float* f = &out.edgeFeatures[i * kEdgeInputCount];
        if (a == b)
        {
          f[5] = 1.0f;
          f[6] = 1.0f;
          continue;
        }
        const float* ca = &inputs.centroid[3 * a];
        const float* cb = &inputs.centroid[3 * b];
        const double dx = cb[0] - ca[0], dy = cb[1] - ca[1], dz = cb[2] - ca[2];
        const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
        const double inv = d > 1e-9 ? 1.0 / d : 0.0;
        const double my = aug.mirror ? -dy : dy;
        f[0] = static_cast<float>((c * dx - s * my) * inv);
        f[1] = static_cast<float>((s * dx + c * my) * inv);
        f[2] = static_cast<float>(dz * inv);
        f[3] = static_cast<float>(std::log1p(d * aug.scale));
        f[4] = std::clamp(inputs.logSize[b] - inputs.logSize[a], -8.0f, 8.0f) / 4.0f;
        const float* na = &level.features[static_cast<std::size_t>(a) * kF + 5];
        const float* nb = &level.features[static_cast<std::size_t>(b) * kF + 5];
        const double dot = na[0] * nb[0] + na[1] * nb[1] + na[2] * nb[2];
        const double la = std::sqrt(na[0] * na[0] + na[1] * na[1] + na[2] * na[2]);
        const double lb = std::sqrt(nb[0] * nb[0] + nb[1] * nb[1] + nb[2] * nb[2]);
        f[5] = la > 1e-9 && lb > 1e-9 ? static_cast<float>(std::abs(dot) / (la * lb)) : 0.0f;
      }
    },
    1 << 14);
}

/// Handcrafted superpoint rows: mean features, offset from the parent centroid over the parent
/// radius (rotated), log size, log radius.
void buildSuperpointRows(const PartitionLevel& level, LevelInputs& inputs,
  const std::vector<std::int64_t>* parentOf, const LevelInputs* parent,
  const std::array<double, 4>& cloudSphere, double elevationScale, const Augmentation& aug)
{
  const double c = std::cos(aug.rotation), s = std::sin(aug.rotation);
  inputs.features.assign(static_cast<std::size_t>(inputs.count) * kSuperpointInputCount, 0.0f);
  for (std::uint32_t p = 0; p < inputs.count; ++p)
  {
    float* f = &inputs.features[static_cast<std::size_t>(p) * kSuperpointInputCount];
    const float* mean = &level.features[static_cast<std::size_t>(p) * kF];
    for (int k = 0; k < 4; ++k)
      f[k] = mean[k];
    f[4] = static_cast<float>(mean[static_cast<int>(VoxelFeature::Elevation)] * aug.scale /
      elevationScale);
    double cx, cy, cz, r;
    if (parent)
    {
      const std::int64_t q = (*parentOf)[p];
      cx = parent->centroid[3 * q];
      cy = parent->centroid[3 * q + 1];
      cz = parent->centroid[3 * q + 2];
      r = parent->radius[q];
    }
    else
    {
      cx = cloudSphere[0];
      cy = cloudSphere[1];
      cz = cloudSphere[2];
      r = cloudSphere[3];
    }
    const double dx = (inputs.centroid[3 * p] - cx) / r;
    const double dy = (inputs.centroid[3 * p + 1] - cy) / r * (aug.mirror ? -1.0 : 1.0);
    const double dz = (inputs.centroid[3 * p + 2] - cz) / r;
    f[5] = static_cast<float>(c * dx - s * dy);
    f[6] = static_cast<float>(s * dx + c * dy);
    f[7] = static_cast<float>(dz);
    f[8] = inputs.logSize[p] / 8.0f;
    f[9] = static_cast<float>(std::log1p(inputs.radius[p] * aug.scale));
  }
}

} // namespace

void validatePartition(const Partition& partition)
{
  const VoxelSet& v = partition.voxels;
  require(v.count > 0, "it has no voxels (empty cloud?)");
  require(v.pointCount.size() == v.count, "voxel point counts do not match the voxel count");
  require(v.xyz.size() == 3 * static_cast<std::size_t>(v.count), "voxel positions are missing");
  require(v.features.size() == static_cast<std::size_t>(v.count) * kF,
    "voxel geometric features (linearity, planarity, ...) are missing");
  require(v.intensity.empty() || v.intensity.size() == v.count, "voxel intensities are partial");
  for (std::uint32_t p : v.pointToVoxel)
    require(p < v.count, "a point maps to a voxel that does not exist");
  require(partition.levels.size() >= 2,
    "the model needs at least two superpoint levels, the partition has " +
      std::to_string(partition.levels.size()));
  std::uint32_t below = v.count;
  for (std::size_t l = 0; l < 2; ++l)
  {
    const PartitionLevel& level = partition.levels[l];
    const std::string name = "level " + std::to_string(l + 1);
    require(level.count > 0, name + " has no superpoints");
    require(level.parent.size() == below, name + " parents do not cover the level below");
    for (std::uint32_t p : level.parent)
      require(p < level.count, name + " has a parent index out of range");
    require(level.pointCount.size() == level.count, name + " point counts are missing");
    require(level.centroid.size() == 3 * static_cast<std::size_t>(level.count),
      name + " centroids are missing");
    require(level.features.size() == static_cast<std::size_t>(level.count) * kF,
      name + " features are missing");
    const SuperpointGraph& g = level.graph;
    require(g.target.size() == g.source.size(), name + " graph is malformed");
    for (std::size_t e = 0; e < g.source.size(); ++e)
      require(g.source[e] < level.count && g.target[e] < level.count,
        name + " graph has an edge to a superpoint that does not exist");
    below = level.count;
  }
  if (!v.labelHistogram.empty())
    require(v.classCount > 0 &&
        v.labelHistogram.size() == static_cast<std::size_t>(v.count) * (v.classCount + 1),
      "voxel label histograms have the wrong size");
}

SceneFeatures assembleScene(const Partition& partition, const ClassSchema& schema,
  double elevationScale, const Augmentation& augmentation, int maxNeighbours, int featureVersion)
{
  if (featureVersion < 1 || featureVersion > kFeatureVersion)
    throw Error("unknown model feature version " + std::to_string(featureVersion));
  const int classCount = static_cast<int>(schema.size());
  validatePartition(partition);
  const VoxelSet& voxels = partition.voxels;
  const PartitionLevel& l1 = partition.levels[0];
  const PartitionLevel& l2 = partition.levels[1];
  SceneFeatures scene;
  scene.classCount = classCount;
  scene.featureVersion = featureVersion;
  scene.elevationScale = elevationScale;
  scene.augmentation = augmentation;
  scene.level1.count = l1.count;
  scene.level2.count = l2.count;
  scene.level1Parent.assign(l2.parent.begin(), l2.parent.end());
  groupBy(l1.parent.data(), voxels.count, l1.count, scene.voxelOffsets, nullptr,
    &scene.voxelOrder);
  groupBy(l2.parent.data(), l1.count, l2.count, scene.level2Offsets, &scene.level1ByParent,
    nullptr);

  // Sizes: voxels per superpoint (version 2) or raw points (version 1).
  // The partition's own counts when it has them (a partition compacted for training keeps the
  // full ones there), else the voxels present.
  std::vector<double> level1Voxels(l1.count), level2Voxels(l2.count, 0.0);
  const bool counted = l1.voxelCount.size() == l1.count;
  for (std::uint32_t p = 0; p < l1.count; ++p)
  {
    level1Voxels[p] = counted
      ? static_cast<double>(l1.voxelCount[p])
      : static_cast<double>(scene.voxelOffsets[p + 1] - scene.voxelOffsets[p]);
    level2Voxels[l2.parent[p]] += level1Voxels[p];
  }
  for (LevelInputs* level : { &scene.level1, &scene.level2 })
  {
    const bool first = level == &scene.level1;
    const PartitionLevel& source = first ? l1 : l2;
    const std::vector<double>& voxelCount = first ? level1Voxels : level2Voxels;
    level->centroid = source.centroid;
    level->logSize.resize(level->count);
    for (std::uint32_t p = 0; p < level->count; ++p)
      level->logSize[p] = static_cast<float>(std::log1p(featureVersion >= 2
          ? voxelCount[p]
          : static_cast<double>(source.pointCount[p])));
    level->radius.assign(level->count, static_cast<float>(0.5 * voxels.voxelSize));
  }
  // Radii: farthest voxel from the centroid, at every level (one pass over the voxels).
  std::array<double, 4> cloudSphere = cloudSphereCentre(partition);
  for (std::uint32_t v = 0; v < voxels.count; ++v)
  {
    const float* x = &voxels.xyz[3 * static_cast<std::size_t>(v)];
    const std::uint32_t p = l1.parent[v];
    const std::uint32_t q = l2.parent[p];
    auto dist = [x](const float* c)
    {
      const float dx = x[0] - c[0], dy = x[1] - c[1], dz = x[2] - c[2];
      return std::sqrt(dx * dx + dy * dy + dz * dz);
    };
    scene.level1.radius[p] = std::max(scene.level1.radius[p], dist(&l1.centroid[3 * p]));
    scene.level2.radius[q] = std::max(scene.level2.radius[q], dist(&l2.centroid[3 * q]));
    const double dx = x[0] - cloudSphere[0], dy = x[1] - cloudSphere[1],
                 dz = x[2] - cloudSphere[2];
    cloudSphere[3] = std::max(cloudSphere[3], std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  if (augmentation.cloudSphere[3] > 0)
    cloudSphere = augmentation.cloudSphere;

  buildSuperpointRows(l2, scene.level2, nullptr, nullptr, cloudSphere, elevationScale,
    augmentation);
  if (featureVersion >= 2)
    for (std::uint32_t q = 0; q < scene.level2.count; ++q)
      std::fill_n(&scene.level2.features[static_cast<std::size_t>(q) * kSuperpointInputCount + 5],
        3, 0.0f);
  buildSuperpointRows(l1, scene.level1, &scene.level1Parent, &scene.level2, cloudSphere,
    elevationScale, augmentation);
  buildEdges(l1, scene.level1, augmentation, maxNeighbours, scene.level1);
  buildEdges(l2, scene.level2, augmentation, maxNeighbours, scene.level2);

  if (!voxels.labelHistogram.empty())
  {
    const std::size_t stride = static_cast<std::size_t>(voxels.classCount) + 1;
    // Schema index -> histogram bin (the class id), or -1 when the partition has no such bin.
    std::vector<int> bin(static_cast<std::size_t>(classCount), -1);
    for (int k = 0; k < classCount; ++k)
      if (schema.classes()[k].id < voxels.classCount)
        bin[k] = schema.classes()[k].id;
    scene.level1.labelHistogram.assign(static_cast<std::size_t>(l1.count) * classCount, 0.0f);
    scene.level2.labelHistogram.assign(static_cast<std::size_t>(l2.count) * classCount, 0.0f);
    for (std::uint32_t v = 0; v < voxels.count; ++v)
    {
      const std::uint32_t p = l1.parent[v];
      const std::uint32_t q = l2.parent[p];
      for (int k = 0; k < classCount; ++k)
      {
        if (bin[k] < 0)
          continue;
        const float n = static_cast<float>(voxels.labelHistogram[v * stride + bin[k]]);
        scene.level1.labelHistogram[static_cast<std::size_t>(p) * classCount + k] += n;
        scene.level2.labelHistogram[static_cast<std::size_t>(q) * classCount + k] += n;
      }
    }
  }
  return scene;
}

std::vector<std::uint32_t> spreadVoxelSample(const SceneFeatures& scene, int cap)
{
  if (cap <= 0)
    return scene.voxelOrder;
  std::vector<std::uint32_t> out;
  out.reserve(std::min(scene.voxelOrder.size(),
    static_cast<std::size_t>(scene.level1.count) * static_cast<std::size_t>(cap)));
  const auto k = static_cast<std::int64_t>(cap);
  for (std::uint32_t s = 0; s < scene.level1.count; ++s)
  {
    const std::int64_t begin = scene.voxelOffsets[s];
    const std::int64_t n = scene.voxelOffsets[s + 1] - begin;
    if (n <= k)
      out.insert(out.end(), scene.voxelOrder.begin() + begin, scene.voxelOrder.begin() + begin + n);
    else
      for (std::int64_t i = 0; i < k; ++i) // the middle of each of k equal runs
        out.push_back(scene.voxelOrder[static_cast<std::size_t>(begin + (2 * i + 1) * n / (2 * k))]);
  }
  return out;
}

void assembleVoxelInputs(const Partition& partition, const SceneFeatures& scene,
  const std::uint32_t* voxelIds, std::size_t n, float* out)
{
  const VoxelSet& voxels = partition.voxels;
  const PartitionLevel& l1 = partition.levels[0];
  const Augmentation& aug = scene.augmentation;
  const double c = std::cos(aug.rotation), s = std::sin(aug.rotation);
  const bool hasIntensity = !voxels.intensity.empty();
  const float elevationFactor = static_cast<float>(aug.scale / scene.elevationScale);
  // The random intensity map: knots at 0, 0.25, ..., 1 with values drawn from the seed.
  std::array<float, 5> knots{};
  for (int k = 0; k < 5; ++k)
    knots[k] = static_cast<float>((counterHash(aug.remapIntensity, k) >> 11) / 9007199254740992.0);
  auto remap = [&knots](float value)
  {
    const float t = std::clamp(value, 0.0f, 1.0f) * 4.0f;
    const int k = std::min(3, static_cast<int>(t));
    return knots[k] + (knots[k + 1] - knots[k]) * (t - static_cast<float>(k));
  };
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::uint32_t v = voxelIds[i];
    const std::uint32_t p = l1.parent[v];
    const float* f = &voxels.features[static_cast<std::size_t>(v) * kF];
    const float* x = &voxels.xyz[3 * static_cast<std::size_t>(v)];
    const float* centre = &scene.level1.centroid[3 * static_cast<std::size_t>(p)];
    const float inv = 1.0f / scene.level1.radius[p];
    const float dx = (x[0] - centre[0]) * inv;
    const float dy = (x[1] - centre[1]) * inv * (aug.mirror ? -1.0f : 1.0f);
    float* row = out + i * kVoxelInputCount;
    row[0] = 0.0f;
    if (hasIntensity && !aug.dropIntensity)
    {
      const std::uint32_t source = aug.shuffleIntensity
        ? static_cast<std::uint32_t>(counterHash(aug.seed ^ 0x5bd1e995ull, v) % voxels.count)
        : v;
      row[0] = aug.remapIntensity ? remap(voxels.intensity[source]) : voxels.intensity[source];
    }
    row[1] = f[0];
    row[2] = f[1];
    row[3] = f[2];
    row[4] = f[3];
    row[5] = f[static_cast<int>(VoxelFeature::Elevation)] * elevationFactor;
    row[6] = static_cast<float>(c * dx - s * dy);
    row[7] = static_cast<float>(s * dx + c * dy);
    row[8] = (x[2] - centre[2]) * inv;
    row[9] = scene.level1.logSize[p] / 8.0f;
    if (aug.jitter > 0)
      for (int k = 0; k < kVoxelInputCount - 1; ++k)
        row[k] += static_cast<float>(aug.jitter) * gaussianNoise(aug.seed, v, k);
  }
}

std::array<double, 4> cloudSphereCentre(const Partition& partition)
{
  const PartitionLevel& l2 = partition.levels.at(1);
  double weight = 0, cx = 0, cy = 0, cz = 0;
  for (std::uint32_t q = 0; q < l2.count; ++q)
  {
    const double w = l2.pointCount[q];
    weight += w;
    cx += w * l2.centroid[3 * q];
    cy += w * l2.centroid[3 * q + 1];
    cz += w * l2.centroid[3 * q + 2];
  }
  weight = std::max(weight, 1.0);
  return { cx / weight, cy / weight, cz / weight, 0.5 * partition.voxels.voxelSize };
}

} // namespace trestle
