#pragma once
// What the user is annotating: the cloud, its superpoint partition and index, the label history
// (undo/redo), the model's prediction and confidence, and the base labels the history started
// from. One per window. Every label change goes through the history, whose single observer is
// this document: it re-emits each event as labelsEdited() so the project journal, the review
// statistics and the view all hear about the same change in the same order.
//
// While a job runs the document is locked: paint(), undo() and redo() refuse (return null) and
// the caller shows lockReason(), so no stroke is ever half-applied or silently lost.

#include "core/cloud/ClassSchema.h"
#include "core/labels/LabelHistory.h"

#include <QObject>
#include <QString>
#include <cstdint>
#include <memory>
#include <vector>

namespace trestle
{
class PointCloud;
struct Partition;
class SuperpointIndex;
class SuperpointTransformer;
} // namespace trestle

namespace trestle::gui
{

/// A prediction for every raw point, with the level-1 figures it came from.
struct PredictionData
{
  std::vector<std::uint8_t> pointClass;
  std::vector<float> pointConfidence;
  std::vector<float> superpointConfidence; ///< per level-1 superpoint
};

class AnnotationDocument : public QObject
{
  Q_OBJECT

public:
  explicit AnnotationDocument(QObject* parent = nullptr);
  ~AnnotationDocument() override;

  /// Starts a new document on `cloud` (a label column is added when it has none); the cloud's
  /// labels become the base labels. Drops partition, prediction and history.
  void setCloud(std::shared_ptr<PointCloud> cloud, const QString& source);
  void clear();
  bool hasCloud() const { return cloud_ != nullptr; }
  const std::shared_ptr<PointCloud>& cloud() const { return cloud_; }
  /// The file the cloud came from (or a description for in-memory clouds).
  const QString& source() const { return source_; }
  const ClassSchema& schema() const { return schema_; }
  /// Labels as they were before the first edit of the history.
  const std::vector<std::uint8_t>& baseLabels() const { return baseLabels_; }

  void setPartition(std::shared_ptr<Partition> partition, std::shared_ptr<SuperpointIndex> index);
  const std::shared_ptr<Partition>& partition() const { return partition_; }
  const std::shared_ptr<SuperpointIndex>& index() const { return index_; }
  bool hasPartition() const { return partition_ != nullptr; }

  /// Installs a prediction (sizes must match the cloud / level 1); writes the cloud's
  /// prediction column and its `confidence` column (what the view's confidence mode shows).
  void setPrediction(PredictionData prediction);
  bool hasPrediction() const;
  const std::vector<float>& pointConfidence() const { return prediction_.pointConfidence; }
  const std::vector<float>& superpointConfidence() const
  {
    return prediction_.superpointConfidence;
  }
  /// A model fine-tuned in this session (Train), used by later predictions; may be null.
  void setTunedModel(std::shared_ptr<SuperpointTransformer> model);
  const std::shared_ptr<SuperpointTransformer>& tunedModel() const { return tunedModel_; }

  LabelHistory* history() const { return history_.get(); }
  /// Paints like a brush stroke; null when nothing changed or the document is locked.
  const LabelEdit* paint(std::vector<std::uint32_t> points, std::uint8_t newClass, int level);
  /// Paints whole superpoints of `level` (>= 1; level 0 = raw point ids).
  const LabelEdit* paintSuperpoints(int level,
                                    const std::vector<std::uint32_t>& superpoints,
                                    std::uint8_t newClass);
  const LabelEdit* undo();
  const LabelEdit* redo();
  /// Installs a history read from a project: `base` labels, then the applied edits replayed.
  void restoreHistory(std::vector<std::uint8_t> base,
                      std::vector<LabelEdit> edits,
                      std::size_t applied);

  void setLocked(bool locked, const QString& reason = {});
  bool isLocked() const { return locked_; }
  const QString& lockReason() const { return lockReason_; }

Q_SIGNALS:
  /// Before the cloud, partition or history is replaced: drop pointers to them now.
  void aboutToReplace();
  void cloudChanged();
  void partitionChanged();
  void predictionChanged();
  /// Every applied, undone and redone edit, as it happens (synchronous).
  void labelsEdited(trestle::LabelHistory::Event event, const trestle::LabelEdit& edit);
  /// The history was replaced wholesale (project opened).
  void historyRestored();
  /// An edit made through paint(), undo() or redo() here rather than by the brush (which shows
  /// its own edits): the view must recolour its points.
  void editedDirectly(const trestle::LabelEdit& edit);
  void lockChanged(bool locked, const QString& reason);
  /// A paint, undo or redo was refused because the document is locked.
  void editRefused(const QString& reason);

private:
  void makeHistory();

  ClassSchema schema_;
  std::shared_ptr<PointCloud> cloud_;
  QString source_;
  std::vector<std::uint8_t> baseLabels_;
  std::shared_ptr<Partition> partition_;
  std::shared_ptr<SuperpointIndex> index_;
  PredictionData prediction_;
  std::shared_ptr<SuperpointTransformer> tunedModel_;
  std::unique_ptr<LabelHistory> history_;
  bool locked_ = false;
  QString lockReason_;
};

} // namespace trestle::gui
