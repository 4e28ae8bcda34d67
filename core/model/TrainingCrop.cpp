#include "core/model/TrainingCrop.h"

#include "core/model/SceneFeatures.h"

#include "core/partition/Partition.h"

#include <algorithm>
#include <cmath>

namespace trestle
{
namespace
{

constexpr std::uint32_t kDropped = 0xffffffffu;

/// Copies `width` values per kept element, in the order of the new ids.
template <class T>
std::vector<T> gather(const std::vector<T>& values, const std::vector<std::uint32_t>& kept,
  std::size_t width)
{
  std::vector<T> out;
  if (values.empty())
    return out;
  out.resize(kept.size() * width);
  for (std::size_t i = 0; i < kept.size(); ++i)
    std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(kept[i] * width), width,
      out.begin() + static_cast<std::ptrdiff_t>(i * width));
  return out;
}

/// The level restricted to `kept` (old ids, ascending; newId maps old -> new), with parents
/// from the level below mapped through `belowKept` / `newParentOf`.
PartitionLevel cropLevel(const PartitionLevel& level, const std::vector<std::uint32_t>& kept,
  const std::vector<std::uint32_t>& newId, const std::vector<std::uint32_t>& belowKept)
{
  PartitionLevel out;
  out.lambda = level.lambda;
  out.count = static_cast<std::uint32_t>(kept.size());
  out.parent.resize(belowKept.size());
  for (std::size_t i = 0; i < belowKept.size(); ++i)
    out.parent[i] = newId[level.parent[belowKept[i]]];
  out.pointCount = gather(level.pointCount, kept, 1);
  out.centroid = gather(level.centroid, kept, 3);
  out.features = gather(level.features, kept, kVoxelFeatureCount);
  out.voxelCount = gather(level.voxelCount, kept, 1);
  const SuperpointGraph& g = level.graph;
  const bool hasFeatures = g.edgeFeatures.size() == g.source.size() * kEdgeFeatureCount;
  for (std::size_t e = 0; e < g.source.size(); ++e)
  {
    const std::uint32_t a = newId[g.source[e]], b = newId[g.target[e]];
    if (a == kDropped || b == kDropped)
      continue;
    out.graph.source.push_back(a);
    out.graph.target.push_back(b);
    if (hasFeatures)
      out.graph.edgeFeatures.insert(out.graph.edgeFeatures.end(),
        g.edgeFeatures.begin() + static_cast<std::ptrdiff_t>(e * kEdgeFeatureCount),
        g.edgeFeatures.begin() + static_cast<std::ptrdiff_t>((e + 1) * kEdgeFeatureCount));
  }
  return out;
}

} // namespace

std::array<double, 4> cloudSphereOf(const Partition& partition)
{
  // The same definition as SceneFeatures: point-weighted centroid of level 2, farthest voxel.
  std::array<double, 4> sphere = cloudSphereCentre(partition);
  const std::vector<float>& xyz = partition.voxels.xyz;
  for (std::size_t v = 0; v < partition.voxels.count; ++v)
  {
    const double dx = xyz[3 * v] - sphere[0], dy = xyz[3 * v + 1] - sphere[1],
                 dz = xyz[3 * v + 2] - sphere[2];
    sphere[3] = std::max(sphere[3], std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return sphere;
}

Partition cropPartition(const Partition& partition, double x, double y, double radius)
{
  const VoxelSet& voxels = partition.voxels;
  const PartitionLevel& l1 = partition.levels.at(0);
  const PartitionLevel& l2 = partition.levels.at(1);
  std::vector<std::uint32_t> id2(l2.count, kDropped), kept2;
  for (std::uint32_t q = 0; q < l2.count; ++q)
  {
    const double dx = l2.centroid[3 * q] - x, dy = l2.centroid[3 * q + 1] - y;
    if (dx * dx + dy * dy <= radius * radius)
    {
      id2[q] = static_cast<std::uint32_t>(kept2.size());
      kept2.push_back(q);
    }
  }
  std::vector<std::uint32_t> id1(l1.count, kDropped), kept1;
  for (std::uint32_t p = 0; p < l1.count; ++p)
    if (id2[l2.parent[p]] != kDropped)
    {
      id1[p] = static_cast<std::uint32_t>(kept1.size());
      kept1.push_back(p);
    }
  std::vector<std::uint32_t> keptVoxels;
  for (std::uint32_t v = 0; v < voxels.count; ++v)
    if (id1[l1.parent[v]] != kDropped)
      keptVoxels.push_back(v);

  Partition out;
  out.parameters = partition.parameters;
  out.cloudChecksum = partition.cloudChecksum;
  VoxelSet& cv = out.voxels;
  cv.voxelSize = voxels.voxelSize;
  cv.classCount = voxels.classCount;
  cv.count = static_cast<std::uint32_t>(keptVoxels.size());
  cv.pointCount = gather(voxels.pointCount, keptVoxels, 1);
  cv.xyz = gather(voxels.xyz, keptVoxels, 3);
  cv.intensity = gather(voxels.intensity, keptVoxels, 1);
  cv.features = gather(voxels.features, keptVoxels, kVoxelFeatureCount);
  cv.labelHistogram =
    gather(voxels.labelHistogram, keptVoxels, static_cast<std::size_t>(voxels.classCount) + 1);
  out.levels.push_back(cropLevel(l1, kept1, id1, keptVoxels));
  out.levels.push_back(cropLevel(l2, kept2, id2, kept1));
  return out;
}

void compactForTraining(Partition& partition, int maxVoxels)
{
  VoxelSet& voxels = partition.voxels;
  voxels.pointToVoxel.clear();
  voxels.pointToVoxel.shrink_to_fit();
  if (partition.levels.size() > 2)
    partition.levels.resize(2);
  if (partition.levels.size() < 2 || maxVoxels < 1)
    return;
  PartitionLevel& l1 = partition.levels[0];
  PartitionLevel& l2 = partition.levels[1];
  // True sizes before any voxel goes (SceneFeatures reads them).
  if (l1.voxelCount.size() != l1.count)
  {
    l1.voxelCount.assign(l1.count, 0);
    for (std::uint32_t v = 0; v < voxels.count; ++v)
      ++l1.voxelCount[l1.parent[v]];
  }
  if (l2.voxelCount.size() != l2.count)
  {
    l2.voxelCount.assign(l2.count, 0);
    for (std::uint32_t p = 0; p < l1.count; ++p)
      l2.voxelCount[l2.parent[p]] += l1.voxelCount[p];
  }
  // Voxels grouped by superpoint (counting sort keeps voxel order within a superpoint).
  std::vector<std::uint32_t> offsets(static_cast<std::size_t>(l1.count) + 1, 0), order(voxels.count);
  for (std::uint32_t v = 0; v < voxels.count; ++v)
    ++offsets[l1.parent[v] + 1];
  for (std::uint32_t s = 0; s < l1.count; ++s)
    offsets[s + 1] += offsets[s];
  {
    std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end() - 1);
    for (std::uint32_t v = 0; v < voxels.count; ++v)
      order[cursor[l1.parent[v]]++] = v;
  }
  const std::size_t bins = voxels.labelHistogram.empty() ? 0 : static_cast<std::size_t>(voxels.classCount) + 1;
  std::vector<std::uint8_t> keep(voxels.count, 1);
  const auto k = static_cast<std::uint32_t>(maxVoxels);
  for (std::uint32_t s = 0; s < l1.count; ++s)
  {
    const std::uint32_t begin = offsets[s], n = offsets[s + 1] - begin;
    if (n <= k)
      continue;
    const float* c = &l1.centroid[3 * static_cast<std::size_t>(s)];
    std::uint32_t far = 0;
    float farthest = -1;
    for (std::uint32_t i = 0; i < n; ++i)
    {
      const float* x = &voxels.xyz[3 * static_cast<std::size_t>(order[begin + i])];
      const float d = (x[0] - c[0]) * (x[0] - c[0]) + (x[1] - c[1]) * (x[1] - c[1]) +
        (x[2] - c[2]) * (x[2] - c[2]);
      if (d > farthest)
      {
        farthest = d;
        far = i;
      }
    }
    for (std::uint32_t i = 0; i < n; ++i)
      keep[order[begin + i]] = 0;
    keep[order[begin + far]] = 1;
    for (std::uint32_t j = 0; j + 1 < k; ++j) // the middle of each of k - 1 equal runs
      keep[order[begin + (2 * j + 1) * n / (2 * (k - 1))]] = 1;
    // Everything dropped goes to the farthest voxel.
    const std::uint32_t sink = order[begin + far];
    for (std::uint32_t i = 0; i < n; ++i)
    {
      const std::uint32_t v = order[begin + i];
      if (keep[v])
        continue;
      voxels.pointCount[sink] += voxels.pointCount[v];
      for (std::size_t b = 0; b < bins; ++b)
        voxels.labelHistogram[sink * bins + b] += voxels.labelHistogram[v * bins + b];
    }
  }
  std::vector<std::uint32_t> kept;
  for (std::uint32_t v = 0; v < voxels.count; ++v)
    if (keep[v])
      kept.push_back(v);
  voxels.pointCount = gather(voxels.pointCount, kept, 1);
  voxels.xyz = gather(voxels.xyz, kept, 3);
  voxels.intensity = gather(voxels.intensity, kept, 1);
  voxels.features = gather(voxels.features, kept, kVoxelFeatureCount);
  voxels.labelHistogram = gather(voxels.labelHistogram, kept, bins);
  l1.parent = gather(l1.parent, kept, 1);
  voxels.count = static_cast<std::uint32_t>(kept.size());
}

} // namespace trestle
