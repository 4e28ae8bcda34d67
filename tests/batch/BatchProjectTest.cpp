// A bridge's project as the batch writes it opens with the window's own project loader
// (ProjectController::read, what File > Open Project and `trestle FILE.trestle` use): the
// partition, the prediction and its confidence are there, the labels are the cloud's own, the
// journal is empty. Runs on the shipped demo bridge with the shipped model; no display needed.

#include "ProjectController.h"

#include "core/batch/BridgeJob.h"
#include "core/cloud/PointCloud.h"
#include "core/io/CloudIO.h"
#include "core/model/SuperpointTransformer.h"
#include "core/partition/Partition.h"
#include "core/util/Hash.h"

#include <QCoreApplication>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace trestle;
namespace fs = std::filesystem;

TEST(BatchProject, OpensWithTheWindowsProjectLoader)
{
  const fs::path source = fs::path(TRESTLE_SOURCE_DIR) / "resources";
  const fs::path dir = fs::temp_directory_path() / ("trestle-batch-project-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  batch::BridgeEntry entry;
  entry.name = "demo";
  entry.cloud = source / "demo" / "demo-bridge.ply";
  entry.truth = "class";
  entry.truthIsColumn = true;
  const fs::path modelFile = source / "models" / "bridge-spt.tmodel";
  setModelThreadCount(1);
  const SuperpointTransformer model = SuperpointTransformer::load(modelFile, &ClassSchema::bridge4());
  batch::BridgeRunOptions options;
  options.outDir = dir;
  options.modelChecksum = fileChecksum(modelFile);
  const batch::BridgeResult result = batch::runBridge(entry, model, options);
  ASSERT_TRUE(result.ok()) << result.error;
  const batch::BridgePaths paths = batch::bridgePaths(dir, "demo");

  const gui::LoadedProject loaded =
    gui::ProjectController::read(QString::fromStdString(paths.project.string()), {}, nullptr);
  const PointCloud original = readCloud(entry.cloud);
  const PointCloud predicted = readCloud(paths.prediction);
  ASSERT_EQ(loaded.cloud->size(), original.size());
  ASSERT_TRUE(loaded.partition);
  EXPECT_EQ(loaded.partition->levels.at(0).count, result.stats.superpoints);
  ASSERT_TRUE(loaded.prediction);
  ASSERT_TRUE(predicted.hasPrediction());
  EXPECT_TRUE(std::equal(loaded.prediction->pointClass.begin(), loaded.prediction->pointClass.end(),
    predicted.prediction()));
  EXPECT_EQ(loaded.prediction->superpointConfidence.size(), result.stats.superpoints);
  ASSERT_EQ(loaded.prediction->pointConfidence.size(), original.size());
  const float* confidence = predicted.findColumn("confidence")->as<float>();
  EXPECT_TRUE(std::equal(loaded.prediction->pointConfidence.begin(),
    loaded.prediction->pointConfidence.end(), confidence));
  ASSERT_TRUE(original.hasLabels());
  EXPECT_TRUE(std::equal(loaded.baseLabels.begin(), loaded.baseLabels.end(), original.labels()));
  EXPECT_TRUE(loaded.edits.empty());
  EXPECT_TRUE(result.stats.hasTruth);
  EXPECT_TRUE(fs::exists(paths.iouHtml));
  fs::remove_all(dir);
}

int main(int argc, char** argv)
{
  QCoreApplication app(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
