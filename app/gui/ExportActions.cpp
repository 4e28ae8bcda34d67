#include "ExportActions.h"

#include "AnnotationDocument.h"
#include "core/cloud/PointCloud.h"
#include "core/eval/EvaluationReport.h"
#include "core/eval/ReportWriters.h"
#include "core/io/CloudIO.h"
#include "core/util/AtomicFile.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <QFileInfo>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

namespace trestle::gui
{
namespace
{
/// Positions, intensity (converted to `intensityType`) and the given class column.
std::shared_ptr<PointCloud> labelledCopy(const PointCloud& source,
                                         const std::uint8_t* labels,
                                         const std::string& intensityName,
                                         ScalarType intensityType,
                                         const std::string& className)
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
                to[i] = static_cast<T>(
                  std::clamp<double>(std::round(static_cast<double>(from[i])),
                                     0.0,
                                     static_cast<double>(std::numeric_limits<T>::max())));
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

QString exportFilter(ExportKind kind)
{
  switch (kind)
  {
    case ExportKind::SptPly:
    case ExportKind::CloudComparePly:
      return AnnotationDocument::tr("PLY (*.ply)");
    case ExportKind::Las:
      return AnnotationDocument::tr("LAS (*.las);;LAZ (*.laz)");
    case ExportKind::LabelList:
      return AnnotationDocument::tr("Label list (*.labels *.txt)");
    case ExportKind::Report:
      return AnnotationDocument::tr(
        "HTML report (*.html);;JSON report (*.json);;CSV report (*.csv)");
  }
  return {};
}

QString exportSuffix(ExportKind kind)
{
  switch (kind)
  {
    case ExportKind::SptPly:
    case ExportKind::CloudComparePly:
      return QStringLiteral("ply");
    case ExportKind::Las:
      return QStringLiteral("las");
    case ExportKind::LabelList:
      return QStringLiteral("labels");
    case ExportKind::Report:
      return QStringLiteral("html");
  }
  return {};
}

JobRunner::Work makeExportJob(const AnnotationDocument& document,
                              ExportKind kind,
                              const QString& file)
{
  const auto& cloud = document.cloud();
  if (!cloud)
    throw Error(AnnotationDocument::tr("there is no cloud to export").toStdString());
  const std::filesystem::path path = file.toStdString();
  const std::size_t n = cloud->size();
  const ClassSchema schema = document.schema();
  // Built now, on the GUI thread, from the labels as they are: later strokes do not leak in.
  switch (kind)
  {
    case ExportKind::SptPly:
    case ExportKind::CloudComparePly:
    {
      const bool cc = kind == ExportKind::CloudComparePly;
      auto out = labelledCopy(*cloud,
                              cloud->labels(),
                              cc ? "scalar_intensity" : "intensity",
                              ScalarType::Float32,
                              cc ? "scalar_class" : "class");
      return [out, path](Progress* progress) -> JobRunner::Installer
      {
        writeCloud(*out, path, {}, progress);
        return {};
      };
    }
    case ExportKind::Las:
    {
      std::vector<std::uint8_t> codes(n);
      for (std::size_t i = 0; i < n; ++i)
        codes[i] = schema.lasCode(cloud->labels()[i]);
      auto out =
        labelledCopy(*cloud, codes.data(), "intensity", ScalarType::UInt16, "classification");
      return [out, path](Progress* progress) -> JobRunner::Installer
      {
        // LAS unless the name asks for LAZ (whatever else it ends in, the content is LAS).
        WriteOptions options;
        options.format =
          formatFromExtension(path) == CloudFormat::Laz ? CloudFormat::Laz : CloudFormat::Las;
        writeCloud(*out, path, options, progress);
        return {};
      };
    }
    case ExportKind::LabelList:
    {
      auto labels =
        std::make_shared<std::vector<std::uint8_t>>(cloud->labels(), cloud->labels() + n);
      return [labels, path](Progress* progress) -> JobRunner::Installer
      {
        std::string text;
        text.reserve(labels->size() * 4);
        char digits[4];
        for (std::size_t i = 0; i < labels->size(); ++i)
        {
          const auto end = std::to_chars(digits, digits + sizeof digits, (*labels)[i]).ptr;
          text.append(digits, end);
          text.push_back('\n');
          if ((i & 0xfffff) == 0)
            reportProgress(progress, 0.8 * static_cast<double>(i) / labels->size());
        }
        writeFileAtomically(path, text);
        return {};
      };
    }
    case ExportKind::Report:
    {
      if (!cloud->hasPrediction())
        throw Error(AnnotationDocument::tr("there is no prediction to evaluate (Jobs > Predict)")
                      .toStdString());
      auto report = std::make_shared<EvaluationReport>(schema);
      const std::string name = QFileInfo(document.source()).completeBaseName().toStdString();
      report->addCloud(
        name.empty() ? "cloud" : name,
        AnnotationDocument::tr("current labels of %1").arg(document.source()).toStdString(),
        AnnotationDocument::tr("model prediction").toStdString(),
        cloud->labels(),
        n,
        cloud->prediction(),
        n);
      return [report, path](Progress*) -> JobRunner::Installer
      {
        writeReport(*report, path);
        return {};
      };
    }
  }
  throw Error("unknown export");
}

} // namespace trestle::gui
