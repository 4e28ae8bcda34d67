#include "AnnotationJobs.h"

#include "AnnotationDocument.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "core/model/CloudSegmentation.h"
#include "core/model/ModelTrainer.h"
#include "core/model/SuperpointTransformer.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/util/DataPaths.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <QDir>
#include <QtGlobal>
#include <QThread>
#include <algorithm>
#include <cstdlib>

namespace trestle::gui
{
namespace
{
/// Runs the model on the partition and spreads level-1 results onto the raw points.
PredictionData predictPoints(const SuperpointTransformer& model,
                             const Partition& partition,
                             Progress* progress)
{
  const SuperpointPrediction prediction = model.predict(partition, progress);
  PredictionData data;
  data.pointClass.resize(partition.cloudPointCount);
  data.pointConfidence.resize(partition.cloudPointCount);
  applyPrediction(partition, prediction, data.pointClass.data(), data.pointConfidence.data());
  data.superpointConfidence = prediction.confidence;
  return data;
}

/// Recounts the voxels' label histograms from `labels` (by class id, as VoxelGrid does), so
/// training sees the labels as the user has corrected them.
void recountLabelHistogram(Partition& partition,
                           const std::vector<std::uint8_t>& labels,
                           const ClassSchema& schema)
{
  VoxelSet& voxels = partition.voxels;
  int classCount = 0;
  for (const ClassInfo& c : schema.classes())
    classCount = std::max(classCount, c.id + 1);
  const std::size_t bins = static_cast<std::size_t>(classCount) + 1;
  voxels.classCount = classCount;
  voxels.labelHistogram.assign(voxels.count * bins, 0);
  for (std::size_t p = 0; p < labels.size(); ++p)
    ++voxels.labelHistogram[voxels.pointToVoxel[p] * bins + voxels.histogramBin(labels[p])];
}
} // namespace

std::optional<QString> findModelFile()
{
  if (const auto found = trestle::findModelFile())
    return QString::fromStdString(found->string());
  return std::nullopt;
}

int jobThreadCount()
{
  return std::max(1, QThread::idealThreadCount() - 1);
}

JobRunner::Work makePartitionJob(AnnotationDocument& document,
                                 const std::optional<QString>& model,
                                 int threads)
{
  std::shared_ptr<PointCloud> cloud = document.cloud();
  if (!cloud)
    throw Error(AnnotationDocument::tr("there is no cloud to partition").toStdString());
  AnnotationDocument* target = &document;
  const std::optional<QString> modelFile = model;
  return [cloud, target, modelFile, threads](Progress* progress) -> JobRunner::Installer
  {
    PartitionParameters parameters;
    if (modelFile)
    {
      // A model only understands superpoints cut the way its training data was cut.
      const SuperpointTransformer trained = SuperpointTransformer::load(modelFile->toStdString());
      if (!trained.partitionParametersJson().empty())
        parameters = partitionParametersFromJson(trained.partitionParametersJson());
    }
    parameters.threads = threads > 0 ? threads : jobThreadCount();
    auto partition = std::make_shared<Partition>(computePartition(*cloud, parameters, progress));
    throwIfCancelled(progress);
    auto index = std::make_shared<SuperpointIndex>(*partition);
    return [target, cloud, partition, index]
    {
      if (target->cloud() != cloud)
        throw Error(AnnotationDocument::tr("another cloud was opened meanwhile").toStdString());
      target->setPartition(partition, index);
    };
  };
}

JobRunner::Work makePredictJob(AnnotationDocument& document, const QString& model)
{
  std::shared_ptr<Partition> partition = document.partition();
  if (!partition)
    throw Error(
      AnnotationDocument::tr("partition the cloud first (Jobs > Partition)").toStdString());
  std::shared_ptr<SuperpointTransformer> tuned = document.tunedModel();
  std::shared_ptr<PointCloud> cloud = document.cloud();
  AnnotationDocument* target = &document;
  const ClassSchema schema = document.schema();
  return [=](Progress* progress) -> JobRunner::Installer
  {
    setModelThreadCount(jobThreadCount());
    std::shared_ptr<const SuperpointTransformer> network = tuned;
    if (!network)
      network = std::make_shared<SuperpointTransformer>(
        SuperpointTransformer::load(model.toStdString(), &schema));
    // The brush and the prediction share this partition; a model trained on another recipe
    // still predicts, less well, and says so.
    const std::string differences =
      partitionRecipeDifferences(partition->parameters, modelPartitionParameters(*network));
    if (!differences.empty())
      qWarning("Predict: the model was trained on superpoints cut another way (%s); "
               "predictions may be poorer. Retrain it on the default partition.",
               differences.c_str());
    auto data = std::make_shared<PredictionData>(predictPoints(*network, *partition, progress));
    return [target, cloud, partition, data]
    {
      if (target->cloud() != cloud || target->partition() != partition)
        throw Error(
          AnnotationDocument::tr("the cloud or its partition changed meanwhile").toStdString());
      target->setPrediction(std::move(*data));
    };
  };
}

JobRunner::Work makeTrainJob(AnnotationDocument& document, const QString& model, int epochs)
{
  std::shared_ptr<Partition> partition = document.partition();
  std::shared_ptr<PointCloud> cloud = document.cloud();
  if (!partition || !cloud)
    throw Error(
      AnnotationDocument::tr("partition the cloud first (Jobs > Partition)").toStdString());
  // A snapshot: the worker trains on the labels as they are now.
  auto labels =
    std::make_shared<std::vector<std::uint8_t>>(cloud->labels(), cloud->labels() + cloud->size());
  std::shared_ptr<SuperpointTransformer> tuned = document.tunedModel();
  AnnotationDocument* target = &document;
  const ClassSchema schema = document.schema();
  return [=](Progress* progress) -> JobRunner::Installer
  {
    setModelThreadCount(jobThreadCount());
    // The histogram is only read by training and partition reports, never by the GUI thread.
    recountLabelHistogram(*partition, *labels, schema);
    auto network = tuned ? tuned
                         : std::make_shared<SuperpointTransformer>(
                             SuperpointTransformer::load(model.toStdString(), &schema));
    TrainingOptions options;
    options.epochs = epochs;
    // Fine-tuning: a tenth of the from-scratch learning rate keeps what the model knew.
    options.learningRate /= 10;
    options.finalLearningRate /= 10;
    ModelTrainer trainer(*network, options);
    const std::vector<const Partition*> clouds{ partition.get() };
    for (int epoch = 0; epoch < epochs; ++epoch)
    {
      if (progress)
        progress->setStage(AnnotationDocument::tr("Training epoch %1 of %2")
                             .arg(epoch + 1)
                             .arg(epochs)
                             .toStdString());
      ProgressSpan span(progress, 0.8 * epoch / epochs, 0.8 * (epoch + 1) / epochs);
      trainer.trainEpoch(clouds, &span);
    }
    if (progress)
      progress->setStage(AnnotationDocument::tr("Predicting").toStdString());
    ProgressSpan predictSpan(progress, 0.8, 1.0);
    auto data = std::make_shared<PredictionData>(predictPoints(*network, *partition, &predictSpan));
    return [target, cloud, partition, data, network]
    {
      if (target->cloud() != cloud || target->partition() != partition)
        throw Error(
          AnnotationDocument::tr("the cloud or its partition changed meanwhile").toStdString());
      target->setTunedModel(network);
      target->setPrediction(std::move(*data));
    };
  };
}

} // namespace trestle::gui
