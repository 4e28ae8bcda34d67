#pragma once
// Computes the RGBA colour of points of a cloud for a colour mode: for the whole cloud (in
// parallel) or for a list of points (after a brush stroke changed their labels). Plain C++ over
// the cloud's columns, no Qt or VTK, so it can be tested and timed without a window.
//
// Alpha is 0 for points whose class is hidden (hide/solo classes), 255 otherwise.

#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "widgets/ColorMode.h"

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>

namespace trestle
{
struct Partition;
class SuperpointIndex;
} // namespace trestle

namespace trestle::widgets
{

class PointColorizer
{
public:
  /// Keeps a reference to cloud and schema; both must outlive the colorizer. Finds the colour
  /// columns and the value ranges (robust percentiles from a sample) once.
  PointColorizer(const PointCloud& cloud, const ClassSchema& schema);

  bool isAvailable(ColorMode mode) const;
  /// What a freshly opened cloud is shown in: labels if any point is labelled, else RGB, else
  /// intensity, else elevation.
  ColorMode defaultMode() const;

  void setMode(ColorMode mode) { mode_ = mode; }
  /// The hierarchy for the superpoint and feature modes (both outlive the colorizer; null = none).
  void setPartition(const Partition* partition, const SuperpointIndex* index);
  /// Level (1..L) the superpoint mode shows.
  void setSuperpointLevel(int level) { superpointLevel_ = level; }
  /// A distinct colour per superpoint id (neighbouring ids far apart in hue).
  static std::array<std::uint8_t, 3> superpointColor(std::uint32_t id) noexcept;
  ColorMode mode() const noexcept { return mode_; }
  /// Classes (by id) whose points are not drawn, in every mode.
  void setHiddenClasses(const std::bitset<256>& hidden) { hidden_ = hidden; }
  const std::bitset<256>& hiddenClasses() const noexcept { return hidden_; }

  /// The colour shown for a class id (the schema's, unlabelled and unknown ids grey).
  std::array<std::uint8_t, 3> classColor(std::uint8_t id) const noexcept { return palette_[id]; }
  /// Elevation/intensity ranges the ramps span.
  std::pair<double, double> elevationRange() const noexcept { return elevationRange_; }
  std::pair<double, double> intensityRange() const noexcept { return intensityRange_; }
  /// Height above ground the height mode's ramp spans (metres).
  std::pair<double, double> heightRange() const noexcept { return heightRange_; }
  /// The colour a ramp mode (intensity, elevation, confidence, height, features) gives at
  /// `t` in [0, 1] of its range, as the points get it (for legends).
  static std::array<std::uint8_t, 3> rampColor(ColorMode mode, double t);

  /// Colours every point into rgba (4 * cloud.size() bytes), in parallel.
  void colorizeAll(std::uint8_t* rgba) const;
  /// Colours points [begin, end).
  void colorizeRange(std::uint8_t* rgba, std::size_t begin, std::size_t end) const;
  /// Colours the listed points only.
  void colorizePoints(std::uint8_t* rgba, const std::uint32_t* indices, std::size_t count) const;

private:
  template <class PointAt>
  void colorize(std::uint8_t* rgba, std::size_t count, PointAt pointAt) const;

  /// Value of a feature mode for point i: a point column of the feature's name, else the voxel
  /// feature of the partition; null when neither exists.
  const Column* featureColumn(ColorMode mode) const;
  int voxelFeature(ColorMode mode) const;

  const PointCloud& cloud_;
  const Partition* partition_ = nullptr;
  const SuperpointIndex* index_ = nullptr;
  int superpointLevel_ = 1;
  const Column* confidence_ = nullptr;
  std::array<const Column*, 5> featureColumns_{}; ///< height, linearity .. verticality
  std::pair<double, double> heightRange_{ 0, 1 };
  ColorMode mode_ = ColorMode::Elevation;
  std::bitset<256> hidden_;
  std::array<std::array<std::uint8_t, 3>, 256> palette_{};
  std::array<const Column*, 3> rgb_{ nullptr, nullptr, nullptr };
  double rgbScale_ = 1.0;
  const Column* intensity_ = nullptr;
  std::pair<double, double> elevationRange_{ 0, 1 };
  std::pair<double, double> intensityRange_{ 0, 1 };
  bool anyLabelled_ = false;
};

} // namespace trestle::widgets
