#pragma once
// File > Export: the corrected labels in the forms other tools read, and the IoU report.
//
// - Labelled PLY for the SPT tooling: binary little-endian `x y z intensity class`.
// - Labelled PLY for CloudCompare: the same with `scalar_intensity scalar_class`, because
//   CloudCompare 2.11 imports a PLY property as a scalar field only under a `scalar_` name
//   (measured, see ARCHITECTURE.md).
// - LAS with the classification field holding the schema's LAS codes.
// - A plain label list: one class id per line, in point order.
// - The IoU report of the prediction against the current labels (.html, .json or .csv).
//
// Each export builds what it writes from a snapshot taken on the GUI thread and writes on a
// worker (JobRunner), atomically (temporary file + rename), so a failed export leaves no file.

#include "JobRunner.h"

#include <QString>

namespace trestle::gui
{

class AnnotationDocument;

enum class ExportKind
{
  SptPly,
  CloudComparePly,
  Las,
  LabelList,
  Report
};

/// The work of one export to `file`. Throws Error when the document cannot give it (no cloud;
/// no prediction for a report).
JobRunner::Work makeExportJob(const AnnotationDocument& document,
                              ExportKind kind,
                              const QString& file);

/// File dialog filter and default suffix of an export.
QString exportFilter(ExportKind kind);
QString exportSuffix(ExportKind kind);

} // namespace trestle::gui
