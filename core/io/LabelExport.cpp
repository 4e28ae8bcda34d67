#include "core/io/LabelExport.h"

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"
#include "core/util/AtomicFile.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace trestle
{
namespace
{
/// Positions, intensity (converted to `intensityType`; 0 without an intensity column) and the
/// given class column.
std::shared_ptr<PointCloud> labelledCopy(const PointCloud& source, const std::uint8_t* labels,
  const std::string& intensityName, ScalarType intensityType, const std::string& className)
{
  auto out = std::make_shared<PointCloud>();
  const std::size_t n = source.size();
  out->resize(n);
  out->setOrigin(source.origin());
  std::memcpy(out->xyz(), source.xyz(), n * 3 * sizeof(float));
  Column& intensity = out->addColumn(intensityName, intensityType);
  const Column* input = source.intensityColumn();
  intensity.visit(
    [&](auto* to)
    {
      using T = std::remove_pointer_t<decltype(to)>;
      if (!input)
        std::fill(to, to + n, T{});
      else
        input->visit(
          [&](const auto* from)
          {
            for (std::size_t i = 0; i < n; ++i)
            {
              if constexpr (std::is_integral_v<T>)
                to[i] = static_cast<T>(std::clamp<double>(std::round(static_cast<double>(from[i])),
                  0.0, static_cast<double>(std::numeric_limits<T>::max())));
              else
                to[i] = static_cast<T>(from[i]);
            }
          });
    });
  std::memcpy(out->allocateLabels(), labels, n);
  out->setLabelOrigin({ className, ScalarType::UInt8 });
  return out;
}
} // namespace

const std::vector<std::pair<std::string, LabelFormat>>& labelFormatNames()
{
  static const std::vector<std::pair<std::string, LabelFormat>> names{
    { "spt-ply", LabelFormat::SptPly },
    { "cloudcompare-ply", LabelFormat::CloudComparePly },
    { "las", LabelFormat::Las },
    { "labels", LabelFormat::LabelList },
  };
  return names;
}

LabelExport::LabelExport(const PointCloud& cloud, const std::uint8_t* labels,
  const ClassSchema& schema, LabelFormat format)
  : format_(format)
{
  const std::size_t n = cloud.size();
  switch (format)
  {
    case LabelFormat::SptPly:
      cloud_ = labelledCopy(cloud, labels, "intensity", ScalarType::Float32, "class");
      break;
    case LabelFormat::CloudComparePly:
      cloud_ = labelledCopy(cloud, labels, "scalar_intensity", ScalarType::Float32, "scalar_class");
      break;
    case LabelFormat::Las:
    {
      std::vector<std::uint8_t> codes(n);
      for (std::size_t i = 0; i < n; ++i)
        codes[i] = schema.lasCode(labels[i]);
      cloud_ = labelledCopy(cloud, codes.data(), "intensity", ScalarType::UInt16, "classification");
      break;
    }
    case LabelFormat::LabelList:
      labels_.assign(labels, labels + n);
      break;
  }
}

LabelExport::~LabelExport() = default;

void LabelExport::write(const std::filesystem::path& file, Progress* progress) const
{
  switch (format_)
  {
    case LabelFormat::SptPly:
    case LabelFormat::CloudComparePly:
    {
      WriteOptions options;
      options.format = CloudFormat::Ply;
      writeCloud(*cloud_, file, options, progress);
      return;
    }
    case LabelFormat::Las:
    {
      // LAS unless the name asks for LAZ (whatever else it ends in, the content is LAS).
      WriteOptions options;
      options.format = formatFromExtension(file) == CloudFormat::Laz ? CloudFormat::Laz : CloudFormat::Las;
      writeCloud(*cloud_, file, options, progress);
      return;
    }
    case LabelFormat::LabelList:
    {
      std::string text;
      text.reserve(labels_.size() * 4);
      char digits[4];
      for (std::size_t i = 0; i < labels_.size(); ++i)
      {
        const auto end = std::to_chars(digits, digits + sizeof digits, labels_[i]).ptr;
        text.append(digits, end);
        text.push_back('\n');
        if ((i & 0xfffff) == 0)
          reportProgress(progress, 0.8 * static_cast<double>(i) / static_cast<double>(labels_.size()));
      }
      writeFileAtomically(file, text);
      return;
    }
  }
}

} // namespace trestle
