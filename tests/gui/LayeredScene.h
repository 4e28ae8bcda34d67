#pragma once
// A small scene for the brush and view tests: two 10 x 10 m layers of points on a 0.1 m grid, a
// "deck" (class 2) at z = 1 above a "ground" (class 0) at z = 0, and a partition in which every
// point is its own voxel, level 1 = 1 m tiles per layer (deck tiles 0..99, ground 100..199),
// level 2 = 2 x 2 tiles.

#include "core/cloud/PointCloud.h"
#include "core/labels/LabelHistory.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"

#include <memory>

namespace trestle::testing
{

constexpr int kSide = 100;                    // points per side and layer
constexpr std::size_t kLayer = kSide * kSide; // points per layer
constexpr std::uint8_t kDeckClass = 2, kGroundClass = 0;
constexpr std::uint32_t kTileCentre = 55 * kSide + 55; // deck point (5.55, 5.55), tile (5, 5)

struct LayeredScene
{
  std::shared_ptr<PointCloud> cloud = std::make_shared<PointCloud>();
  Partition partition;
  std::unique_ptr<SuperpointIndex> index;
  std::unique_ptr<LabelHistory> history;
};

inline std::unique_ptr<LayeredScene> makeLayeredScene()
{
  auto s = std::make_unique<LayeredScene>();
  PointCloud& c = *s->cloud;
  c.resize(2 * kLayer);
  c.ensureLabels();
  Partition& p = s->partition;
  p.cloudPointCount = c.size();
  p.voxels.count = static_cast<std::uint32_t>(c.size());
  p.voxels.pointToVoxel.resize(c.size());
  PartitionLevel l1, l2;
  l1.count = 2 * 100;
  l2.count = 2 * 25;
  l1.parent.resize(c.size());
  for (std::size_t i = 0; i < c.size(); ++i)
  {
    const std::uint32_t layer = i < kLayer ? 1 : 0; // the first half is the deck
    const std::uint32_t ix = (i % kLayer) / kSide, iy = i % kSide;
    c.xyz()[3 * i] = 0.1f * ix + 0.05f;
    c.xyz()[3 * i + 1] = 0.1f * iy + 0.05f;
    c.xyz()[3 * i + 2] = layer ? 1.0f : 0.0f;
    c.labels()[i] = layer ? kDeckClass : kGroundClass;
    p.voxels.pointToVoxel[i] = static_cast<std::uint32_t>(i);
    l1.parent[i] = (1 - layer) * 100 + (ix / 10) * 10 + iy / 10;
  }
  l2.parent.resize(l1.count);
  for (std::uint32_t t = 0; t < l1.count; ++t)
  {
    const std::uint32_t layer = t / 100, tx = (t % 100) / 10, ty = t % 10;
    l2.parent[t] = layer * 25 + (tx / 2) * 5 + ty / 2;
  }
  p.levels = { std::move(l1), std::move(l2) };
  s->index = std::make_unique<SuperpointIndex>(p);
  s->history = std::make_unique<LabelHistory>(c.labels(), c.size());
  return s;
}

inline bool isDeck(std::uint32_t point)
{
  return point < kLayer;
}

} // namespace trestle::testing
