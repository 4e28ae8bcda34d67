#include "AnnotationDocument.h"

#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "core/model/SuperpointTransformer.h"
#include "core/partition/Partition.h"
#include "core/project/ProjectFile.h"
#include "core/util/Error.h"

#include <algorithm>
#include <cstring>

namespace trestle::gui
{

AnnotationDocument::AnnotationDocument(QObject* parent)
  : QObject(parent)
  , schema_(ClassSchema::bridge4())
{
  qRegisterMetaType<trestle::LabelHistory::Event>("trestle::LabelHistory::Event");
}

AnnotationDocument::~AnnotationDocument() = default;

void AnnotationDocument::setCloud(std::shared_ptr<PointCloud> cloud, const QString& source)
{
  Q_EMIT aboutToReplace();
  cloud_ = std::move(cloud);
  source_ = source;
  partition_.reset();
  index_.reset();
  prediction_ = {};
  tunedModel_.reset();
  baseLabels_.clear();
  if (cloud_)
  {
    cloud_->ensureLabels();
    baseLabels_.assign(cloud_->labels(), cloud_->labels() + cloud_->size());
    if (cloud_->hasPrediction())
    {
      prediction_.pointClass.assign(cloud_->prediction(), cloud_->prediction() + cloud_->size());
    }
  }
  makeHistory();
  Q_EMIT cloudChanged();
  Q_EMIT partitionChanged();
  Q_EMIT predictionChanged();
}

void AnnotationDocument::clear()
{
  setCloud(nullptr, {});
}

void AnnotationDocument::makeHistory()
{
  history_.reset();
  if (!cloud_)
    return;
  history_ = std::make_unique<LabelHistory>(cloud_->labels(), cloud_->size());
  history_->setObserver([this](LabelHistory::Event event, const LabelEdit& edit)
                        { Q_EMIT labelsEdited(event, edit); });
}

void AnnotationDocument::setPartition(std::shared_ptr<Partition> partition,
                                      std::shared_ptr<SuperpointIndex> index)
{
  if (partition && cloud_ && partition->cloudPointCount != cloud_->size())
    throw Error(tr("the partition is of a cloud of %1 points, this one has %2")
                  .arg(partition->cloudPointCount)
                  .arg(cloud_->size())
                  .toStdString());
  Q_EMIT aboutToReplace();
  partition_ = std::move(partition);
  index_ = std::move(index);
  // Confidence belongs to the superpoints of the partition the prediction was made on.
  if (!index_ || prediction_.superpointConfidence.size() != index_->superpointCount(1))
  {
    prediction_.superpointConfidence.clear();
    prediction_.pointConfidence.clear();
  }
  Q_EMIT partitionChanged();
}

void AnnotationDocument::setPrediction(PredictionData prediction)
{
  if (!cloud_ || prediction.pointClass.size() != cloud_->size() ||
      (!prediction.pointConfidence.empty() && prediction.pointConfidence.size() != cloud_->size()))
    throw Error(tr("the prediction does not match the cloud").toStdString());
  prediction_ = std::move(prediction);
  std::memcpy(cloud_->allocatePrediction(), prediction_.pointClass.data(), cloud_->size());
  if (!prediction_.pointConfidence.empty())
  {
    Column* column = cloud_->findColumn("confidence");
    if (!column || column->type() != ScalarType::Float32)
    {
      if (column)
        cloud_->takeColumn("confidence");
      column = &cloud_->addColumn("confidence", ScalarType::Float32);
    }
    std::memcpy(column->data(), prediction_.pointConfidence.data(), cloud_->size() * sizeof(float));
  }
  Q_EMIT predictionChanged();
}

bool AnnotationDocument::hasPrediction() const
{
  return cloud_ && cloud_->hasPrediction();
}

void AnnotationDocument::setTunedModel(std::shared_ptr<SuperpointTransformer> model)
{
  tunedModel_ = std::move(model);
}

const LabelEdit* AnnotationDocument::paint(std::vector<std::uint32_t> points,
                                           std::uint8_t newClass,
                                           int level)
{
  if (!history_)
    return nullptr;
  if (locked_)
  {
    Q_EMIT editRefused(lockReason_);
    return nullptr;
  }
  const LabelEdit* edit = history_->paint(std::move(points), newClass, level);
  if (edit)
    Q_EMIT editedDirectly(*edit);
  return edit;
}

const LabelEdit* AnnotationDocument::paintSuperpoints(int level,
                                                      const std::vector<std::uint32_t>& superpoints,
                                                      std::uint8_t newClass)
{
  if (level <= 0 || !index_)
    return paint(superpoints, newClass, 0);
  return paint(index_->expand(level, superpoints), newClass, level);
}

const LabelEdit* AnnotationDocument::undo()
{
  if (!history_)
    return nullptr;
  if (locked_)
  {
    Q_EMIT editRefused(lockReason_);
    return nullptr;
  }
  const LabelEdit* edit = history_->undo();
  if (edit)
    Q_EMIT editedDirectly(*edit);
  return edit;
}

const LabelEdit* AnnotationDocument::redo()
{
  if (!history_)
    return nullptr;
  if (locked_)
  {
    Q_EMIT editRefused(lockReason_);
    return nullptr;
  }
  const LabelEdit* edit = history_->redo();
  if (edit)
    Q_EMIT editedDirectly(*edit);
  return edit;
}

void AnnotationDocument::restoreHistory(std::vector<std::uint8_t> base,
                                        std::vector<LabelEdit> edits,
                                        std::size_t applied)
{
  if (!cloud_ || base.size() != cloud_->size())
    throw Error(tr("the project's labels do not match the cloud").toStdString());
  for (const LabelEdit& edit : edits)
    if (!edit.points.empty() && edit.points.back() >= cloud_->size())
      throw Error(tr("edit %1 names points the cloud does not have").arg(edit.id).toStdString());
  Q_EMIT aboutToReplace();
  baseLabels_ = std::move(base);
  std::memcpy(cloud_->labels(), baseLabels_.data(), baseLabels_.size());
  replayHistory(cloud_->labels(), cloud_->size(), edits, applied);
  makeHistory();
  history_->restore(std::move(edits), applied);
  Q_EMIT historyRestored();
}

void AnnotationDocument::setLocked(bool locked, const QString& reason)
{
  if (locked == locked_ && reason == lockReason_)
    return;
  locked_ = locked;
  lockReason_ = locked ? reason : QString();
  Q_EMIT lockChanged(locked_, lockReason_);
}

} // namespace trestle::gui
