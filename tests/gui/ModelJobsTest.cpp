// Predict and Fine-tune from the window, on worker threads. The plumbing is tested with a fresh
// (untrained) model written to a temporary file, so it runs everywhere; the shipped model is
// tested when it exists and skipped, saying so, when it does not.

#include "AnnotationJobs.h"
#include "ReviewPanel.h"
#include "WindowFixture.h"
#include "core/cloud/ClassSchema.h"
#include "core/cloud/PointCloud.h"
#include "core/labels/SuperpointIndex.h"
#include "core/model/SuperpointTransformer.h"
#include "widgets/CloudView.h"
#include "widgets/ColorMode.h"

#include <QAction>
#include <QDir>
#include <QSettings>
#include <cstdlib>
#include <iostream>

namespace trestle
{
namespace
{
using testing::WindowFixture;

class ModelJobsTest : public WindowFixture
{
protected:
  void TearDown() override
  {
    if (hadModelVariable_)
      qputenv("TRESTLE_MODEL", savedModelVariable_);
    else
      qunsetenv("TRESTLE_MODEL");
    WindowFixture::TearDown();
  }

  /// Points TRESTLE_MODEL at a fresh model for the bridge schema.
  void useFreshModel()
  {
    hadModelVariable_ = qEnvironmentVariableIsSet("TRESTLE_MODEL");
    savedModelVariable_ = qgetenv("TRESTLE_MODEL");
    const QString file = dir_.filePath("fresh.tmodel");
    SuperpointTransformer(ClassSchema::bridge4(), {}, 11).save(file.toStdString());
    qputenv("TRESTLE_MODEL", file.toLocal8Bit());
  }

  /// Opens `file` (default: a 30 k-point synthetic toy bridge) and partitions it from the window.
  void openAndPartition(const QString& file = QString())
  {
    QSettings().setValue("jobs/partitionThreads", 1);
    ASSERT_TRUE(openAndWait(file.isEmpty() ? writeSyntheticPly("bridge.ply", 30'000) : file));
    ASSERT_TRUE(window_->runPartition());
    ASSERT_TRUE(waitForJob());
    ASSERT_TRUE(document()->hasPartition());
  }

  bool hadModelVariable_ = false;
  QByteArray savedModelVariable_;
};

TEST_F(ModelJobsTest, PredictFillsPredictionConfidenceAndTheReviewPanel)
{
  useFreshModel();
  ASSERT_NO_FATAL_FAILURE(openAndPartition());
  EXPECT_TRUE(window_->action("actionPredict")->isEnabled());
  ASSERT_TRUE(window_->runPredict());
  EXPECT_TRUE(document()->isLocked()) << "strokes wait for the prediction";
  ASSERT_TRUE(waitForJob());
  const PointCloud& cloud = *document()->cloud();
  ASSERT_TRUE(cloud.hasPrediction());
  const auto& confidence = document()->superpointConfidence();
  ASSERT_EQ(confidence.size(), document()->index()->superpointCount(1));
  for (float c : confidence)
    ASSERT_TRUE(c >= 0.25f - 1e-6f && c <= 1.0f) << "arg-max probability of 4 classes";
  // Every point carries its level-1 superpoint's class and confidence.
  const auto& index = *document()->index();
  const Column* column = cloud.findColumn("confidence");
  ASSERT_TRUE(column);
  for (std::uint32_t i = 0; i < cloud.size(); i += 997)
    EXPECT_EQ(column->as<float>()[i], confidence[index.superpointOf(i, 1)]);
  EXPECT_TRUE(window_->cloudView()->isColorModeAvailable(widgets::ColorMode::Prediction));
  EXPECT_TRUE(window_->cloudView()->isColorModeAvailable(widgets::ColorMode::Confidence));
  EXPECT_TRUE(window_->reviewPanel()->statistics().hasPrediction());
  EXPECT_TRUE(window_->action("actionExportReport")->isEnabled());
  // The whole window with the review panel, for people to look at (fonts vary: no baseline).
  window_->cloudView()->setMinimumSize(0, 0);
  window_->cloudView()->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
  window_->resize(1200, 760);
  QTest::keyClick(window_.get(), Qt::Key_6, Qt::ControlModifier); // colour by error
  QTest::qWait(200);
  window_->cloudView()->renderImage();
  QDir().mkpath(TRESTLE_BINARY_DIR "/tests/gui/images");
  EXPECT_TRUE(window_->grab().save(TRESTLE_BINARY_DIR "/tests/gui/images/session-window.png"));
  // N flies to the least confident superpoint.
  const auto least = std::min_element(confidence.begin(), confidence.end()) - confidence.begin();
  EXPECT_EQ(window_->reviewPanel()->nextUncertain(),
            std::optional<std::uint32_t>(static_cast<std::uint32_t>(least)));
}

TEST_F(ModelJobsTest, FineTuneTrainsOnTheCurrentLabelsAndPredictsAgain)
{
  useFreshModel();
  QSettings().setValue("jobs/fineTuneEpochs", 2);
  ASSERT_NO_FATAL_FAILURE(openAndPartition());
  ASSERT_TRUE(window_->runPredict());
  ASSERT_TRUE(waitForJob());
  const std::vector<float> before = document()->superpointConfidence();
  ASSERT_TRUE(window_->runTrain());
  ASSERT_TRUE(waitForJob());
  ASSERT_TRUE(document()->tunedModel());
  EXPECT_NE(document()->superpointConfidence(), before) << "the tuned model predicts anew";
  // The next prediction uses the tuned model, not the file.
  const std::vector<float> tuned = document()->superpointConfidence();
  ASSERT_TRUE(window_->runPredict());
  ASSERT_TRUE(waitForJob());
  EXPECT_EQ(document()->superpointConfidence(), tuned);
}

TEST_F(ModelJobsTest, ShippedModelPredictsTheDemoBridge)
{
  if (qEnvironmentVariableIsSet("TRESTLE_MODEL") || !gui::findModelFile())
    GTEST_SKIP() << "no shipped model (models/bridge-spt.tmodel under the data folders)";
  // The labelled demo bridge (simulated UAV LiDAR, 429 k points): a cloud like the model's
  // training data, unlike the toy bridge, which has no terrain or realistic sampling. The window
  // partitions it with the default recipe, the model's own, then predicts.
  ASSERT_NO_FATAL_FAILURE(
    openAndPartition(QStringLiteral(TRESTLE_SOURCE_DIR "/resources/demo/demo-bridge.ply")));
  ASSERT_TRUE(window_->runPredict());
  ASSERT_TRUE(waitForJob());
  const auto accuracy = window_->reviewPanel()->statistics().accuracy();
  ASSERT_TRUE(accuracy.has_value());
  std::cout << "[ figure ] shipped model accuracy on the demo bridge: " << *accuracy << "\n";
  // Background alone is 63 % of this cloud; trestle-cli infer + eval measured 81.4 % with the
  // shipped model (docs/model.md). The window must predict on the same partition recipe, so it
  // lands near that figure, well above labelling everything background.
  EXPECT_GT(*accuracy, 0.75) << "well above labelling everything background";
}

TEST_F(ModelJobsTest, PredictWithoutAModelSaysWhereToPutOne)
{
  hadModelVariable_ = qEnvironmentVariableIsSet("TRESTLE_MODEL");
  savedModelVariable_ = qgetenv("TRESTLE_MODEL");
  if (gui::findModelFile() && !hadModelVariable_)
    GTEST_SKIP() << "a shipped model exists; this test is about its absence";
  qunsetenv("TRESTLE_MODEL");
  ASSERT_NO_FATAL_FAILURE(openAndPartition());
  EXPECT_FALSE(window_->action("actionPredict")->isEnabled());
  EXPECT_FALSE(window_->runPredict());
  QMessageBox* box = dialog("jobErrorDialog");
  ASSERT_TRUE(box);
  EXPECT_TRUE(box->informativeText().contains("TRESTLE_MODEL"));
}

} // namespace
} // namespace trestle
