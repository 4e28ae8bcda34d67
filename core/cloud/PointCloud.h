#pragma once
// A point cloud as structure of arrays: one double origin, float xyz relative to it (interleaved
// per point, so renderers and k-d trees can use the buffer as it is), a uint8 class column, an
// optional predicted-class column, and any number of named typed attribute columns.

#include "core/cloud/Column.h"
#include "core/util/Array.h"

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace trestle
{

/// Class id that means "unlabelled / ignored".
inline constexpr std::uint8_t kUnlabelled = 255;

/// Where a label or prediction column came from, so a writer can give it back its name and type.
struct FieldOrigin
{
  std::string name;
  ScalarType type = ScalarType::UInt8;
};

struct Bounds
{
  std::array<double, 3> min{ 0, 0, 0 };
  std::array<double, 3> max{ 0, 0, 0 };
  bool empty = true;
};

class PointCloud
{
public:
  PointCloud() = default;

  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  /// Resizes positions and every present column; new entries are uninitialised.
  void resize(std::size_t n);

  /// World coordinates of point i are origin + xyz[3i .. 3i+2].
  const std::array<double, 3>& origin() const noexcept { return origin_; }
  void setOrigin(const std::array<double, 3>& origin) noexcept { origin_ = origin; }
  float* xyz() noexcept { return xyz_.data(); }
  const float* xyz() const noexcept { return xyz_.data(); }
  std::array<double, 3> worldPosition(std::size_t i) const noexcept;

  // ---- classes -------------------------------------------------------------------------------
  bool hasLabels() const noexcept { return !labels_.empty(); }
  /// Adds a label column filled with kUnlabelled (no-op when present).
  void ensureLabels();
  /// Replaces the label column by an uninitialised one of size() for the caller to fill.
  std::uint8_t* allocateLabels();
  std::uint8_t* labels() noexcept { return labels_.data(); }
  const std::uint8_t* labels() const noexcept { return labels_.data(); }
  void dropLabels() noexcept { labels_.clear(); }
  const FieldOrigin& labelOrigin() const noexcept { return labelOrigin_; }
  void setLabelOrigin(FieldOrigin origin) { labelOrigin_ = std::move(origin); }

  bool hasPrediction() const noexcept { return !prediction_.empty(); }
  void ensurePrediction();
  std::uint8_t* allocatePrediction();
  std::uint8_t* prediction() noexcept { return prediction_.data(); }
  const std::uint8_t* prediction() const noexcept { return prediction_.data(); }
  void dropPrediction() noexcept { prediction_.clear(); }
  const FieldOrigin& predictionOrigin() const noexcept { return predictionOrigin_; }
  void setPredictionOrigin(FieldOrigin origin) { predictionOrigin_ = std::move(origin); }

  // ---- attribute columns ---------------------------------------------------------------------
  const std::vector<Column>& columns() const noexcept { return columns_; }
  std::vector<Column>& columns() noexcept { return columns_; }
  Column* findColumn(const std::string& name) noexcept;
  const Column* findColumn(const std::string& name) const noexcept;
  /// The intensity attribute, by the one rule every reader of it follows: the first column
  /// named "intensity", "scalar_intensity" (CloudCompare) or "i", in any case; null when none.
  const Column* intensityColumn() const noexcept;
  /// Adds an uninitialised column of size(); throws if the name is taken.
  Column& addColumn(const std::string& name, ScalarType type);
  /// Removes and returns the column (for turning an attribute into labels).
  Column takeColumn(const std::string& name);

  /// Free-form facts readers keep for writers (LAS scale, PLY comments, CRS ...).
  std::map<std::string, std::string>& metadata() noexcept { return metadata_; }
  const std::map<std::string, std::string>& metadata() const noexcept { return metadata_; }

  /// A copy holding only the given points, in the given order (indices < size()), with every
  /// column, the labels, the prediction and the metadata.
  PointCloud subset(const std::vector<std::uint32_t>& points) const;

  /// Bounding box in world coordinates (computed in parallel).
  Bounds bounds() const;
  /// Bytes held by positions, classes and columns: the figure peak memory is compared against.
  std::size_t columnBytes() const noexcept;

private:
  std::size_t size_ = 0;
  std::array<double, 3> origin_{ 0, 0, 0 };
  Array<float> xyz_;
  Array<std::uint8_t> labels_;
  Array<std::uint8_t> prediction_;
  FieldOrigin labelOrigin_{ "class", ScalarType::UInt8 };
  FieldOrigin predictionOrigin_{ "pred", ScalarType::UInt8 };
  std::vector<Column> columns_;
  std::map<std::string, std::string> metadata_;
};

/// Field names that Trestle reads as the class column, in order of preference.
bool isLabelFieldName(const std::string& name) noexcept;
/// Field names read as a prediction column.
bool isPredictionFieldName(const std::string& name) noexcept;

/// Turns a detected label / prediction attribute column into the class / prediction column.
/// Values that are not integers in [0, 254] (negative, fractional, NaN, 255+) become kUnlabelled.
/// Readers call this once after reading every column as an attribute.
void adoptLabelColumns(PointCloud& cloud);

} // namespace trestle
