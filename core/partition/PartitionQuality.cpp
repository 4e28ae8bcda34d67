#include "core/partition/PartitionQuality.h"

#include "core/util/Error.h"

#include <algorithm>
#include <limits>

namespace trestle
{
namespace
{

void checkLevel(const Partition& p, int level)
{
  if (level < 0 || std::size_t(level) > p.levels.size())
    throw Error("partition level " + std::to_string(level) + " does not exist (levels 0.." +
      std::to_string(p.levels.size()) + ")");
}

} // namespace

std::vector<std::uint32_t> voxelSuperpoints(const Partition& p, int level)
{
  checkLevel(p, level);
  std::vector<std::uint32_t> sp(p.voxels.count);
  for (std::uint32_t v = 0; v < p.voxels.count; ++v)
    sp[v] = v;
  for (int l = 0; l < level; ++l)
    for (auto& s : sp)
      s = p.levels[l].parent[s];
  return sp;
}

std::vector<std::uint32_t> pointSuperpoints(const Partition& p, int level)
{
  const std::vector<std::uint32_t> sp = voxelSuperpoints(p, level);
  std::vector<std::uint32_t> out(p.voxels.pointToVoxel.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = sp[p.voxels.pointToVoxel[i]];
  return out;
}

std::uint32_t superpointOfPoint(const Partition& p, std::size_t point, int level)
{
  checkLevel(p, level);
  if (point >= p.voxels.pointToVoxel.size())
    throw Error("point " + std::to_string(point) + " is not in the partitioned cloud");
  std::uint32_t s = p.voxels.pointToVoxel[point];
  for (int l = 0; l < level; ++l)
    s = p.levels[l].parent[s];
  return s;
}

LevelQuality evaluateLevel(const Partition& p, int level)
{
  checkLevel(p, level);
  LevelQuality q;
  q.level = level;
  const std::vector<std::uint32_t> sp = voxelSuperpoints(p, level);
  const std::uint32_t count = level == 0 ? p.voxels.count : p.levels[level - 1].count;
  q.count = count;
  std::vector<std::uint32_t> points(count, 0);
  for (std::uint32_t v = 0; v < p.voxels.count; ++v)
    points[sp[v]] += p.voxels.pointCount[v];
  if (count)
  {
    std::vector<std::uint32_t> sorted = points;
    std::sort(sorted.begin(), sorted.end());
    q.minPoints = sorted.front();
    q.maxPoints = sorted.back();
    q.medianPoints = count % 2 ? sorted[count / 2] : 0.5 * (double(sorted[count / 2 - 1]) + sorted[count / 2]);
    double total = 0;
    for (auto s : sorted)
      total += s;
    q.meanPoints = total / count;
  }
  const int classes = p.voxels.classCount;
  if (p.voxels.labelHistogram.empty() || classes <= 0)
    return q;
  const int bins = classes + 1;
  std::vector<std::uint64_t> hist(std::size_t(count) * bins, 0);
  for (std::uint32_t v = 0; v < p.voxels.count; ++v)
    for (int c = 0; c < bins; ++c)
      hist[std::size_t(sp[v]) * bins + c] += p.voxels.labelHistogram[std::size_t(v) * bins + c];
  std::vector<double> tp(classes, 0), fp(classes, 0), fn(classes, 0);
  double labelled = 0, pure = 0;
  for (std::uint32_t s = 0; s < count; ++s)
  {
    const std::uint64_t* h = &hist[std::size_t(s) * bins];
    int best = -1;
    std::uint64_t bestCount = 0, sum = 0;
    for (int c = 0; c < classes; ++c)
    {
      sum += h[c];
      if (h[c] > bestCount)
      {
        bestCount = h[c];
        best = c;
      }
    }
    labelled += double(sum);
    if (best < 0)
      continue;
    pure += double(bestCount);
    for (int c = 0; c < classes; ++c)
    {
      if (c == best)
      {
        tp[c] += double(h[c]);
        fp[c] += double(sum - h[c]);
      }
      else
        fn[c] += double(h[c]);
    }
  }
  if (labelled <= 0)
    return q;
  q.hasLabels = true;
  q.purity = pure / labelled;
  double iouSum = 0;
  int present = 0;
  q.oracleIou.assign(classes, std::numeric_limits<double>::quiet_NaN());
  for (int c = 0; c < classes; ++c)
    if (tp[c] + fn[c] > 0)
    {
      q.oracleIou[c] = tp[c] / (tp[c] + fp[c] + fn[c]);
      iouSum += q.oracleIou[c];
      ++present;
    }
  q.oracleMiou = present ? iouSum / present : 0.0;
  return q;
}

} // namespace trestle
