#pragma once
// The long operations of an annotation session as JobRunner work: partition the cloud, predict
// with the model, fine-tune the model on the current labels and predict again. Each captures
// what it reads when it is created (on the GUI thread) and installs its result into the document
// on the GUI thread; the document is locked while one runs, so the worker reads labels and
// positions nobody is changing.

#include "JobRunner.h"

#include <QString>
#include <optional>

namespace trestle::gui
{

class AnnotationDocument;

/// The model the window uses, by the rule every front end shares (trestle::findModelFile in
/// core/util/DataPaths.h; --model sets $TRESTLE_MODEL). Nullopt when there is none.
std::optional<QString> findModelFile();

/// Threads a job may use: all cores but one, so the GUI thread always has a core.
int jobThreadCount();

/// `threads` 0 = jobThreadCount(). Cut pursuit's result depends on the thread count, so tests
/// and reproducible sessions fix it (setting jobs/partitionThreads).
JobRunner::Work makePartitionJob(AnnotationDocument& document,
                                 const std::optional<QString>& model,
                                 int threads = 0);
JobRunner::Work makePredictJob(AnnotationDocument& document, const QString& model);
/// Fine-tunes (the session's tuned model, or a fresh copy of `model`) for `epochs` on the current
/// labels, then predicts with it.
JobRunner::Work makeTrainJob(AnnotationDocument& document, const QString& model, int epochs);

} // namespace trestle::gui
