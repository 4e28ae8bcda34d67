#pragma once
// A cloud's labels in the forms other tools read: File > Export in the window and
// `trestle-cli export` call this one service.
//
// - SPT PLY: binary little-endian `x y z intensity class` (float intensity), what the
//   Superpoint Transformer's tooling reads.
// - CloudCompare PLY: the same as `scalar_intensity scalar_class`: CloudCompare 2.11 imports a
//   PLY property as a scalar field only under a `scalar_` name.
// - LAS (LAZ when the name ends in .laz): the classification holds the schema's LAS codes,
//   intensity is 16-bit.
// - A label list: one class id per line, in point order.
//
// A LabelExport is a snapshot of the labels when it is made (later edits do not leak in) and
// is written later, on any thread, atomically (temporary file + rename): a failed export leaves
// no file.

#include "core/cloud/ClassSchema.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace trestle
{

class PointCloud;
class Progress;

enum class LabelFormat
{
  SptPly,
  CloudComparePly,
  Las,
  LabelList
};

/// The names `trestle-cli export --format` takes: spt-ply, cloudcompare-ply, las, labels.
const std::vector<std::pair<std::string, LabelFormat>>& labelFormatNames();

class LabelExport
{
public:
  /// `labels` holds one class id of `schema` per point of `cloud`.
  LabelExport(const PointCloud& cloud, const std::uint8_t* labels, const ClassSchema& schema,
    LabelFormat format);
  ~LabelExport();

  /// Writes the export to `file`. Throws FileError.
  void write(const std::filesystem::path& file, class Progress* progress = nullptr) const;

  LabelFormat format() const noexcept { return format_; }

private:
  LabelFormat format_;
  std::shared_ptr<PointCloud> cloud_; ///< the PLY and LAS forms: positions, intensity, class
  std::vector<std::uint8_t> labels_;  ///< the label list
};

} // namespace trestle
