#include "core/eval/ConfusionMatrix.h"
#include "core/eval/SegmentationMetrics.h"
#include "core/eval/TruthCodes.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <vector>

namespace trestle
{
namespace
{

TEST(TruthCodes, AgencyCodesScoreBridgeAgainstBackground)
{
  // AHN-like truth: 2 ground, 6 building, 26 bridge deck, 7 noise (left out), 1 unclassified.
  const std::vector<std::uint8_t> codes{ 2, 2, 6, 26, 26, 26, 7, 1 };
  // Predictions in bridge4: the deck seen as superstructure, parapet and background; a
  // building wrongly as substructure; the noise point as superstructure (must not count).
  const std::vector<std::uint8_t> predicted{ 0, 0, 1, 2, 3, 0, 2, 0 };
  const TruthCodeMapping mapping{ { 26 }, { 1, 2, 6 } };
  const std::vector<std::uint8_t> truth = mapTruthCodes(codes.data(), codes.size(), mapping);
  EXPECT_EQ(truth, (std::vector<std::uint8_t>{ 0, 0, 0, 1, 1, 1, 255, 0 }));
  const std::vector<std::uint8_t> merged =
    mergeBridgeClasses(predicted.data(), predicted.size(), ClassSchema::bridge4());
  EXPECT_EQ(merged, (std::vector<std::uint8_t>{ 0, 0, 1, 1, 1, 0, 1, 0 }));

  ConfusionMatrix m(bridgeOrBackgroundSchema());
  m.add(truth.data(), merged.data(), truth.size());
  const SegmentationMetrics metrics = SegmentationMetrics::fromMatrix(m);
  ASSERT_EQ(metrics.classes.size(), 2u);
  // bridge: TP 2 (superstructure, parapet), FN 1, FP 1 (the building) -> 2 / 4.
  ASSERT_TRUE(metrics.classes[1].iou.has_value());
  EXPECT_DOUBLE_EQ(*metrics.classes[1].iou, 0.5);
  // background kept: 3 of the 4 background points.
  ASSERT_TRUE(metrics.classes[0].recall.has_value());
  EXPECT_DOUBLE_EQ(*metrics.classes[0].recall, 0.75);
  EXPECT_EQ(metrics.ignoredPoints, 1u);
}

TEST(TruthCodes, RefusesBadLists)
{
  EXPECT_EQ(parseCodeList("17,26", "--bridge-codes"), (std::vector<int>{ 17, 26 }));
  EXPECT_THROW(parseCodeList("17,x", "--bridge-codes"), Error);
  EXPECT_THROW(parseCodeList("300", "--bridge-codes"), Error);
  EXPECT_THROW(parseCodeList("", "--bridge-codes"), Error);
  const std::vector<std::uint8_t> codes{ 2 };
  EXPECT_THROW(mapTruthCodes(codes.data(), 1, TruthCodeMapping{ { 2 }, { 2 } }), Error);
}

} // namespace
} // namespace trestle
