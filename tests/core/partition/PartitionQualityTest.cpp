#include "core/partition/PartitionQuality.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace trestle;

TEST(PartitionQuality, PurityAndOracleIouByHand)
{
  // Three voxels, two classes (+ the unlabelled bin). Superpoint 0 = voxels 0 and 1 (class 0:
  // 5 + 1 points, class 1: 1 + 2), superpoint 1 = voxel 2 (class 1: 4 points, 3 unlabelled).
  Partition p;
  p.voxels.count = 3;
  p.voxels.classCount = 2;
  p.voxels.pointCount = { 6, 3, 7 };
  p.voxels.labelHistogram = { 5, 1, 0, /**/ 1, 2, 0, /**/ 0, 4, 3 };
  PartitionLevel level;
  level.count = 2;
  level.parent = { 0, 0, 1 };
  p.levels.push_back(level);
  p.cloudPointCount = 16;

  const LevelQuality q = evaluateLevel(p, 1);
  ASSERT_TRUE(q.hasLabels);
  // Superpoint 0 takes class 0 (6 of 9), superpoint 1 class 1 (4 of 4 labelled).
  EXPECT_NEAR(q.purity, (6.0 + 4.0) / 13.0, 1e-12);
  // Class 0: tp 6, fp 3, fn 0 -> 6 / 9. Class 1: tp 4, fp 0, fn 3 -> 4 / 7.
  ASSERT_EQ(q.oracleIou.size(), 2u);
  EXPECT_NEAR(q.oracleIou[0], 6.0 / 9.0, 1e-12);
  EXPECT_NEAR(q.oracleIou[1], 4.0 / 7.0, 1e-12);
  EXPECT_NEAR(q.oracleMiou, 0.5 * (6.0 / 9.0 + 4.0 / 7.0), 1e-12);
  EXPECT_EQ(q.minPoints, 7u);
  EXPECT_EQ(q.maxPoints, 9u);

  // A class with no labelled point is NaN and left out of the mean.
  p.voxels.classCount = 3;
  p.voxels.labelHistogram = { 5, 1, 0, 0, /**/ 1, 2, 0, 0, /**/ 0, 4, 0, 3 };
  const LevelQuality r = evaluateLevel(p, 1);
  ASSERT_EQ(r.oracleIou.size(), 3u);
  EXPECT_TRUE(std::isnan(r.oracleIou[2]));
  EXPECT_NEAR(r.oracleMiou, 0.5 * (6.0 / 9.0 + 4.0 / 7.0), 1e-12);
}
