#include "SyntheticPartition.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <tuple>

namespace trestle::test
{
namespace
{

struct Voxel
{
  float x, y, z;
  int label;
  std::array<float, kVoxelFeatureCount> features;
};

using Cell = std::tuple<int, int, int, int>; // x, y, z, label (label -1 = any)

void addBox(std::vector<Voxel>& out, double x0, double x1, double y0, double y1, double z0,
  double z1, double step, int label, const std::array<float, 5>& f, std::mt19937_64& rng)
{
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (double x = x0; x < x1; x += step)
    for (double y = y0; y < y1; y += step)
      for (double z = z0; z < z1; z += step)
      {
        Voxel v{ static_cast<float>(x), static_cast<float>(y), static_cast<float>(z), label, {} };
        for (int k = 0; k < 4; ++k)
          v.features[k] = std::clamp(f[k] + noise(rng), 0.0f, 1.0f);
        v.features[4] = static_cast<float>(z); // elevation above flat ground at z = 0
        v.features[5] = 0;
        v.features[6] = f[4] > 0.5f ? 1.0f : 0.0f;
        v.features[7] = f[4] > 0.5f ? 0.0f : 1.0f;
        out.push_back(v);
      }
}

/// Groups elements by key; returns the group of each element and the number of groups.
template <class Key>
std::uint32_t groupKeys(const std::vector<Key>& keys, std::vector<std::uint32_t>& groupOf)
{
  std::map<Key, std::uint32_t> ids;
  groupOf.resize(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    auto [it, inserted] = ids.emplace(keys[i], static_cast<std::uint32_t>(ids.size()));
    groupOf[i] = it->second;
  }
  return static_cast<std::uint32_t>(ids.size());
}

/// Level summary: centroid, counts, mean features of its members (voxels weighted by points).
void summarise(PartitionLevel& level, const std::vector<std::uint32_t>& voxelToSp,
  const VoxelSet& voxels)
{
  level.pointCount.assign(level.count, 0);
  level.centroid.assign(3 * level.count, 0.0f);
  level.features.assign(static_cast<std::size_t>(level.count) * kVoxelFeatureCount, 0.0f);
  for (std::uint32_t v = 0; v < voxels.count; ++v)
  {
    const std::uint32_t s = voxelToSp[v];
    const float w = static_cast<float>(voxels.pointCount[v]);
    level.pointCount[s] += voxels.pointCount[v];
    for (int k = 0; k < 3; ++k)
      level.centroid[3 * s + k] += w * voxels.xyz[3 * v + k];
    for (int k = 0; k < kVoxelFeatureCount; ++k)
      level.features[s * kVoxelFeatureCount + k] += w * voxels.features[v * kVoxelFeatureCount + k];
  }
  for (std::uint32_t s = 0; s < level.count; ++s)
  {
    const float inv = 1.0f / static_cast<float>(level.pointCount[s]);
    for (int k = 0; k < 3; ++k)
      level.centroid[3 * s + k] *= inv;
    for (int k = 0; k < kVoxelFeatureCount; ++k)
      level.features[s * kVoxelFeatureCount + k] *= inv;
  }
}

/// Superpoints are adjacent when some of their voxels are within `reach`.
void connect(PartitionLevel& level, const std::vector<std::uint32_t>& voxelToSp,
  const VoxelSet& voxels, double reach)
{
  std::map<std::tuple<int, int, int>, std::vector<std::uint32_t>> grid;
  auto key = [&](std::uint32_t v)
  {
    return std::make_tuple(static_cast<int>(std::floor(voxels.xyz[3 * v] / reach)),
      static_cast<int>(std::floor(voxels.xyz[3 * v + 1] / reach)),
      static_cast<int>(std::floor(voxels.xyz[3 * v + 2] / reach)));
  };
  for (std::uint32_t v = 0; v < voxels.count; ++v)
    grid[key(v)].push_back(v);
  std::map<std::pair<std::uint32_t, std::uint32_t>, bool> edges;
  for (const auto& [cell, members] : grid)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
          auto other = grid.find({ std::get<0>(cell) + dx, std::get<1>(cell) + dy,
            std::get<2>(cell) + dz });
          if (other == grid.end())
            continue;
          for (std::uint32_t a : members)
            for (std::uint32_t b : other->second)
            {
              const std::uint32_t sa = voxelToSp[a], sb = voxelToSp[b];
              if (sa < sb)
                edges[{ sa, sb }] = true;
            }
        }
  for (const auto& [e, unused] : edges)
  {
    level.graph.source.push_back(e.first);
    level.graph.target.push_back(e.second);
  }
  level.graph.edgeFeatures.assign(level.graph.source.size() * kEdgeFeatureCount, 0.0f);
}

} // namespace

SyntheticScene makeToyBridge(std::uint64_t seed, double voxel)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const double deck = 5.0 + u(rng);
  const double pier = 6.0 + u(rng);
  std::vector<Voxel> vox;
  // linearity, planarity, scattering, verticality, horizontal(>0.5) / vertical normal
  addBox(vox, -4, 20, -6, 6, 0, voxel, voxel, 0, { 0.1f, 0.8f, 0.1f, 0.05f, 1.0f }, rng);
  addBox(vox, -4, -2, -6, 6, voxel, 2.5, voxel, 0, { 0.3f, 0.2f, 0.6f, 0.4f, 0.0f }, rng); // tree
  addBox(vox, pier, pier + 1, -3, 3, voxel, deck - voxel, voxel, 1,
    { 0.2f, 0.7f, 0.1f, 0.9f, 0.0f }, rng);
  addBox(vox, 0, 16, -3, 3, deck - voxel, deck, voxel, 2, { 0.1f, 0.85f, 0.05f, 0.05f, 1.0f }, rng);
  addBox(vox, 0, 16, -3, -3 + voxel, deck, deck + 1, voxel, 3, { 0.6f, 0.3f, 0.1f, 0.8f, 0.0f }, rng);
  addBox(vox, 0, 16, 3 - voxel, 3, deck, deck + 1, voxel, 3, { 0.6f, 0.3f, 0.1f, 0.8f, 0.0f }, rng);

  SyntheticScene scene;
  Partition& p = scene.partition;
  VoxelSet& v = p.voxels;
  v.voxelSize = voxel;
  v.count = static_cast<std::uint32_t>(vox.size());
  v.classCount = 4;
  for (std::uint32_t i = 0; i < v.count; ++i)
  {
    const std::uint32_t points = 1 + static_cast<std::uint32_t>(rng() % 3);
    v.pointCount.push_back(points);
    for (std::uint32_t k = 0; k < points; ++k)
    {
      v.pointToVoxel.push_back(i);
      scene.pointLabels.push_back(static_cast<std::uint8_t>(vox[i].label));
    }
    v.xyz.insert(v.xyz.end(), { vox[i].x, vox[i].y, vox[i].z });
    v.intensity.push_back(0.3f + 0.1f * static_cast<float>(vox[i].label));
    v.features.insert(v.features.end(), vox[i].features.begin(), vox[i].features.end());
    for (int c = 0; c < 5; ++c)
      v.labelHistogram.push_back(c == vox[i].label ? points : 0);
  }
  p.cloudPointCount = v.pointToVoxel.size();

  // Level 1: pure cells of 2 m; level 2: mixed cells of 6 m.
  std::vector<Cell> keys1;
  for (const Voxel& x : vox)
    keys1.emplace_back(static_cast<int>(std::floor(x.x / 2)), static_cast<int>(std::floor(x.y / 2)),
      static_cast<int>(std::floor(x.z / 2)), x.label);
  std::vector<std::uint32_t> voxelToL1;
  p.levels.resize(2);
  PartitionLevel& l1 = p.levels[0];
  l1.lambda = 0.1;
  l1.count = groupKeys(keys1, voxelToL1);
  l1.parent = voxelToL1;
  summarise(l1, voxelToL1, v);
  connect(l1, voxelToL1, v, 1.01 * voxel);

  std::vector<Cell> keys2(l1.count);
  for (std::uint32_t s = 0; s < l1.count; ++s)
    keys2[s] = Cell(static_cast<int>(std::floor(l1.centroid[3 * s] / 6)),
      static_cast<int>(std::floor(l1.centroid[3 * s + 1] / 6)),
      static_cast<int>(std::floor(l1.centroid[3 * s + 2] / 6)), -1);
  PartitionLevel& l2 = p.levels[1];
  l2.lambda = 0.2;
  l2.count = groupKeys(keys2, l2.parent);
  std::vector<std::uint32_t> voxelToL2(v.count);
  for (std::uint32_t i = 0; i < v.count; ++i)
    voxelToL2[i] = l2.parent[voxelToL1[i]];
  summarise(l2, voxelToL2, v);
  connect(l2, voxelToL2, v, 1.01 * voxel);
  return scene;
}

} // namespace trestle::test
