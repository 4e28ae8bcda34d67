#include "core/geometry/VoxelGrid.h"

#include "core/cloud/PointCloud.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

namespace trestle
{
namespace
{

/// Spreads the low 21 bits of v so that two zero bits follow each bit (Morton interleaving).
std::uint64_t spreadBits(std::uint64_t v)
{
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

struct KeyedPoint
{
  std::uint64_t key;
  std::uint32_t point;
  bool operator<(const KeyedPoint& o) const noexcept
  {
    return key < o.key || (key == o.key && point < o.point);
  }
};

struct Box
{
  float min[3] = { std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
    std::numeric_limits<float>::max() };
  float max[3] = { std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest(),
    std::numeric_limits<float>::lowest() };
  bool finite = true;
  void join(const Box& o)
  {
    for (int a = 0; a < 3; ++a)
    {
      min[a] = std::min(min[a], o.min[a]);
      max[a] = std::max(max[a], o.max[a]);
    }
    finite = finite && o.finite;
  }
};

/// Intensity as its rank in the cloud, 0..1. Sensors record intensity on scales of their own
/// (8-bit, 16-bit, calibrated reflectance, gain-dependent) and a few saturated returns stretch any
/// min-max range, so the model reads ranks: over up to 2^20 evenly spaced finite values, each
/// distinct value's mid-rank (ties share the middle of their run) divided by the sample size
/// less one; values between two sampled ones interpolate. Unchanged by any increasing rescaling.
class IntensityRanks
{
public:
  explicit IntensityRanks(const Column& column)
  {
    const std::size_t n = column.size();
    const std::size_t step = std::max<std::size_t>(1, n >> 20);
    std::vector<double> sample;
    sample.reserve(n / step + 1);
    for (std::size_t i = 0; i < n; i += step)
    {
      const double v = column.get(i);
      if (std::isfinite(v))
        sample.push_back(v);
    }
    std::sort(sample.begin(), sample.end());
    if (sample.size() < 2 || sample.front() == sample.back())
      return; // no usable intensity: every voxel keeps 0
    const double last = static_cast<double>(sample.size() - 1);
    for (std::size_t i = 0; i < sample.size();)
    {
      std::size_t j = i;
      while (j < sample.size() && sample[j] == sample[i])
        ++j;
      values_.push_back(sample[i]);
      ranks_.push_back(0.5 * static_cast<double>(i + j - 1) / last);
      i = j;
    }
  }
  bool usable() const noexcept { return !values_.empty(); }
  double operator()(double v) const noexcept
  {
    const auto it = std::lower_bound(values_.begin(), values_.end(), v);
    if (it == values_.end())
      return ranks_.back();
    const std::size_t j = static_cast<std::size_t>(it - values_.begin());
    if (*it == v || j == 0)
      return ranks_[j];
    const double t = (v - values_[j - 1]) / (values_[j] - values_[j - 1]);
    return ranks_[j - 1] + t * (ranks_[j] - ranks_[j - 1]);
  }

private:
  std::vector<double> values_, ranks_;
};

} // namespace

namespace
{

/// The cloud's bounding box; refuses non-finite coordinates and a cloud too wide for the
/// voxel size's Morton keys.
Box checkedBounds(const float* xyz, std::size_t n, double voxelSize)
{
  const Box box = tbb::parallel_reduce(
    tbb::blocked_range<std::size_t>(0, n, 1 << 16), Box{},
    [&](const tbb::blocked_range<std::size_t>& r, Box b)
    {
      for (std::size_t i = r.begin(); i < r.end(); ++i)
        for (int a = 0; a < 3; ++a)
        {
          const float v = xyz[3 * i + a];
          if (!std::isfinite(v))
            b.finite = false;
          b.min[a] = std::min(b.min[a], v);
          b.max[a] = std::max(b.max[a], v);
        }
      return b;
    },
    [](Box a, const Box& b)
    {
      a.join(b);
      return a;
    });
  if (!box.finite)
    throw Error("the cloud has points with non-finite (NaN or infinite) coordinates");
  double widest = 0;
  for (int a = 0; a < 3; ++a)
    widest = std::max(widest, static_cast<double>(box.max[a]) - box.min[a]);
  if (widest / voxelSize >= kMaxVoxelCellsPerAxis - 1)
  {
    std::ostringstream msg;
    msg << "the cloud spans " << widest << " m, too wide for " << voxelSize
        << " m voxels (at most " << (kMaxVoxelCellsPerAxis - 2)
        << " voxels per axis); use a voxel size of at least "
        << widest / (kMaxVoxelCellsPerAxis - 2) << " m";
    throw Error(msg.str());
  }
  return box;
}

/// Points sorted by the Morton key of their cell: a voxel is then a run of equal keys, and the
/// voxels come out in Z-order without any hash map.
std::unique_ptr<KeyedPoint[]> sortedByCell(const float* xyz, std::size_t n, const Box& box,
  double voxelSize, Progress* progress)
{
  // Uninitialised on purpose: every entry is written below (zero-filling 16 bytes x 20 M points
  // would only add page faults).
  std::unique_ptr<KeyedPoint[]> keyed(new KeyedPoint[n]);
  const double inv = 1.0 / voxelSize;
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
      {
        std::uint64_t cell[3];
        for (int a = 0; a < 3; ++a)
        {
          const double c = std::floor((static_cast<double>(xyz[3 * i + a]) - box.min[a]) * inv);
          cell[a] = static_cast<std::uint64_t>(std::clamp(c, 0.0, double(kMaxVoxelCellsPerAxis - 1)));
        }
        keyed[i] = { spreadBits(cell[0]) | spreadBits(cell[1]) << 1 | spreadBits(cell[2]) << 2,
          static_cast<std::uint32_t>(i) };
      }
    });
  reportProgress(progress, 0.2);
  tbb::parallel_sort(keyed.get(), keyed.get() + n);
  reportProgress(progress, 0.6);
  return keyed;
}

/// The voxel arrays for `count` voxels (with the headroom VoxelSet::capacityFor leaves for the
/// contact refinement's splits), and the label histograms when the cloud has labels.
VoxelSet allocateVoxels(const PointCloud& cloud, double voxelSize, std::uint32_t count)
{
  const std::size_t n = cloud.size();
  VoxelSet voxels;
  voxels.voxelSize = voxelSize;
  voxels.count = count;
  voxels.pointToVoxel.resize(n);
  const std::size_t capacity = VoxelSet::capacityFor(count);
  voxels.pointCount.reserve(capacity);
  voxels.pointCount.resize(count);
  voxels.xyz.reserve(3 * capacity);
  voxels.xyz.resize(3 * std::size_t(count));
  voxels.intensity.reserve(capacity);
  voxels.intensity.assign(count, 0.f);
  if (const std::uint8_t* labels = cloud.hasLabels() ? cloud.labels() : nullptr)
  {
    const int maxLabel = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1 << 16), -1,
      [&](const tbb::blocked_range<std::size_t>& r, int m)
      {
        for (std::size_t i = r.begin(); i < r.end(); ++i)
          if (labels[i] != kUnlabelled)
            m = std::max(m, int(labels[i]));
        return m;
      },
      [](int a, int b) { return std::max(a, b); });
    voxels.classCount = maxLabel + 1;
    voxels.labelHistogram.reserve(capacity * (voxels.classCount + 1));
    voxels.labelHistogram.assign(std::size_t(count) * (voxels.classCount + 1), 0);
  }
  return voxels;
}

/// Each voxel's centroid, point count, label histogram and mean intensity rank from its run of
/// sorted points.
void describeVoxels(const PointCloud& cloud, const KeyedPoint* keyed,
  const std::vector<std::uint32_t>& runStart, VoxelSet& voxels)
{
  const float* xyz = cloud.xyz();
  const std::uint8_t* labels = cloud.hasLabels() ? cloud.labels() : nullptr;
  const Column* intensityColumn = cloud.intensityColumn();
  std::optional<IntensityRanks> intensityRank;
  if (intensityColumn)
    intensityRank.emplace(*intensityColumn);
  const bool hasIntensity = intensityRank && intensityRank->usable();
  const int bins = voxels.classCount + 1;
  parallelForBlocks(voxels.count,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t v = b; v < e; ++v)
      {
        double sum[3] = { 0, 0, 0 };
        double iSum = 0;
        std::size_t iCount = 0;
        for (std::uint32_t k = runStart[v]; k < runStart[v + 1]; ++k)
        {
          const std::uint32_t p = keyed[k].point;
          voxels.pointToVoxel[p] = static_cast<std::uint32_t>(v);
          for (int a = 0; a < 3; ++a)
            sum[a] += xyz[3 * std::size_t(p) + a];
          if (labels)
            ++voxels.labelHistogram[v * bins + voxels.histogramBin(labels[p])];
          if (hasIntensity)
          {
            const double value = intensityColumn->get(p);
            if (std::isfinite(value))
            {
              iSum += (*intensityRank)(value);
              ++iCount;
            }
          }
        }
        const std::uint32_t pts = runStart[v + 1] - runStart[v];
        voxels.pointCount[v] = pts;
        for (int a = 0; a < 3; ++a)
          voxels.xyz[3 * v + a] = static_cast<float>(sum[a] / pts);
        voxels.intensity[v] = iCount ? static_cast<float>(iSum / double(iCount)) : 0.f;
      }
    },
    1 << 14);
}

} // namespace

VoxelSet voxelize(const PointCloud& cloud, double voxelSize, Progress* progress)
{
  if (!(voxelSize > 0) || !std::isfinite(voxelSize))
    throw Error("voxel size must be a positive number of metres");
  const std::size_t n = cloud.size();
  if (n == 0)
    throw Error("cannot partition an empty cloud");
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw Error("cannot partition more than 4294967294 points in one cloud");
  const Box box = checkedBounds(cloud.xyz(), n, voxelSize);
  throwIfCancelled(progress);
  const std::unique_ptr<KeyedPoint[]> keyed = sortedByCell(cloud.xyz(), n, box, voxelSize, progress);
  std::vector<std::uint32_t> runStart;
  runStart.reserve(n / 2 + 1);
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || keyed[i].key != keyed[i - 1].key)
      runStart.push_back(static_cast<std::uint32_t>(i));
  const std::uint32_t count = static_cast<std::uint32_t>(runStart.size());
  runStart.push_back(static_cast<std::uint32_t>(n));
  VoxelSet voxels = allocateVoxels(cloud, voxelSize, count);
  describeVoxels(cloud, keyed.get(), runStart, voxels);
  reportProgress(progress, 1.0);
  return voxels;
}

std::vector<std::uint32_t> thinToVoxel(const PointCloud& cloud, double voxelSize)
{
  if (!(voxelSize > 0) || !std::isfinite(voxelSize))
    throw Error("voxel size must be a positive number of metres");
  const std::size_t n = cloud.size();
  if (n >= std::numeric_limits<std::uint32_t>::max())
    throw Error("cannot thin more than 4294967294 points in one cloud");
  std::vector<std::uint32_t> kept;
  if (n == 0)
    return kept;
  const float* xyz = cloud.xyz();
  float lo[3] = { xyz[0], xyz[1], xyz[2] };
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(xyz[3 * i + a]))
        throw Error("the cloud has points with non-finite (NaN or infinite) coordinates");
      lo[a] = std::min(lo[a], xyz[3 * i + a]);
    }
  // Cell key and squared distance to the cell centre per point; sort by (key, distance, index).
  struct Candidate
  {
    std::uint64_t key;
    float distance2;
    std::uint32_t point;
  };
  std::vector<Candidate> candidates(n);
  const double inv = 1.0 / voxelSize;
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
      {
        std::uint64_t key = 0;
        double d2 = 0;
        for (int a = 0; a < 3; ++a)
        {
          const double t = (xyz[3 * i + a] - lo[a]) * inv;
          const auto cell = static_cast<std::uint64_t>(t);
          if (cell >= kMaxVoxelCellsPerAxis)
            throw Error("the cloud is too wide for a " + std::to_string(voxelSize) + " m grid");
          key |= spreadBits(cell) << a;
          const double off = t - static_cast<double>(cell) - 0.5;
          d2 += off * off;
        }
        candidates[i] = { key, static_cast<float>(d2), static_cast<std::uint32_t>(i) };
      }
    },
    1 << 14);
  tbb::parallel_sort(candidates.begin(), candidates.end(),
    [](const Candidate& a, const Candidate& b)
    {
      return a.key < b.key ||
        (a.key == b.key && (a.distance2 < b.distance2 || (a.distance2 == b.distance2 && a.point < b.point)));
    });
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || candidates[i].key != candidates[i - 1].key)
      kept.push_back(candidates[i].point);
  std::sort(kept.begin(), kept.end());
  return kept;
}

} // namespace trestle
