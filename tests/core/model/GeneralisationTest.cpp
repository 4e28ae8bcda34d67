// The inputs that must mean the same on every sensor (feature version 2), the augmentations
// that stand in for other sensors, old model files, and the calibration of the confidence.

#include "SyntheticPartition.h"

#include "core/model/Calibration.h"
#include "core/model/PartitionEvaluation.h"
#include "core/model/TrainingCrop.h"
#include "core/model/SceneFeatures.h"
#include "core/model/SuperpointTransformer.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace trestle
{
namespace
{

TEST(FeatureVersion, SizesCountVoxelsAndLevel2HasNoCloudPosition)
{
  test::SyntheticScene scene = test::makeToyBridge(2);
  const SceneFeatures v2 = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const SceneFeatures v1 = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0, {}, 0, 1);
  const LevelInputs& l1 = v2.level1;
  for (std::uint32_t p = 0; p < l1.count; ++p)
  {
    const double voxels = static_cast<double>(v2.voxelOffsets[p + 1] - v2.voxelOffsets[p]);
    EXPECT_NEAR(l1.logSize[p], std::log1p(voxels), 1e-5);
    EXPECT_NEAR(v1.level1.logSize[p], std::log1p(scene.partition.levels[0].pointCount[p]), 1e-5);
  }
  bool anyOffset = false;
  for (std::uint32_t q = 0; q < v2.level2.count; ++q)
    for (int k = 5; k < 8; ++k)
    {
      EXPECT_EQ(v2.level2.features[q * kSuperpointInputCount + k], 0.0f);
      anyOffset = anyOffset || v1.level2.features[q * kSuperpointInputCount + k] != 0.0f;
    }
  EXPECT_TRUE(anyOffset) << "version 1 keeps the cloud-relative offsets";
  // Ten times the raw points in every voxel (a denser sensor) changes nothing in version 2.
  for (auto& n : scene.partition.voxels.pointCount)
    n *= 10;
  for (auto& n : scene.partition.levels[0].pointCount)
    n *= 10;
  for (auto& n : scene.partition.levels[1].pointCount)
    n *= 10;
  const SceneFeatures denser = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  EXPECT_EQ(denser.level1.features, v2.level1.features);
  EXPECT_EQ(denser.level2.features, v2.level2.features);
  EXPECT_EQ(denser.level1.edgeFeatures, v2.level1.edgeFeatures);
}

TEST(Augmentation, MirrorFlipsYAndIntensityChangesStayInRange)
{
  const test::SyntheticScene scene = test::makeToyBridge(1);
  for (float& i : const_cast<Partition&>(scene.partition).voxels.intensity)
    i = 0.25f;
  Augmentation mirror;
  mirror.mirror = true;
  const SceneFeatures plain = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const SceneFeatures flipped = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0, mirror);
  std::vector<std::uint32_t> ids(plain.voxelOrder.begin(), plain.voxelOrder.begin() + 40);
  std::vector<float> a(ids.size() * kVoxelInputCount), b(a.size());
  assembleVoxelInputs(scene.partition, plain, ids.data(), ids.size(), a.data());
  assembleVoxelInputs(scene.partition, flipped, ids.data(), ids.size(), b.data());
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    EXPECT_FLOAT_EQ(b[i * kVoxelInputCount + 6], a[i * kVoxelInputCount + 6]);
    EXPECT_FLOAT_EQ(b[i * kVoxelInputCount + 7], -a[i * kVoxelInputCount + 7]);
  }
  for (std::size_t e = 0; e < plain.level1.edgeCount(); ++e)
    EXPECT_FLOAT_EQ(flipped.level1.edgeFeatures[e * kEdgeInputCount + 1],
      -plain.level1.edgeFeatures[e * kEdgeInputCount + 1]);

  Augmentation remap;
  remap.remapIntensity = 12345;
  const SceneFeatures remapped = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0, remap);
  assembleVoxelInputs(scene.partition, remapped, ids.data(), ids.size(), b.data());
  const float mapped = b[0];
  EXPECT_GE(mapped, 0.0f);
  EXPECT_LE(mapped, 1.0f);
  EXPECT_NE(mapped, 0.25f);
  for (std::size_t i = 0; i < ids.size(); ++i) // one map: equal inputs, equal outputs
    EXPECT_FLOAT_EQ(b[i * kVoxelInputCount], mapped);
}

TEST(FeatureVersion, OldModelFilesStillLoadAndNewOnesRecordTheirVersion)
{
  const auto file = std::filesystem::temp_directory_path() / "trestle-model-v1.tmodel";
  ModelConfig old = test::smallModelConfig();
  old.featureVersion = 1;
  SuperpointTransformer(ClassSchema::bridge4(), old).save(file);
  {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(bytes.find("\"log_size\""), std::string::npos);
    EXPECT_EQ(bytes.find("\"log_voxels\""), std::string::npos);
  }
  SuperpointTransformer loaded = SuperpointTransformer::load(file);
  EXPECT_EQ(loaded.config().featureVersion, 1);
  const test::SyntheticScene scene = test::makeToyBridge(3);
  EXPECT_NO_THROW(loaded.predict(scene.partition));

  old.featureVersion = kFeatureVersion;
  SuperpointTransformer fresh(ClassSchema::bridge4(), old);
  fresh.setTemperature(1.7);
  fresh.save(file);
  const SuperpointTransformer again = SuperpointTransformer::load(file);
  EXPECT_EQ(again.config().featureVersion, kFeatureVersion);
  EXPECT_DOUBLE_EQ(again.config().temperature, 1.7);
  EXPECT_THROW(fresh.setTemperature(0.0), Error);
  std::filesystem::remove(file);
}

TEST(TrainingCrop, CompactionKeepsLabelsSizesAndRadiiOfEverySuperpoint)
{
  const test::SyntheticScene scene = test::makeToyBridge(4, 0.25);
  Partition compact = scene.partition;
  compactForTraining(compact, 3);
  EXPECT_LT(compact.voxels.count, scene.partition.voxels.count);
  EXPECT_TRUE(compact.voxels.pointToVoxel.empty());
  EXPECT_NO_THROW(validatePartition(compact));
  const SceneFeatures full = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const SceneFeatures small = assembleScene(compact, ClassSchema::bridge4(), 10.0);
  EXPECT_EQ(small.level1.labelHistogram, full.level1.labelHistogram);
  EXPECT_EQ(small.level2.labelHistogram, full.level2.labelHistogram);
  EXPECT_EQ(small.level1.logSize, full.level1.logSize);
  EXPECT_EQ(small.level1.radius, full.level1.radius);
  for (std::uint32_t s = 0; s < small.level1.count; ++s)
    EXPECT_LE(small.voxelOffsets[s + 1] - small.voxelOffsets[s], 3);
  // A prediction scores the same on both.
  SuperpointPrediction prediction;
  prediction.classCount = 4;
  for (std::uint32_t s = 0; s < full.level1.count; ++s)
    prediction.classId.push_back(static_cast<std::uint8_t>(s % 4));
  const ConfusionMatrix a = evaluateOnPartition(scene.partition, prediction, ClassSchema::bridge4());
  const ConfusionMatrix b = evaluateOnPartition(compact, prediction, ClassSchema::bridge4());
  for (int t = 0; t < 4; ++t)
    for (int p = 0; p < 4; ++p)
      EXPECT_EQ(a.count(t, p), b.count(t, p)) << t << " " << p;
}

TEST(Calibration, TemperatureCoolsAnOverconfidentModel)
{
  // 1,000 superpoints of 10 points each, all predicted at 0.98 for class 0; 70 % of them are
  // class 0. Calibrated, the confidence must fall towards 0.7 and the error with it.
  CalibrationData data;
  data.classCount = 4;
  for (int s = 0; s < 1000; ++s)
  {
    const float p[4] = { 0.98f, 0.01f, 0.005f, 0.005f };
    data.probabilities.insert(data.probabilities.end(), p, p + 4);
    float counts[4] = { 0, 0, 0, 0 };
    counts[s % 10 < 7 ? 0 : 1] = 10;
    data.labelled.insert(data.labelled.end(), counts, counts + 4);
  }
  const TemperatureFit fit = fitTemperature(data);
  EXPECT_GT(fit.temperature, 1.5);
  EXPECT_NEAR(fit.eceBefore, 0.28, 1e-3);
  EXPECT_LT(fit.eceAfter, 0.05);
  EXPECT_LT(fit.nllAfter, fit.nllBefore);
  const Reliability r = reliabilityAt(data, fit.temperature);
  EXPECT_DOUBLE_EQ(r.totalWeight(), 10000.0);

  CalibrationData empty;
  empty.classCount = 4;
  EXPECT_THROW(fitTemperature(empty), Error);
}

} // namespace
} // namespace trestle
