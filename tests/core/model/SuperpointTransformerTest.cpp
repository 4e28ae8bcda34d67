#include "SyntheticPartition.h"

#include "core/model/ModelTrainer.h"
#include "core/model/SceneFeatures.h"
#include "core/model/SuperpointTransformer.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace trestle
{
namespace
{

/// The tests' small network with 16-wide point and transformer features.
ModelConfig tinyConfig()
{
  ModelConfig c = test::smallModelConfig();
  c.pointHidden = c.pointDim = c.dim = 16;
  return c;
}

std::filesystem::path tempFile(const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path() / "trestle-model-test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

double pointAccuracy(const test::SyntheticScene& scene, const SuperpointPrediction& prediction)
{
  std::vector<std::uint8_t> predicted(scene.pointLabels.size());
  applyPrediction(scene.partition, prediction, predicted.data(), nullptr);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < predicted.size(); ++i)
    hits += predicted[i] == scene.pointLabels[i];
  return static_cast<double>(hits) / static_cast<double>(predicted.size());
}

// Tiny graphs: one thread is fastest, and the machine's cores are shared with other jobs.
const bool kOneThread = []
{
  setModelThreadCount(1);
  return true;
}();

TEST(SuperpointTransformer, DefaultNetworkHasAboutTwoHundredThousandParameters)
{
  const SuperpointTransformer model(ClassSchema::bridge4());
  const std::size_t n = model.parameterCount();
  EXPECT_GT(n, 150'000u);
  EXPECT_LT(n, 250'000u);
  EXPECT_EQ(model.flatParameters().size(), n);
  std::printf("default model parameters: %zu\n", n);
}

TEST(SuperpointTransformer, TinyModelOverfitsATinyScene)
{
  const test::SyntheticScene scene = test::makeToyBridge(1);
  SuperpointTransformer model(ClassSchema::bridge4(), tinyConfig(), 3);
  TrainingOptions options;
  options.epochs = 80;
  options.learningRate = 1e-2;
  options.finalLearningRate = 1e-3;
  options.augment = false;
  options.seed = 3;
  ModelTrainer trainer(model, options);
  EpochStats last;
  const EpochStats first = trainer.trainEpoch({ &scene.partition });
  for (int e = 1; e < options.epochs; ++e)
  {
    last = trainer.trainEpoch({ &scene.partition });
    if (e % 10 == 0 && std::getenv("TRESTLE_TRACE_TRAINING"))
      std::printf("epoch %d loss %.4f l1 %.4f acc %.4f\n", e, last.loss, last.level1Loss,
        last.level1Accuracy);
  }
  EXPECT_LT(last.level1Loss, 0.05) << "first epoch loss " << first.level1Loss;
  EXPECT_LT(last.loss, first.loss);
  EXPECT_DOUBLE_EQ(last.level1Accuracy, 1.0);
  EXPECT_DOUBLE_EQ(pointAccuracy(scene, model.predict(scene.partition)), 1.0);
}

TEST(SuperpointTransformer, SaveLoadPredictIsBitIdentical)
{
  const test::SyntheticScene scene = test::makeToyBridge(2);
  SuperpointTransformer model(ClassSchema::bridge4(), tinyConfig(), 4);
  TrainingOptions options;
  options.epochs = 5;
  ModelTrainer trainer(model, options);
  for (int e = 0; e < options.epochs; ++e)
    trainer.trainEpoch({ &scene.partition });
  model.setTrainingManifestJson(R"({"clouds":["toy"],"epochs":5})");
  model.setValidationMetricsJson(R"({"miou":0.5})");
  const auto file = tempFile("roundtrip.tmdl");
  model.save(file);
  const SuperpointTransformer loaded = SuperpointTransformer::load(file, &ClassSchema::bridge4());
  EXPECT_EQ(loaded.flatParameters(), model.flatParameters());
  EXPECT_EQ(loaded.config().dim, 16);
  EXPECT_NE(loaded.trainingManifestJson().find("toy"), std::string::npos);
  EXPECT_NE(loaded.validationMetricsJson().find("0.5"), std::string::npos);
  const SuperpointPrediction a = model.predict(scene.partition);
  const SuperpointPrediction b = loaded.predict(scene.partition);
  ASSERT_EQ(a.probabilities.size(), b.probabilities.size());
  EXPECT_EQ(0, std::memcmp(a.probabilities.data(), b.probabilities.data(),
                 a.probabilities.size() * sizeof(float)));
  EXPECT_EQ(a.classId, b.classId);
  // Without a required schema the file's own schema comes back.
  const SuperpointTransformer own = SuperpointTransformer::load(file);
  EXPECT_EQ(own.schema().fingerprint(), ClassSchema::bridge4().fingerprint());
  std::filesystem::remove(file);
}

TEST(SuperpointTransformer, SameSeedTrainsTheSameWeights)
{
  const test::SyntheticScene a = test::makeToyBridge(5);
  const test::SyntheticScene b = test::makeToyBridge(6);
  auto train = [&](std::uint64_t seed)
  {
    SuperpointTransformer model(ClassSchema::bridge4(), tinyConfig(), seed);
    TrainingOptions options;
    options.epochs = 3;
    options.seed = seed;
    ModelTrainer trainer(model, options); // augmentation and voxel sampling on
    for (int e = 0; e < options.epochs; ++e)
      trainer.trainEpoch({ &a.partition, &b.partition });
    return model.flatParameters();
  };
  const std::vector<float> first = train(11);
  EXPECT_EQ(first, train(11));
  EXPECT_NE(first, train(12));
}

TEST(SuperpointTransformer, LoadRefusesAnotherSchema)
{
  const auto file = tempFile("schema.tmdl");
  SuperpointTransformer(ClassSchema::bridge4(), tinyConfig()).save(file);
  const ClassSchema other = ClassSchema::fromJson(
    R"({"schema":"rail-3","version":1,"classes":[{"id":0,"name":"ground"},{"id":1,"name":"rail"},{"id":2,"name":"mast"}]})");
  try
  {
    SuperpointTransformer::load(file, &other);
    FAIL() << "expected a refusal";
  }
  catch (const FileError& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("bridge-4class"), std::string::npos) << what;
    EXPECT_NE(what.find("rail-3"), std::string::npos) << what;
  }
  std::filesystem::remove(file);
}

TEST(SuperpointTransformer, LoadRefusesTruncatedCorruptedAndForeignFiles)
{
  const auto file = tempFile("bad.tmdl");
  SuperpointTransformer(ClassSchema::bridge4(), tinyConfig()).save(file);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& content)
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  };
  auto expectRefusal = [&](const std::string& content, const std::string& words)
  {
    write(content);
    try
    {
      SuperpointTransformer::load(file);
      ADD_FAILURE() << "accepted a bad file (" << words << ")";
    }
    catch (const FileError& e)
    {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expectRefusal(bytes.substr(0, bytes.size() - 100), "truncated");
  expectRefusal(bytes.substr(0, 40), "truncated");
  std::string flipped = bytes;
  flipped[flipped.size() - 7] ^= 0x5a;
  expectRefusal(flipped, "checksum");
  std::string badHeader = bytes;
  badHeader[30] = '\x01';
  expectRefusal(badHeader, "corrupted");
  expectRefusal("ply\nformat binary_little_endian 1.0\nend_header\n", "not a Trestle model");
  std::filesystem::remove(file);
  EXPECT_THROW(SuperpointTransformer::load(file), FileError); // missing file
}

TEST(SuperpointTransformer, PredictRefusesAPartitionWithOneLevel)
{
  test::SyntheticScene scene = test::makeToyBridge(1);
  scene.partition.levels.pop_back();
  const SuperpointTransformer model(ClassSchema::bridge4(), tinyConfig());
  try
  {
    model.predict(scene.partition);
    FAIL() << "expected an error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("two superpoint levels"), std::string::npos) << e.what();
  }
  Partition empty;
  EXPECT_THROW(model.predict(empty), Error);
}

TEST(SceneFeatures, EdgesAreBothDirectionsPlusSelfSortedBySource)
{
  const test::SyntheticScene scene = test::makeToyBridge(1);
  const SceneFeatures f = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const auto& g = scene.partition.levels[0].graph;
  EXPECT_EQ(f.level1.edgeCount(), 2 * g.edgeCount() + f.level1.count);
  ASSERT_EQ(f.level1.edgeOffsets.size(), f.level1.count + 1u);
  for (std::uint32_t s = 0; s < f.level1.count; ++s)
  {
    bool self = false;
    for (std::int64_t e = f.level1.edgeOffsets[s]; e < f.level1.edgeOffsets[s + 1]; ++e)
    {
      EXPECT_EQ(f.level1.edgeSource[e], s);
      self = self || f.level1.edgeTarget[e] == s;
    }
    EXPECT_TRUE(self) << "superpoint " << s << " has no self edge";
  }
  // Label histograms add up to the labelled points.
  double total = 0;
  for (float n : f.level2.labelHistogram)
    total += n;
  EXPECT_DOUBLE_EQ(total, static_cast<double>(scene.pointLabels.size()));
}

TEST(SceneFeatures, RotationTurnsOffsetsButKeepsEverythingElse)
{
  const test::SyntheticScene scene = test::makeToyBridge(1);
  Augmentation quarter;
  quarter.rotation = 1.5707963267948966;
  const SceneFeatures plain = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const SceneFeatures turned = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0, quarter);
  std::vector<std::uint32_t> ids(plain.voxelOrder.begin(), plain.voxelOrder.begin() + 50);
  std::vector<float> a(ids.size() * kVoxelInputCount), b(a.size());
  assembleVoxelInputs(scene.partition, plain, ids.data(), ids.size(), a.data());
  assembleVoxelInputs(scene.partition, turned, ids.data(), ids.size(), b.data());
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    const float* x = &a[i * kVoxelInputCount];
    const float* y = &b[i * kVoxelInputCount];
    for (int k : { 0, 1, 2, 3, 4, 5, 8, 9 })
      EXPECT_FLOAT_EQ(x[k], y[k]);
    EXPECT_NEAR(y[6], -x[7], 1e-5); // (x, y) -> (-y, x)
    EXPECT_NEAR(y[7], x[6], 1e-5);
  }
}

} // namespace
} // namespace trestle
