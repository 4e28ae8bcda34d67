#include "core/eval/OracleAnnotator.h"

#include "SyntheticScenes.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

using namespace trestle;

namespace
{

struct Scene
{
  PointCloud cloud;
  Partition partition;
  std::vector<std::uint8_t> truth;
};

const Scene& bridge()
{
  static const Scene scene = []
  {
    Scene s;
    s.cloud = scenes::bridgeScene(0, 60);
    PartitionParameters p;
    p.voxelSize = 0.1;
    s.partition = computePartition(s.cloud, p);
    s.truth.assign(s.cloud.labels(), s.cloud.labels() + s.cloud.size());
    return s;
  }();
  return scene;
}

double accuracyOf(const std::vector<std::uint8_t>& labels, const std::vector<std::uint8_t>& truth)
{
  std::size_t right = 0;
  for (std::size_t i = 0; i < truth.size(); ++i)
    right += labels[i] == truth[i];
  return double(right) / double(truth.size());
}

} // namespace

TEST(OracleAnnotator, ReachesTheTargetFromNothing)
{
  const Scene& s = bridge();
  std::vector<std::uint8_t> labels; // no prediction: everything unlabelled
  const OracleResult r = runOracleAnnotator(s.partition, s.truth.data(), s.truth.size(), labels);
  EXPECT_EQ(r.startAccuracy, 0.0);
  EXPECT_TRUE(r.reachedTarget);
  EXPECT_GE(r.finalAccuracy, 0.99);
  // The labels it reports are the labels it left.
  EXPECT_DOUBLE_EQ(accuracyOf(labels, s.truth), r.finalAccuracy);
  ASSERT_EQ(r.log.size(), r.strokes);
  std::size_t perLevel = 0;
  for (std::size_t n : r.strokesPerLevel)
    perLevel += n;
  EXPECT_EQ(perLevel, r.strokes);
  for (const OracleStrokeRecord& k : r.log)
    EXPECT_GT(k.fixed, k.broken);
  // Four classes on a handful of spans: whole superpoints of the coarse levels do most of it,
  // far fewer strokes than superpoints at level 1.
  EXPECT_GE(r.strokes, 4u);
  EXPECT_LT(r.strokes, s.partition.levels[0].count / 4);
  EXPECT_GT(r.strokesPerLevel[3] + r.strokesPerLevel[2], 0u);
}

TEST(OracleAnnotator, PerfectPredictionNeedsNoStroke)
{
  const Scene& s = bridge();
  std::vector<std::uint8_t> labels = s.truth;
  const OracleResult r = runOracleAnnotator(s.partition, s.truth.data(), s.truth.size(), labels);
  EXPECT_EQ(r.strokes, 0u);
  EXPECT_TRUE(r.reachedTarget);
  EXPECT_EQ(r.startAccuracy, 1.0);
  EXPECT_EQ(labels, s.truth);
}

TEST(OracleAnnotator, OneWrongSuperpointIsOneStroke)
{
  // A prediction that is right except for one whole level-2 superpoint given another class.
  const Scene& s = bridge();
  const PartitionLevel& l1 = s.partition.levels[0];
  const PartitionLevel& l2 = s.partition.levels[1];
  std::vector<std::uint32_t> points(l2.count, 0);
  for (std::size_t i = 0; i < s.truth.size(); ++i)
    ++points[l2.parent[l1.parent[s.partition.voxels.pointToVoxel[i]]]];
  const std::uint32_t big =
    std::uint32_t(std::max_element(points.begin(), points.end()) - points.begin());
  std::vector<std::uint8_t> labels = s.truth;
  std::size_t flipped = 0;
  for (std::size_t i = 0; i < s.truth.size(); ++i)
    if (l2.parent[l1.parent[s.partition.voxels.pointToVoxel[i]]] == big)
    {
      labels[i] = std::uint8_t((s.truth[i] + 1) % 4);
      ++flipped;
    }
  ASSERT_GT(flipped, s.truth.size() / 100); // enough to fall below 99 %
  OracleSettings settings;
  settings.targetAccuracy = 0.999;
  const OracleResult r =
    runOracleAnnotator(s.partition, s.truth.data(), s.truth.size(), labels, settings);
  EXPECT_TRUE(r.reachedTarget);
  ASSERT_GE(r.strokes, 1u);
  EXPECT_GE(r.log.front().fixed, flipped * 9 / 10);
  EXPECT_LE(r.strokes, 3u);
}

TEST(OracleAnnotator, RefusesMismatchedSizes)
{
  const Scene& s = bridge();
  std::vector<std::uint8_t> labels(10, 0);
  EXPECT_THROW(runOracleAnnotator(s.partition, s.truth.data(), s.truth.size(), labels), Error);
  std::vector<std::uint8_t> none;
  EXPECT_THROW(runOracleAnnotator(s.partition, s.truth.data(), 5, none), Error);
}
