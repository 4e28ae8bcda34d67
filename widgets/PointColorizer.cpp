#include "widgets/PointColorizer.h"

#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"
#include "core/util/Parallel.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

namespace trestle::widgets
{
namespace
{
// Unlabelled points in a neutral grey that reads on the dark background (the schema's own
// unlabelled colour is meant for light backgrounds and exports).
constexpr std::array<std::uint8_t, 3> kUnlabelledGrey{ 150, 150, 150 };

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

const Column* findColumnNamed(const PointCloud& cloud, std::initializer_list<const char*> names)
{
  for (const char* name : names)
    for (const Column& column : cloud.columns())
      if (lower(column.name()) == name)
        return &column;
  return nullptr;
}

/// Robust range of a value over up to ~64 k evenly spaced points: the given percentiles, so a
/// few outliers (a bird, a spike in intensity) do not flatten the ramp.
template <class ValueAt>
std::pair<double, double> percentileRange(std::size_t n, ValueAt valueAt, double lowFraction,
  double highFraction)
{
  if (n == 0)
    return { 0, 1 };
  const std::size_t samples = std::min<std::size_t>(n, 1 << 16);
  std::vector<double> values;
  values.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k)
  {
    double v = valueAt(k * n / samples);
    if (std::isfinite(v))
      values.push_back(v);
  }
  if (values.empty())
    return { 0, 1 };
  auto at = [&](double fraction) {
    auto nth = values.begin() + static_cast<std::ptrdiff_t>(fraction * (values.size() - 1));
    std::nth_element(values.begin(), nth, values.end());
    return *nth;
  };
  double lo = at(lowFraction);
  double hi = at(highFraction);
  if (!(hi > lo))
    hi = lo + 1;
  return { lo, hi };
}

/// A perceptually ordered ramp (dark blue - teal - green - yellow, after matplotlib's viridis).
std::array<std::array<std::uint8_t, 3>, 256> elevationRamp()
{
  static constexpr double kStops[][3] = { { 68, 1, 84 }, { 59, 82, 139 }, { 33, 145, 140 },
    { 94, 201, 98 }, { 253, 231, 37 } };
  constexpr int kSegments = 4;
  std::array<std::array<std::uint8_t, 3>, 256> ramp{};
  for (int i = 0; i < 256; ++i)
  {
    double t = i / 255.0 * kSegments;
    int s = std::min(kSegments - 1, static_cast<int>(t));
    double f = t - s;
    for (int c = 0; c < 3; ++c)
      ramp[i][c] = static_cast<std::uint8_t>(std::lround(kStops[s][c] * (1 - f) + kStops[s + 1][c] * f));
  }
  return ramp;
}

inline std::uint8_t rampIndex(double v, double lo, double invSpan)
{
  double t = (v - lo) * invSpan;
  t = t < 0 ? 0 : (t > 255 ? 255 : t);
  return static_cast<std::uint8_t>(t);
}
} // namespace

std::array<std::uint8_t, 3> PointColorizer::rampColor(ColorMode mode, double t)
{
  t = std::clamp(t == t ? t : 0.0, 0.0, 1.0);
  const auto index = static_cast<std::uint8_t>(t * 255);
  switch (mode)
  {
    case ColorMode::Intensity:
    {
      const auto g = static_cast<std::uint8_t>(40 + index * 215 / 255);
      return { g, g, g };
    }
    case ColorMode::Confidence:
      return { static_cast<std::uint8_t>(t < 0.5 ? 230 : 230 * (1 - t) * 2),
               static_cast<std::uint8_t>(t < 0.5 ? 60 + 340 * t : 230),
               40 };
    default:
    {
      static const auto ramp = elevationRamp();
      return ramp[index];
    }
  }
}

PointColorizer::PointColorizer(const PointCloud& cloud, const ClassSchema& schema)
  : cloud_(cloud)
{
  for (int id = 0; id < 256; ++id)
  {
    const ClassInfo* info = schema.find(static_cast<std::uint8_t>(id));
    palette_[id] = info ? info->color : kUnlabelledGrey;
  }

  rgb_ = { findColumnNamed(cloud, { "red", "r", "diffuse_red" }),
    findColumnNamed(cloud, { "green", "g", "diffuse_green" }),
    findColumnNamed(cloud, { "blue", "b", "diffuse_blue" }) };
  if (rgb_[0] && rgb_[1] && rgb_[2])
  {
    // 16-bit colour (LAS) or 8-bit values in wider columns, or floats in [0, 1].
    double maxValue = 0;
    bool floating = false;
    for (const Column* c : rgb_)
    {
      maxValue = std::max(maxValue, c->range().second);
      floating = floating || isFloating(c->type());
    }
    rgbScale_ = maxValue > 255 ? 255.0 / 65535.0 : (floating && maxValue <= 1.0 ? 255.0 : 1.0);
  }
  else
    rgb_ = { nullptr, nullptr, nullptr };

  intensity_ = cloud.intensityColumn();
  if (intensity_)
    intensityRange_ = percentileRange(
      cloud.size(), [&](std::size_t i) { return intensity_->get(i); }, 0.01, 0.99);
  confidence_ = findColumnNamed(cloud, { "confidence", "scalar_confidence" });
  featureColumns_ = { findColumnNamed(cloud, { "height_above_ground", "height" }),
    findColumnNamed(cloud, { "linearity" }), findColumnNamed(cloud, { "planarity" }),
    findColumnNamed(cloud, { "scattering", "sphericity" }),
    findColumnNamed(cloud, { "verticality" }) };
  if (featureColumns_[0])
    heightRange_ = percentileRange(
      cloud.size(), [&](std::size_t i) { return featureColumns_[0]->get(i); }, 0.005, 0.995);
  const float* xyz = cloud.xyz();
  elevationRange_ = percentileRange(
    cloud.size(), [&](std::size_t i) { return static_cast<double>(xyz[3 * i + 2]); }, 0.005, 0.995);

  if (cloud.hasLabels())
  {
    const std::uint8_t* labels = cloud.labels();
    for (std::size_t i = 0; i < cloud.size() && !anyLabelled_; ++i)
      anyLabelled_ = labels[i] != kUnlabelled;
  }
  mode_ = defaultMode();
}

void PointColorizer::setPartition(const Partition* partition, const SuperpointIndex* index)
{
  partition_ = partition && partition->cloudPointCount == cloud_.size() ? partition : nullptr;
  index_ = index && index->pointCount() == cloud_.size() ? index : nullptr;
  if (!featureColumns_[0] && partition_ && voxelFeature(ColorMode::HeightAboveGround) >= 0)
  {
    const auto& voxels = partition_->voxels;
    const int f = static_cast<int>(VoxelFeature::Elevation);
    heightRange_ = percentileRange(
      cloud_.size(),
      [&](std::size_t i) {
        const std::size_t voxel = voxels.pointToVoxel[i];
        return double(voxels.features[voxel * kVoxelFeatureCount + f]);
      },
      0.005, 0.995);
  }
}

std::array<std::uint8_t, 3> PointColorizer::superpointColor(std::uint32_t id) noexcept
{
  // Golden-ratio hue steps with two alternating brightness levels, from a hashed id so that
  // adjacent superpoints (often consecutive ids) differ.
  std::uint32_t h = id * 0x9E3779B1u;
  h ^= h >> 15;
  const double hue = (h & 0xffff) / 65536.0 * 6.0;
  const double value = (h >> 16) & 1 ? 0.95 : 0.7;
  const double saturation = (h >> 17) & 1 ? 0.75 : 0.55;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = value * (1 - saturation), q = value * (1 - saturation * f),
               t = value * (1 - saturation * (1 - f));
  double r = value, g = t, b = p;
  switch (sector)
  {
    case 1: r = q, g = value, b = p; break;
    case 2: r = p, g = value, b = t; break;
    case 3: r = p, g = q, b = value; break;
    case 4: r = t, g = p, b = value; break;
    case 5: r = value, g = p, b = q; break;
    default: break;
  }
  return { static_cast<std::uint8_t>(r * 255), static_cast<std::uint8_t>(g * 255),
    static_cast<std::uint8_t>(b * 255) };
}

const Column* PointColorizer::featureColumn(ColorMode mode) const
{
  switch (mode)
  {
    case ColorMode::HeightAboveGround: return featureColumns_[0];
    case ColorMode::Linearity: return featureColumns_[1];
    case ColorMode::Planarity: return featureColumns_[2];
    case ColorMode::Scattering: return featureColumns_[3];
    case ColorMode::Verticality: return featureColumns_[4];
    default: return nullptr;
  }
}

int PointColorizer::voxelFeature(ColorMode mode) const
{
  if (!partition_ || partition_->voxels.features.size() !=
      std::size_t(partition_->voxels.count) * kVoxelFeatureCount ||
    partition_->voxels.pointToVoxel.size() != cloud_.size())
    return -1;
  switch (mode)
  {
    case ColorMode::HeightAboveGround: return static_cast<int>(VoxelFeature::Elevation);
    case ColorMode::Linearity: return static_cast<int>(VoxelFeature::Linearity);
    case ColorMode::Planarity: return static_cast<int>(VoxelFeature::Planarity);
    case ColorMode::Scattering: return static_cast<int>(VoxelFeature::Scattering);
    case ColorMode::Verticality: return static_cast<int>(VoxelFeature::Verticality);
    default: return -1;
  }
}

bool PointColorizer::isAvailable(ColorMode mode) const
{
  switch (mode)
  {
    case ColorMode::Error:
      return cloud_.hasLabels() && cloud_.hasPrediction();
    case ColorMode::Confidence:
      return confidence_ != nullptr;
    case ColorMode::Superpoints:
      return index_ != nullptr && index_->levelCount() > 0;
    case ColorMode::HeightAboveGround:
    case ColorMode::Linearity:
    case ColorMode::Planarity:
    case ColorMode::Scattering:
    case ColorMode::Verticality:
      return featureColumn(mode) != nullptr || voxelFeature(mode) >= 0;
    case ColorMode::Rgb:
      return rgb_[0] != nullptr;
    case ColorMode::Intensity:
      return intensity_ != nullptr;
    case ColorMode::Elevation:
      return true;
    case ColorMode::Class:
      return cloud_.hasLabels();
    case ColorMode::Prediction:
      return cloud_.hasPrediction();
  }
  return false;
}

ColorMode PointColorizer::defaultMode() const
{
  if (anyLabelled_)
    return ColorMode::Class;
  if (isAvailable(ColorMode::Rgb))
    return ColorMode::Rgb;
  if (isAvailable(ColorMode::Intensity))
    return ColorMode::Intensity;
  return ColorMode::Elevation;
}

template <class PointAt>
void PointColorizer::colorize(std::uint8_t* rgba, std::size_t count, PointAt pointAt) const
{
  const ColorMode mode = isAvailable(mode_) ? mode_ : ColorMode::Elevation;
  switch (mode)
  {
    case ColorMode::Rgb:
      for (int c = 0; c < 3; ++c)
        rgb_[c]->visit([&](const auto* values) {
          for (std::size_t k = 0; k < count; ++k)
          {
            const std::size_t i = pointAt(k);
            double v = static_cast<double>(values[i]) * rgbScale_;
            rgba[4 * i + c] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v + 0.5));
          }
        });
      break;
    case ColorMode::Intensity:
    {
      const double lo = intensityRange_.first;
      const double inv = 255.0 / (intensityRange_.second - intensityRange_.first);
      intensity_->visit([&](const auto* values) {
        for (std::size_t k = 0; k < count; ++k)
        {
          const std::size_t i = pointAt(k);
          // Lifted off black so low returns stay visible on the dark background.
          const std::uint8_t g = static_cast<std::uint8_t>(
            40 + rampIndex(static_cast<double>(values[i]), lo, inv) * 215 / 255);
          rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = g;
        }
      });
      break;
    }
    case ColorMode::Elevation:
    {
      static const auto ramp = elevationRamp();
      const double lo = elevationRange_.first;
      const double inv = 255.0 / (elevationRange_.second - elevationRange_.first);
      const float* xyz = cloud_.xyz();
      for (std::size_t k = 0; k < count; ++k)
      {
        const std::size_t i = pointAt(k);
        const auto& color = ramp[rampIndex(xyz[3 * i + 2], lo, inv)];
        rgba[4 * i] = color[0];
        rgba[4 * i + 1] = color[1];
        rgba[4 * i + 2] = color[2];
      }
      break;
    }
    case ColorMode::Error:
    {
      const std::uint8_t* labels = cloud_.labels();
      const std::uint8_t* predicted = cloud_.prediction();
      for (std::size_t k = 0; k < count; ++k)
      {
        const std::size_t i = pointAt(k);
        const bool wrong = labels[i] != kUnlabelled && labels[i] != predicted[i];
        rgba[4 * i] = wrong ? 237 : 115;
        rgba[4 * i + 1] = wrong ? 41 : 120;
        rgba[4 * i + 2] = wrong ? 31 : 128;
      }
      break;
    }
    case ColorMode::Confidence:
    {
      // Red (unsure) through yellow to green (sure), over [0, 1].
      confidence_->visit([&](const auto* values) {
        for (std::size_t k = 0; k < count; ++k)
        {
          const std::size_t i = pointAt(k);
          double v = static_cast<double>(values[i]);
          v = v < 0 ? 0 : (v > 1 ? 1 : (v == v ? v : 0));
          rgba[4 * i] = static_cast<std::uint8_t>(v < 0.5 ? 230 : 230 * (1 - v) * 2);
          rgba[4 * i + 1] = static_cast<std::uint8_t>(v < 0.5 ? 60 + 340 * v : 230);
          rgba[4 * i + 2] = 40;
        }
      });
      break;
    }
    case ColorMode::Superpoints:
    {
      const int level = std::clamp(superpointLevel_, 1, index_->levelCount());
      for (std::size_t k = 0; k < count; ++k)
      {
        const std::size_t i = pointAt(k);
        const auto color =
          superpointColor(index_->superpointOf(static_cast<std::uint32_t>(i), level));
        rgba[4 * i] = color[0];
        rgba[4 * i + 1] = color[1];
        rgba[4 * i + 2] = color[2];
      }
      break;
    }
    case ColorMode::HeightAboveGround:
    case ColorMode::Linearity:
    case ColorMode::Planarity:
    case ColorMode::Scattering:
    case ColorMode::Verticality:
    {
      static const auto ramp = elevationRamp();
      const bool height = mode == ColorMode::HeightAboveGround;
      const double lo = height ? heightRange_.first : 0.0;
      const double inv = 255.0 / (height ? heightRange_.second - heightRange_.first : 1.0);
      auto put = [&](std::size_t i, double v) {
        const auto& color = ramp[rampIndex(v, lo, inv)];
        rgba[4 * i] = color[0];
        rgba[4 * i + 1] = color[1];
        rgba[4 * i + 2] = color[2];
      };
      if (const Column* column = featureColumn(mode))
        column->visit([&](const auto* values) {
          for (std::size_t k = 0; k < count; ++k)
          {
            const std::size_t i = pointAt(k);
            put(i, static_cast<double>(values[i]));
          }
        });
      else
      {
        const int f = voxelFeature(mode);
        const auto& voxels = partition_->voxels;
        for (std::size_t k = 0; k < count; ++k)
        {
          const std::size_t i = pointAt(k);
          put(i, voxels.features[std::size_t(voxels.pointToVoxel[i]) * kVoxelFeatureCount + f]);
        }
      }
      break;
    }
    case ColorMode::Class:
    case ColorMode::Prediction:
    {
      const std::uint8_t* ids = mode == ColorMode::Class ? cloud_.labels() : cloud_.prediction();
      for (std::size_t k = 0; k < count; ++k)
      {
        const std::size_t i = pointAt(k);
        const auto& color = palette_[ids[i]];
        rgba[4 * i] = color[0];
        rgba[4 * i + 1] = color[1];
        rgba[4 * i + 2] = color[2];
      }
      break;
    }
  }

  const std::uint8_t* labels = cloud_.hasLabels() ? cloud_.labels() : nullptr;
  if (labels && hidden_.any())
    for (std::size_t k = 0; k < count; ++k)
    {
      const std::size_t i = pointAt(k);
      rgba[4 * i + 3] = hidden_[labels[i]] ? 0 : 255;
    }
  else
    for (std::size_t k = 0; k < count; ++k)
      rgba[4 * pointAt(k) + 3] = 255;
}

void PointColorizer::colorizeRange(std::uint8_t* rgba, std::size_t begin, std::size_t end) const
{
  if (end > begin)
    colorize(rgba, end - begin, [begin](std::size_t k) { return begin + k; });
}

void PointColorizer::colorizeAll(std::uint8_t* rgba) const
{
  parallelForBlocks(cloud_.size(),
    [&](std::size_t begin, std::size_t end) { colorizeRange(rgba, begin, end); });
}

void PointColorizer::colorizePoints(std::uint8_t* rgba, const std::uint32_t* indices,
  std::size_t count) const
{
  colorize(rgba, count, [indices](std::size_t k) { return static_cast<std::size_t>(indices[k]); });
}

} // namespace trestle::widgets
