// The inventory: failed bridges first, then by low-confidence share; class shares from the
// predicted counts; IoU per bridge and pooled from the stored (truth, prediction) pairs.

#include "core/batch/BatchReport.h"

#include <gtest/gtest.h>

using namespace trestle;
using namespace trestle::batch;

namespace
{

BridgeResult okResult(const std::string& name, std::uint64_t lowPoints, std::uint64_t highPoints)
{
  BridgeResult r;
  r.name = name;
  r.status = "ok";
  r.stats.points = lowPoints + highPoints;
  r.stats.confidenceHistogram.assign(kConfidenceBins, 0);
  r.stats.confidenceHistogram[40] = lowPoints; // confidence 0.40-0.41
  r.stats.confidenceHistogram[90] = highPoints;
  r.stats.predictedPoints = { { 1, lowPoints }, { 2, highPoints } };
  r.stats.meanConfidence = (0.405 * lowPoints + 0.905 * highPoints) / (lowPoints + highPoints);
  return r;
}

Manifest manifestOf(const std::vector<std::string>& names)
{
  Manifest m;
  for (const std::string& n : names)
  {
    BridgeEntry e;
    e.name = n;
    e.cloud = "/data/" + n + ".ply";
    m.bridges.push_back(e);
  }
  return m;
}

} // namespace

TEST(BatchReport, LowConfidenceShareCountsBinsBelowTheThreshold)
{
  std::vector<std::uint64_t> h(kConfidenceBins, 0);
  h[49] = 1;
  h[50] = 3;
  EXPECT_DOUBLE_EQ(lowConfidenceShare(h, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(lowConfidenceShare(h, 0.51), 1.0);
  EXPECT_DOUBLE_EQ(lowConfidenceShare(h, 0.3), 0.0);
}

TEST(BatchReport, SortedFailedFirstThenByLowConfidenceShare)
{
  Manifest m = manifestOf({ "calm", "doubtful", "broken", "middling", "dup" });
  m.bridges[4].problem = "duplicate bridge name 'calm' (also on line 1 of the manifest)";
  m.bridges[4].line = 5;
  std::vector<std::optional<BridgeResult>> results(5);
  results[0] = okResult("calm", 1, 99);
  results[1] = okResult("doubtful", 60, 40);
  BridgeResult failed;
  failed.name = "broken";
  failed.status = "failed";
  failed.error = "the cloud /data/broken.ply does not exist";
  results[2] = failed;
  results[3] = okResult("middling", 20, 80);
  const Inventory inv = buildInventory(m, "/out", results, ClassSchema::bridge4(), 0.5);
  ASSERT_EQ(inv.rows.size(), 5u);
  EXPECT_EQ(inv.failed, 2u);
  EXPECT_FALSE(inv.rows[0].ok);
  EXPECT_FALSE(inv.rows[1].ok);
  EXPECT_EQ(inv.rows[2].name, "doubtful");
  EXPECT_EQ(inv.rows[3].name, "middling");
  EXPECT_EQ(inv.rows[4].name, "calm");
  EXPECT_DOUBLE_EQ(inv.rows[2].lowConfidenceShare, 0.6);
  // bridge4: background, substructure, superstructure, parapet (ids 0-3)
  EXPECT_DOUBLE_EQ(inv.rows[2].classShares[1], 0.6);
  EXPECT_DOUBLE_EQ(inv.rows[2].classShares[2], 0.4);
  const std::string csv = inventoryToCsv(inv);
  EXPECT_NE(csv.find("broken,failed,"), std::string::npos);
  EXPECT_NE(csv.find("does not exist"), std::string::npos);
  EXPECT_NE(csv.find("manifest line 5: duplicate bridge name"), std::string::npos);
  EXPECT_LT(csv.find("doubtful,ok,100"), csv.find("calm,ok,100"));
  const std::string html = inventoryToHtml(inv);
  EXPECT_NE(html.find("failed: the cloud /data/broken.ply does not exist"), std::string::npos);
  const std::string json = inventoryToJson(inv);
  EXPECT_NE(json.find("\"low_confidence_share\": 0.6"), std::string::npos);
  EXPECT_NE(json.find("\"pooled_metrics\": null"), std::string::npos);
}

TEST(BatchReport, IouPerBridgeAndPooled)
{
  Manifest m = manifestOf({ "a", "b" });
  std::vector<std::optional<BridgeResult>> results(2);
  results[0] = okResult("a", 0, 10);
  results[0]->stats.hasTruth = true;
  // 10 points of truth 2: 8 predicted 2, 2 predicted 1; and 3 unlabelled (ignored)
  results[0]->stats.truthPairs = { { { 2, 2 }, 8 }, { { 2, 1 }, 2 }, { { 255, 1 }, 3 } };
  results[1] = okResult("b", 0, 10);
  results[1]->stats.hasTruth = true;
  results[1]->stats.truthPairs = { { { 1, 1 }, 10 } };
  const Inventory inv = buildInventory(m, "/out", results, ClassSchema::bridge4(), 0.5);
  ASSERT_TRUE(inv.pooled);
  const InventoryRow& a = inv.rows[0].name == "a" ? inv.rows[0] : inv.rows[1];
  ASSERT_TRUE(a.metrics);
  EXPECT_DOUBLE_EQ(*a.metrics->classes[2].iou, 0.8);
  EXPECT_EQ(a.metrics->ignoredPoints, 3u);
  // pooled: class 1: tp 10, fp 2 -> 10/12; class 2: tp 8, fn 2 -> 0.8
  EXPECT_NEAR(*inv.pooled->classes[1].iou, 10.0 / 12.0, 1e-12);
  EXPECT_NEAR(*inv.pooled->meanIou, (10.0 / 12.0 + 0.8) / 2, 1e-12);
  EXPECT_NE(inventoryToCsv(inv).find("all bridges with a truth,pooled"), std::string::npos);
}
