#pragma once
// File > Export: the corrected labels in the forms other tools read (core/io/LabelExport.h, the
// service `trestle-cli export` calls too), and the IoU report of the prediction against the
// current labels (.html, .json or .csv).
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
