#include "core/eval/ConfusionMatrix.h"
#include "core/eval/EvaluationReport.h"
#include "core/eval/SegmentationMetrics.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace trestle
{
namespace
{

/// Appends `n` points of (truth, prediction) to the two arrays.
void addPairs(std::vector<std::uint8_t>& truth, std::vector<std::uint8_t>& pred, int t, int p,
  int n)
{
  for (int i = 0; i < n; ++i)
  {
    truth.push_back(static_cast<std::uint8_t>(t));
    pred.push_back(static_cast<std::uint8_t>(p));
  }
}

// Hand-computed matrix (rows truth, columns prediction), bridge4 schema:
//        p0 p1 p2 p3
//   t0 :  5  1  0  0
//   t1 :  0  3  1  0
//   t2 :  1  0  4  0     + 1 point of truth 2 predicted 255 (outside the schema)
//   t3 :  0  0  0  2
// and 3 ignored points: two of truth 255, one of truth 7 (not a class of the schema).
struct HandScene
{
  std::vector<std::uint8_t> truth, pred;
  HandScene()
  {
    addPairs(truth, pred, 0, 0, 5);
    addPairs(truth, pred, 0, 1, 1);
    addPairs(truth, pred, 1, 1, 3);
    addPairs(truth, pred, 1, 2, 1);
    addPairs(truth, pred, 2, 0, 1);
    addPairs(truth, pred, 2, 2, 4);
    addPairs(truth, pred, 2, 255, 1);
    addPairs(truth, pred, 3, 3, 2);
    addPairs(truth, pred, 255, 0, 1);
    addPairs(truth, pred, 255, 2, 1);
    addPairs(truth, pred, 7, 1, 1);
  }
};

TEST(ConfusionMatrix, CountsEqualTheHandComputedMatrix)
{
  HandScene s;
  ConfusionMatrix m(ClassSchema::bridge4());
  m.add(s.truth.data(), s.pred.data(), s.truth.size());
  const std::uint64_t expected[4][4] = { { 5, 1, 0, 0 }, { 0, 3, 1, 0 }, { 1, 0, 4, 0 },
    { 0, 0, 0, 2 } };
  for (int t = 0; t < 4; ++t)
    for (int p = 0; p < 4; ++p)
      EXPECT_EQ(m.count(t, p), expected[t][p]) << "truth " << t << " pred " << p;
  EXPECT_EQ(m.invalidPredictions(2), 1u);
  EXPECT_EQ(m.invalidPredictions(0), 0u);
  EXPECT_EQ(m.evaluatedPoints(), 18u);
  EXPECT_EQ(m.ignoredPoints(), 3u);
  EXPECT_EQ(m.ignoredByTruthId()[255], 2u);
  EXPECT_EQ(m.ignoredByTruthId()[7], 1u);
  EXPECT_EQ(m.totalPoints(), s.truth.size());
}

TEST(SegmentationMetrics, FiguresEqualTheHandComputedValues)
{
  HandScene s;
  ConfusionMatrix m(ClassSchema::bridge4());
  m.add(s.truth.data(), s.pred.data(), s.truth.size());
  const SegmentationMetrics r = SegmentationMetrics::fromMatrix(m);
  ASSERT_EQ(r.classes.size(), 4u);
  // background: TP 5, FP 1 (a superstructure point), FN 1.
  EXPECT_EQ(r.classes[0].truePositives, 5u);
  EXPECT_EQ(r.classes[0].falsePositives, 1u);
  EXPECT_EQ(r.classes[0].falseNegatives, 1u);
  EXPECT_DOUBLE_EQ(*r.classes[0].iou, 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(*r.classes[0].precision, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(*r.classes[0].recall, 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(*r.classes[1].iou, 3.0 / 5.0);
  // superstructure: the point predicted outside the schema is a false negative.
  EXPECT_EQ(r.classes[2].falseNegatives, 2u);
  EXPECT_EQ(r.classes[2].truthPoints, 6u);
  EXPECT_DOUBLE_EQ(*r.classes[2].iou, 4.0 / 7.0);
  EXPECT_DOUBLE_EQ(*r.classes[2].precision, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(*r.classes[2].recall, 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(*r.classes[3].iou, 1.0);
  EXPECT_EQ(r.classes[3].truthPoints, 2u);
  EXPECT_EQ(r.classes[3].predictedPoints, 2u);
  EXPECT_EQ(r.classesInMean, 4u);
  EXPECT_DOUBLE_EQ(*r.meanIou, (5.0 / 7.0 + 3.0 / 5.0 + 4.0 / 7.0 + 1.0) / 4.0);
  EXPECT_DOUBLE_EQ(*r.overallAccuracy, 14.0 / 18.0);
  EXPECT_EQ(r.ignoredPoints, 3u);
  EXPECT_EQ(r.invalidPredictions, 1u);
}

TEST(SegmentationMetrics, ClassAbsentAndNeverPredictedIsUndefinedAndLeftOutOfTheMean)
{
  std::vector<std::uint8_t> truth, pred;
  addPairs(truth, pred, 0, 0, 3);
  addPairs(truth, pred, 1, 1, 1);
  addPairs(truth, pred, 1, 0, 1);
  ConfusionMatrix m(ClassSchema::bridge4());
  m.add(truth.data(), pred.data(), truth.size());
  const SegmentationMetrics r = SegmentationMetrics::fromMatrix(m);
  EXPECT_FALSE(r.classes[2].iou.has_value());
  EXPECT_FALSE(r.classes[3].iou.has_value());
  EXPECT_FALSE(r.classes[3].precision.has_value());
  EXPECT_FALSE(r.classes[3].recall.has_value());
  EXPECT_EQ(r.classesInMean, 2u);
  EXPECT_DOUBLE_EQ(*r.meanIou, (3.0 / 4.0 + 1.0 / 2.0) / 2.0);
}

TEST(SegmentationMetrics, ClassAbsentButPredictedHasZeroIouAndCounts)
{
  std::vector<std::uint8_t> truth, pred;
  addPairs(truth, pred, 0, 0, 3);
  addPairs(truth, pred, 0, 3, 1);
  ConfusionMatrix m(ClassSchema::bridge4());
  m.add(truth.data(), pred.data(), truth.size());
  const SegmentationMetrics r = SegmentationMetrics::fromMatrix(m);
  ASSERT_TRUE(r.classes[3].iou.has_value());
  EXPECT_DOUBLE_EQ(*r.classes[3].iou, 0.0);
  EXPECT_DOUBLE_EQ(*r.classes[3].precision, 0.0);
  EXPECT_FALSE(r.classes[3].recall.has_value());
  EXPECT_EQ(r.classesInMean, 2u);
  EXPECT_DOUBLE_EQ(*r.meanIou, (3.0 / 4.0 + 0.0) / 2.0);
}

TEST(SegmentationMetrics, OnlyIgnoredPointsGiveNoFigures)
{
  std::vector<std::uint8_t> truth(10, 255), pred(10, 1);
  ConfusionMatrix m(ClassSchema::bridge4());
  m.add(truth.data(), pred.data(), truth.size());
  const SegmentationMetrics r = SegmentationMetrics::fromMatrix(m);
  EXPECT_FALSE(r.meanIou.has_value());
  EXPECT_FALSE(r.overallAccuracy.has_value());
  EXPECT_EQ(r.ignoredPoints, 10u);
  EXPECT_EQ(r.evaluatedPoints, 0u);
}

TEST(ConfusionMatrix, SchemaWithGapsInItsIdsIgnoresIdsItLacks)
{
  const ClassSchema schema = ClassSchema::fromJson(R"({"schema":"gappy","version":1,
    "classes":[{"id":0,"name":"ground"},{"id":5,"name":"deck"},{"id":9,"name":"rail"}]})");
  std::vector<std::uint8_t> truth{ 0, 5, 9, 3, 9 }, pred{ 0, 5, 5, 0, 3 };
  ConfusionMatrix m(schema);
  m.add(truth.data(), pred.data(), truth.size());
  EXPECT_EQ(m.classCount(), 3u);
  EXPECT_EQ(m.count(0, 0), 1u);
  EXPECT_EQ(m.count(1, 1), 1u);
  EXPECT_EQ(m.count(2, 1), 1u);
  EXPECT_EQ(m.invalidPredictions(2), 1u); // rail predicted as 3, which the schema lacks
  EXPECT_EQ(m.ignoredByTruthId()[3], 1u);
}

TEST(ConfusionMatrix, ParallelCountMatchesAPlainLoopOnALargeCloud)
{
  const std::size_t n = 3'000'017;
  std::vector<std::uint8_t> truth(n), pred(n);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> id(0, 5);
  for (std::size_t i = 0; i < n; ++i)
  {
    // 0..3 are classes; 4 stands for an id the schema lacks (7), 5 for unlabelled (255).
    auto toId = [](int v) { return static_cast<std::uint8_t>(v == 5 ? 255 : v == 4 ? 7 : v); };
    truth[i] = toId(id(rng));
    pred[i] = toId(id(rng));
  }
  std::uint64_t expected[4][5] = {};
  std::uint64_t ignored = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (truth[i] > 3)
      ++ignored;
    else
      ++expected[truth[i]][pred[i] > 3 ? 4 : pred[i]];
  }
  ConfusionMatrix m(ClassSchema::bridge4());
  m.add(truth.data(), pred.data(), n);
  for (int t = 0; t < 4; ++t)
  {
    for (int p = 0; p < 4; ++p)
      EXPECT_EQ(m.count(t, p), expected[t][p]);
    EXPECT_EQ(m.invalidPredictions(t), expected[t][4]);
  }
  EXPECT_EQ(m.ignoredPoints(), ignored);
}

TEST(EvaluationReport, MismatchedPointCountsAreAClearError)
{
  EvaluationReport report(ClassSchema::bridge4());
  std::vector<std::uint8_t> truth(10, 0), pred(9, 0);
  try
  {
    report.addCloud("bridge-a", "a.ply", "b.ply", truth.data(), truth.size(), pred.data(),
      pred.size());
    FAIL() << "expected an error";
  }
  catch (const Error& e)
  {
    const std::string what = e.what();
    EXPECT_NE(what.find("bridge-a"), std::string::npos) << what;
    EXPECT_NE(what.find("10"), std::string::npos) << what;
    EXPECT_NE(what.find("9"), std::string::npos) << what;
  }
  EXPECT_TRUE(report.clouds().empty());
  EXPECT_EQ(report.totalMatrix().totalPoints(), 0u);
}

TEST(EvaluationReport, AllCloudsPoolsPointsRatherThanAveragingClouds)
{
  // Cloud A: 1 background point right, 1 substructure point right -> mIoU 1.
  // Cloud B: 8 background points, of which 4 predicted substructure; no substructure truth.
  std::vector<std::uint8_t> ta{ 0, 1 }, pa{ 0, 1 };
  std::vector<std::uint8_t> tb(8, 0), pb{ 0, 0, 0, 0, 1, 1, 1, 1 };
  EvaluationReport report(ClassSchema::bridge4());
  report.addCloud("a", "", "", ta.data(), ta.size(), pa.data(), pa.size());
  report.addCloud("b", "", "", tb.data(), tb.size(), pb.data(), pb.size());
  ASSERT_EQ(report.clouds().size(), 2u);
  EXPECT_DOUBLE_EQ(*report.clouds()[0].metrics.meanIou, 1.0);
  EXPECT_DOUBLE_EQ(*report.clouds()[1].metrics.meanIou, (0.5 + 0.0) / 2.0);
  // Pooled: background TP 5, FN 4 -> 5/9; substructure TP 1, FP 4 -> 1/5.
  const SegmentationMetrics& all = report.totalMetrics();
  EXPECT_DOUBLE_EQ(*all.classes[0].iou, 5.0 / 9.0);
  EXPECT_DOUBLE_EQ(*all.classes[1].iou, 1.0 / 5.0);
  EXPECT_DOUBLE_EQ(*all.meanIou, (5.0 / 9.0 + 1.0 / 5.0) / 2.0);
  EXPECT_EQ(all.evaluatedPoints, 10u);
}

TEST(ConfusionMatrix, AddCountFollowsTheSameRulesAsAdd)
{
  HandScene s;
  ConfusionMatrix a(ClassSchema::bridge4()), b(ClassSchema::bridge4());
  a.add(s.truth.data(), s.pred.data(), s.truth.size());
  for (std::size_t i = 0; i < s.truth.size(); ++i)
    b.addCount(s.truth[i], s.pred[i], 1);
  for (std::size_t t = 0; t < 4; ++t)
  {
    for (std::size_t p = 0; p < 4; ++p)
      EXPECT_EQ(a.count(t, p), b.count(t, p));
    EXPECT_EQ(a.invalidPredictions(t), b.invalidPredictions(t));
  }
  EXPECT_EQ(a.ignoredByTruthId(), b.ignoredByTruthId());
}

TEST(ConfusionMatrix, MergingAnotherSchemaIsRefused)
{
  const ClassSchema other = ClassSchema::fromJson(
    R"({"schema":"other","version":1,"classes":[{"id":0,"name":"a"},{"id":1,"name":"b"}]})");
  ConfusionMatrix a(ClassSchema::bridge4());
  ConfusionMatrix b(other);
  EXPECT_THROW(a.merge(b), Error);
}

} // namespace
} // namespace trestle
