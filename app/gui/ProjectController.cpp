#include "ProjectController.h"

#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"
#include "core/labels/SuperpointIndex.h"
#include "core/partition/Partition.h"
#include "core/project/ProjectBlobs.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QtConcurrent/QtConcurrentRun>
#include <filesystem>
#include <unistd.h>

namespace trestle::gui
{
namespace
{
/// Project metadata key of the view's clip region (ClipRegion text form, world coordinates).
constexpr const char* kClipKey = "view.clip";

std::filesystem::path toPath(const QString& path)
{
  return std::filesystem::path(path.toStdString());
}

void removeDatabaseFiles(const std::filesystem::path& file)
{
  std::error_code ec;
  for (const char* suffix : { "", "-wal", "-shm", "-journal" })
    std::filesystem::remove(file.string() + suffix, ec);
}
} // namespace

ProjectController::ProjectController(AnnotationDocument* document, QObject* parent)
  : QObject(parent)
  , document_(document)
{
  connect(document_, &AnnotationDocument::labelsEdited, this, &ProjectController::onEdit);
  connect(
    document_, &AnnotationDocument::cloudChanged, this, &ProjectController::referenceLoadedCloud);
  connect(document_,
          &AnnotationDocument::partitionChanged,
          this,
          [this]
          {
            if (project_)
              setModified(true);
          });
  connect(document_,
          &AnnotationDocument::predictionChanged,
          this,
          [this]
          {
            if (project_)
              setModified(true);
          });
}

ProjectController::~ProjectController()
{
  cloudReference_.waitForFinished();
}

void ProjectController::referenceLoadedCloud()
{
  referencedSource_.clear();
  const QString source = document_->source();
  if (!document_->hasCloud() || !QFileInfo(source).isFile())
    return;
  referencedSource_ = source;
  const std::filesystem::path path = toPath(source);
  const std::uint64_t points = document_->cloud()->size();
  cloudReference_ = QtConcurrent::run([path, points] { return referenceCloud(path, points); });
}

QString ProjectController::projectPath() const
{
  return project_ ? QString::fromStdString(project_->path().string()) : QString();
}

void ProjectController::setModified(bool modified)
{
  if (modified == modified_)
    return;
  modified_ = modified;
  Q_EMIT modifiedChanged(modified_);
}

void ProjectController::onEdit(LabelHistory::Event event, const LabelEdit& edit)
{
  if (!project_)
    return;
  QElapsedTimer timer;
  timer.start();
  try
  {
    switch (event)
    {
      case LabelHistory::Event::Applied:
        project_->recordApplied(edit);
        break;
      case LabelHistory::Event::Undone:
        project_->recordUndone(edit.id);
        break;
      case LabelHistory::Event::Redone:
        project_->recordRedone(edit.id);
        break;
    }
  }
  catch (const std::exception& e)
  {
    Q_EMIT journalFailed(tr("The edit could not be written to %1: %2. It is kept in memory; save "
                            "the project elsewhere (File > Save Project As).")
                           .arg(projectPath(), QString::fromUtf8(e.what())));
    return;
  }
  lastJournalMs_ = timer.nsecsElapsed() / 1e6;
  maxJournalMs_ = std::max(maxJournalMs_, lastJournalMs_);
  Q_EMIT journaled(edit.id, lastJournalMs_);
}

void ProjectController::writeDocumentBlobs(ProjectFile& project) const
{
  const auto& cloud = document_->cloud();
  const auto& base = document_->baseLabels();
  project.storeBlob(blob::kBaseLabels, base.data(), base.size());
  if (document_->partition())
    storePartition(project, *document_->partition());
  if (cloud->hasPrediction())
  {
    project.storeBlob(blob::kPrediction, cloud->prediction(), cloud->size());
    storeFloats(project, blob::kSuperpointConfidence, document_->superpointConfidence());
  }
  project.setMetadata(kClipKey, clipState_);
  project.setMetadata("schema", document_->schema().name());
  project.setMetadata("trestle.version", QCoreApplication::applicationVersion().toStdString());
}

void ProjectController::setClipState(const std::string& text)
{
  if (text == clipState_)
    return;
  clipState_ = text;
  if (!project_)
    return;
  try
  {
    project_->setMetadata(kClipKey, clipState_);
  }
  catch (const std::exception& e)
  {
    Q_EMIT journalFailed(tr("The clip region could not be written to %1: %2.")
                           .arg(projectPath(), QString::fromUtf8(e.what())));
  }
}

void ProjectController::saveAs(const QString& path)
{
  if (!document_->hasCloud())
    throw Error(tr("there is no cloud to save").toStdString());
  const std::filesystem::path target = toPath(QFileInfo(path).absoluteFilePath());
  if (project_ && std::filesystem::path(project_->path()) == target)
  {
    save();
    return;
  }
  if (project_)
  {
    // The live project holds the journal already: bring its blobs up to date, then copy it.
    save();
    project_->saveCopyAs(target);
    project_ = std::make_unique<ProjectFile>(ProjectFile::open(target));
    Q_EMIT projectChanged();
    return;
  }
  const QString source = document_->source();
  if (!QFileInfo(source).isFile())
    throw Error(tr("the cloud \"%1\" is not a file; a project refers to its cloud by file, so "
                   "export the cloud first (File > Export) and open that file")
                  .arg(source)
                  .toStdString());
  CloudReference reference;
  if (referencedSource_ == source && !cloudReference_.isCanceled())
  {
    try
    {
      reference = cloudReference_.result(); // usually ready long before the first save
    }
    catch (...)
    {
      reference = referenceCloud(toPath(source), document_->cloud()->size());
    }
  }
  else
    reference = referenceCloud(toPath(source), document_->cloud()->size());
  std::filesystem::path scratch = target;
  scratch += ".saving-" + std::to_string(::getpid());
  removeDatabaseFiles(scratch);
  try
  {
    {
      ProjectFile project = ProjectFile::create(scratch, reference);
      writeDocumentBlobs(project);
      const LabelHistory* history = document_->history();
      project.writeHistory(history->edits(), history->appliedCount());
    } // closed: the WAL is folded into the file before it is renamed
    std::filesystem::rename(scratch, target);
  }
  catch (const std::exception& e)
  {
    removeDatabaseFiles(scratch);
    std::string why = e.what();
    throw FileError(target,
                    tr("the project was not saved (%1); any earlier file of that name "
                       "is unchanged")
                      .arg(QString::fromStdString(why))
                      .toStdString());
  }
  project_ = std::make_unique<ProjectFile>(ProjectFile::open(target));
  setModified(false);
  Q_EMIT projectChanged();
}

void ProjectController::save()
{
  if (!project_)
    throw Error(tr("the document has no project file yet; use Save Project As").toStdString());
  if (!modified_)
    return;
  writeDocumentBlobs(*project_);
  setModified(false);
}

void ProjectController::close()
{
  project_.reset();
  setModified(false);
  Q_EMIT projectChanged();
}

CloudReference ProjectController::peekCloud(const QString& projectPath)
{
  return ProjectFile::open(toPath(projectPath)).cloud();
}

LoadedProject ProjectController::read(const QString& projectPath,
                                      const QString& cloudOverride,
                                      Progress* progress)
{
  LoadedProject loaded;
  loaded.projectPath = QFileInfo(projectPath).absoluteFilePath();
  const ProjectFile project = ProjectFile::open(toPath(projectPath));
  const CloudReference& reference = project.cloud();
  const std::filesystem::path cloudFile =
    cloudOverride.isEmpty() ? reference.path : toPath(cloudOverride);
  loaded.cloudPath = QString::fromStdString(cloudFile.string());
  if (progress)
    progress->setStage(tr("Reading %1").arg(QFileInfo(loaded.cloudPath).fileName()).toStdString());
  ProgressSpan readProgress(progress, 0.0, 0.7);
  loaded.cloud = std::make_shared<PointCloud>(readCloud(cloudFile, {}, &readProgress));
  PointCloud& cloud = *loaded.cloud;
  if (cloud.size() != reference.pointCount)
    throw FileError(cloudFile,
                    "has " + std::to_string(cloud.size()) + " points; the project " +
                      project.path().filename().string() + " was made for " +
                      std::to_string(reference.pointCount));
  cloud.ensureLabels();
  if (!cloudOverride.isEmpty())
    loaded.relocatedCloud = referenceCloud(cloudFile, cloud.size());

  if (progress)
    progress->setStage(tr("Reading the project").toStdString());
  auto base = project.loadBlob(blob::kBaseLabels);
  if (base && base->size() != cloud.size())
    throw FileError(project.path(), "its labels are for another number of points");
  loaded.baseLabels = base
                        ? std::move(*base)
                        : std::vector<std::uint8_t>(cloud.labels(), cloud.labels() + cloud.size());
  reportProgress(progress, 0.75);
  if (auto partition = loadPartition(project))
  {
    if (partition->cloudPointCount != cloud.size())
      throw FileError(project.path(), "its partition is for another number of points");
    loaded.partition = std::make_shared<Partition>(std::move(*partition));
    loaded.index = std::make_shared<SuperpointIndex>(*loaded.partition);
  }
  reportProgress(progress, 0.9);
  if (auto prediction = project.loadBlob(blob::kPrediction))
  {
    if (prediction->size() != cloud.size())
      throw FileError(project.path(), "its prediction is for another number of points");
    PredictionData data;
    data.pointClass = std::move(*prediction);
    if (auto confidence = loadFloats(project, blob::kSuperpointConfidence);
        confidence && loaded.index && confidence->size() == loaded.index->superpointCount(1))
    {
      data.superpointConfidence = std::move(*confidence);
      data.pointConfidence.resize(cloud.size());
      for (std::size_t i = 0; i < cloud.size(); ++i)
        data.pointConfidence[i] =
          data.superpointConfidence[loaded.index->superpointOf(static_cast<std::uint32_t>(i), 1)];
    }
    loaded.prediction = std::move(data);
  }
  loaded.clipState = project.metadata(kClipKey).value_or(std::string());
  auto [edits, applied] = project.loadHistory();
  loaded.edits = std::move(edits);
  loaded.applied = applied;
  reportProgress(progress, 1.0);
  return loaded;
}

void ProjectController::install(LoadedProject loaded)
{
  project_.reset();
  document_->setCloud(loaded.cloud, loaded.cloudPath);
  if (loaded.partition)
    document_->setPartition(loaded.partition, loaded.index);
  if (loaded.prediction)
    document_->setPrediction(std::move(*loaded.prediction));
  document_->restoreHistory(std::move(loaded.baseLabels), std::move(loaded.edits), loaded.applied);
  project_ = std::make_unique<ProjectFile>(ProjectFile::open(toPath(loaded.projectPath)));
  clipState_ = loaded.clipState;
  if (loaded.relocatedCloud)
    project_->setCloud(*loaded.relocatedCloud);
  setModified(false);
  Q_EMIT projectChanged();
}

} // namespace trestle::gui
