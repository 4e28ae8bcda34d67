// What training and prediction feed the network: crops, the per-superpoint voxel sample, the
// neighbour cap, class weights; and the model-file fields that make prediction repeat them.

#include "SyntheticPartition.h"

#include "core/model/ModelTrainer.h"
#include "core/model/SceneFeatures.h"
#include "core/model/SuperpointTransformer.h"
#include "core/model/TrainingCrop.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace trestle
{
namespace
{

ModelConfig smallConfig() { return test::smallModelConfig(); }

const bool kOneThread = []
{
  setModelThreadCount(1);
  return true;
}();

TEST(TrainingCrop, KeepsWholeLevel2SuperpointsAndStaysConsistent)
{
  const test::SyntheticScene scene = test::makeToyBridge(3);
  const Partition& full = scene.partition;
  const PartitionLevel& l2 = full.levels[1];
  const double x = l2.centroid[0], y = l2.centroid[1], radius = 6.0;
  const Partition crop = cropPartition(full, x, y, radius);
  EXPECT_NO_THROW(validatePartition(crop));
  std::uint32_t inside = 0;
  std::uint64_t points = 0;
  for (std::uint32_t q = 0; q < l2.count; ++q)
  {
    const double dx = l2.centroid[3 * q] - x, dy = l2.centroid[3 * q + 1] - y;
    if (dx * dx + dy * dy <= radius * radius)
    {
      ++inside;
      points += l2.pointCount[q];
    }
  }
  ASSERT_GT(inside, 0u);
  ASSERT_LT(inside, l2.count) << "the radius should cut the toy bridge";
  EXPECT_EQ(crop.levels[1].count, inside);
  // Whole superpoints: the crop's voxels carry exactly the points of the kept level-2 ones.
  std::uint64_t voxelPoints = 0;
  for (std::uint32_t n : crop.voxels.pointCount)
    voxelPoints += n;
  EXPECT_EQ(voxelPoints, points);
  // Every kept graph edge joins kept superpoints, and none is lost between kept ones.
  std::size_t expectedEdges = 0;
  std::set<std::uint32_t> kept1;
  const PartitionLevel& l1 = full.levels[0];
  for (std::uint32_t p = 0; p < l1.count; ++p)
  {
    const std::uint32_t q = l2.parent[p];
    const double dx = l2.centroid[3 * q] - x, dy = l2.centroid[3 * q + 1] - y;
    if (dx * dx + dy * dy <= radius * radius)
      kept1.insert(p);
  }
  for (std::size_t e = 0; e < l1.graph.edgeCount(); ++e)
    expectedEdges += kept1.count(l1.graph.source[e]) && kept1.count(l1.graph.target[e]);
  EXPECT_EQ(crop.levels[0].graph.edgeCount(), expectedEdges);
  EXPECT_EQ(crop.levels[0].count, kept1.size());
  // Label histograms travel with their voxels.
  const SceneFeatures f = assembleScene(crop, ClassSchema::bridge4(), 10.0);
  double labelled = 0;
  for (float n : f.level1.labelHistogram)
    labelled += n;
  EXPECT_DOUBLE_EQ(labelled, static_cast<double>(points));
}

TEST(SceneFeatures, SpreadSampleTakesAtMostCapVoxelsOfEachSuperpoint)
{
  const test::SyntheticScene scene = test::makeToyBridge(4, 0.25);
  const SceneFeatures f = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const int cap = 5;
  const std::vector<std::uint32_t> sample = spreadVoxelSample(f, cap);
  EXPECT_EQ(sample, spreadVoxelSample(f, cap)); // deterministic
  std::map<std::uint32_t, std::size_t> perSuperpoint;
  std::size_t expected = 0;
  for (std::uint32_t s = 0; s < f.level1.count; ++s)
    expected += std::min<std::int64_t>(cap, f.voxelOffsets[s + 1] - f.voxelOffsets[s]);
  EXPECT_EQ(sample.size(), expected);
  const auto& parent = scene.partition.levels[0].parent;
  std::uint32_t previous = 0;
  for (std::uint32_t v : sample)
  {
    EXPECT_GE(parent[v], previous) << "sample not grouped by superpoint";
    previous = parent[v];
    ++perSuperpoint[parent[v]];
  }
  for (const auto& [s, n] : perSuperpoint)
    EXPECT_LE(n, static_cast<std::size_t>(cap)) << "superpoint " << s;
  std::set<std::uint32_t> distinct(sample.begin(), sample.end());
  EXPECT_EQ(distinct.size(), sample.size());
  EXPECT_EQ(spreadVoxelSample(f, 0), f.voxelOrder);
}

TEST(SceneFeatures, NeighbourCapKeepsTheSelfEdgeAndTheNearest)
{
  const test::SyntheticScene scene = test::makeToyBridge(2);
  const SceneFeatures all = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0);
  const int cap = 2;
  const SceneFeatures capped = assembleScene(scene.partition, ClassSchema::bridge4(), 10.0, {}, cap);
  const LevelInputs& a = all.level1;
  const LevelInputs& c = capped.level1;
  ASSERT_EQ(c.edgeOffsets.size(), a.edgeOffsets.size());
  EXPECT_LT(c.edgeCount(), a.edgeCount());
  auto dist = [&](std::int64_t s, std::int64_t t)
  {
    double d = 0;
    for (int k = 0; k < 3; ++k)
      d += (a.centroid[3 * t + k] - a.centroid[3 * s + k]) * (a.centroid[3 * t + k] - a.centroid[3 * s + k]);
    return d;
  };
  for (std::uint32_t s = 0; s < c.count; ++s)
  {
    const std::int64_t b = c.edgeOffsets[s], e = c.edgeOffsets[s + 1];
    const std::int64_t others = a.edgeOffsets[s + 1] - a.edgeOffsets[s] - 1;
    ASSERT_EQ(e - b, 1 + std::min<std::int64_t>(cap, others)) << "superpoint " << s;
    EXPECT_EQ(c.edgeTarget[b], s) << "self edge first";
    // No dropped neighbour is nearer than a kept one.
    double farthestKept = 0;
    for (std::int64_t i = b + 1; i < e; ++i)
      farthestKept = std::max(farthestKept, dist(s, c.edgeTarget[i]));
    std::set<std::int64_t> kept(c.edgeTarget.begin() + b, c.edgeTarget.begin() + e);
    for (std::int64_t i = a.edgeOffsets[s]; i < a.edgeOffsets[s + 1]; ++i)
      if (!kept.count(a.edgeTarget[i]))
      {
        EXPECT_GE(dist(s, a.edgeTarget[i]), farthestKept - 1e-9);
      }
  }
}

TEST(ModelTrainer, BalancedWeightsFavourRareClassesAndAverageToOne)
{
  const test::SyntheticScene scene = test::makeToyBridge(1);
  SuperpointTransformer model(ClassSchema::bridge4(), smallConfig(), 1);
  TrainingOptions options;
  options.epochs = 1;
  ModelTrainer trainer(model, options);
  trainer.trainEpoch({ &scene.partition });
  const std::vector<double>& w = trainer.classWeights();
  ASSERT_EQ(w.size(), 4u);
  std::vector<double> count(4, 0.0);
  for (std::uint8_t label : scene.pointLabels)
    if (label < 4)
      ++count[label];
  const double total = count[0] + count[1] + count[2] + count[3];
  double mean = 0;
  for (int k = 0; k < 4; ++k)
    mean += count[k] / total * w[k];
  EXPECT_NEAR(mean, 1.0, 1e-9);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b)
      if (count[a] > 0 && count[b] > 0 && count[a] < count[b])
      {
        EXPECT_GT(w[a], w[b]) << a << " is rarer than " << b;
      }

  options.balanceClasses = false;
  SuperpointTransformer plain(ClassSchema::bridge4(), smallConfig(), 1);
  ModelTrainer unweighted(plain, options);
  unweighted.trainEpoch({ &scene.partition });
  EXPECT_EQ(unweighted.classWeights(), std::vector<double>(4, 1.0));
}

TEST(ModelTrainer, CropTrainingIsDeterministicAndLearns)
{
  const test::SyntheticScene scene = test::makeToyBridge(7);
  auto train = [&](std::uint64_t seed, EpochStats* last)
  {
    SuperpointTransformer model(ClassSchema::bridge4(), smallConfig(), seed);
    TrainingOptions options;
    options.epochs = 20;
    options.learningRate = 1e-2;
    options.seed = seed;
    options.cropRadius = 6.0;
    options.cropsPerCloud = 3;
    ModelTrainer trainer(model, options);
    EpochStats first = trainer.trainEpoch({ &scene.partition });
    for (int e = 1; e < options.epochs; ++e)
      *last = trainer.trainEpoch({ &scene.partition });
    EXPECT_LT(last->loss, first.loss);
    return model.flatParameters();
  };
  EpochStats a, b;
  EXPECT_EQ(train(5, &a), train(5, &b));
  EXPECT_EQ(a.loss, b.loss);
}

TEST(SuperpointTransformer, ModelFileKeepsTheSamplingAndNeighbourSettings)
{
  const auto file = std::filesystem::temp_directory_path() / "trestle-model-settings.tmodel";
  ModelConfig config = smallConfig();
  config.voxelsPerSuperpoint = 7;
  config.maxNeighbours = 5;
  SuperpointTransformer(ClassSchema::bridge4(), config).save(file);
  const SuperpointTransformer loaded = SuperpointTransformer::load(file);
  EXPECT_EQ(loaded.config().voxelsPerSuperpoint, 7);
  EXPECT_EQ(loaded.config().maxNeighbours, 5);
  std::filesystem::remove(file);
}

TEST(SuperpointTransformer, LoadRefusesAModelForOtherInputFeatures)
{
  const auto file = std::filesystem::temp_directory_path() / "trestle-model-features.tmodel";
  SuperpointTransformer(ClassSchema::bridge4(), smallConfig()).save(file);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Same length, so the header stays well-formed: only the feature list differs.
  const auto at = bytes.find("\"verticality\"");
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, 13, "\"reflectance\"");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  try
  {
    SuperpointTransformer::load(file);
    ADD_FAILURE() << "accepted a model for other input features";
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("input features"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

} // namespace
} // namespace trestle
