#include "core/sim/VoxelFilter.h"

#include "core/util/Error.h"
#include "core/util/Parallel.h"

#include <tbb/parallel_sort.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace trestle::sim
{

PointCloud voxelDownsample(const PointCloud& cloud, double voxel)
{
  if (!(voxel > 0))
    throw Error("the voxel size must be positive");
  const std::size_t n = cloud.size();
  if (n == 0)
    return cloud;
  float lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3] = { -INFINITY, -INFINITY, -INFINITY };
  const float* xyz = cloud.xyz();
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
    {
      lo[k] = std::min(lo[k], xyz[3 * i + k]);
      hi[k] = std::max(hi[k], xyz[3 * i + k]);
    }
  for (int k = 0; k < 3; ++k)
    if ((hi[k] - lo[k]) / voxel > double(1 << 21) - 2)
      throw Error("the voxel grid is too fine for the cloud's extent (over 2 million cells per axis)");
  // (voxel key, point index) pairs sorted: the first pair of each key is the earliest point.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(n);
  const double inv = 1.0 / voxel;
  parallelForBlocks(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
    {
      std::uint64_t key = 0;
      for (int k = 0; k < 3; ++k)
        key = (key << 21) | static_cast<std::uint64_t>((xyz[3 * i + k] - lo[k]) * inv);
      keys[i] = { key, static_cast<std::uint32_t>(i) };
    }
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  std::vector<std::uint8_t> keep(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || keys[i].first != keys[i - 1].first)
      keep[keys[i].second] = 1;
  keys.clear();
  keys.shrink_to_fit();
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i])
      kept.push_back(static_cast<std::uint32_t>(i));

  PointCloud out;
  out.resize(kept.size());
  out.setOrigin(cloud.origin());
  for (std::size_t j = 0; j < kept.size(); ++j)
    std::memcpy(out.xyz() + 3 * j, xyz + 3 * std::size_t(kept[j]), 3 * sizeof(float));
  if (cloud.hasLabels())
  {
    out.ensureLabels();
    out.setLabelOrigin(cloud.labelOrigin());
    for (std::size_t j = 0; j < kept.size(); ++j)
      out.labels()[j] = cloud.labels()[kept[j]];
  }
  for (const Column& c : cloud.columns())
  {
    Column& d = out.addColumn(c.name(), c.type());
    const std::size_t w = scalarSize(c.type());
    const auto* src = static_cast<const std::byte*>(c.data());
    auto* dst = static_cast<std::byte*>(d.data());
    for (std::size_t j = 0; j < kept.size(); ++j)
      std::memcpy(dst + j * w, src + std::size_t(kept[j]) * w, w);
  }
  out.metadata() = cloud.metadata();
  out.metadata()["synthetic.voxel"] = std::to_string(voxel);
  return out;
}

} // namespace trestle::sim
