#include "ExportActions.h"

#include "AnnotationDocument.h"
#include "core/cloud/PointCloud.h"
#include "core/eval/EvaluationReport.h"
#include "core/eval/ReportWriters.h"
#include "core/io/LabelExport.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <QFileInfo>

namespace trestle::gui
{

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
  const auto labelExport = [&](LabelFormat format) -> JobRunner::Work
  {
    auto job = std::make_shared<LabelExport>(*cloud, cloud->labels(), schema, format);
    return [job, path](Progress* progress) -> JobRunner::Installer
    {
      job->write(path, progress);
      return {};
    };
  };
  switch (kind)
  {
    case ExportKind::SptPly:
      return labelExport(LabelFormat::SptPly);
    case ExportKind::CloudComparePly:
      return labelExport(LabelFormat::CloudComparePly);
    case ExportKind::Las:
      return labelExport(LabelFormat::Las);
    case ExportKind::LabelList:
      return labelExport(LabelFormat::LabelList);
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
