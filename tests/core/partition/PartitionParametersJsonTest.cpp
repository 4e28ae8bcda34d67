#include "core/partition/PartitionParametersJson.h"
#include "core/partition/HierarchicalPartition.h"

#include "core/util/Error.h"

#include <gtest/gtest.h>

using namespace trestle;

TEST(PartitionParametersJson, EveryFieldSurvivesARoundTrip)
{
  PartitionParameters p;
  p.voxelSize = 0.07;
  p.knn = 17;
  p.adjacencyK = 6;
  p.lambdas = { 0.2, 0.5 };
  p.spatialWeights = { 0.1, 0.02 };
  p.minSizes = { 5, 50 };
  p.maxIterations = 9;
  p.threads = 2;
  p.elevationScale = 0.3;
  p.groundCellSize = 2.5;
  p.groundOpeningRadius = 7;
  p.groundMethod = GroundMethod::Ransac;
  p.groundRansacThreshold = 0.2;
  p.creaseK = 5;
  p.creaseFloor = 0.3;
  p.fineVerticalityWeight = 0.7;
  p.verticalSpatialFactor = 2.5;
  p.refineContacts = !PartitionParameters{}.refineContacts;
  p.contactMargin = 0.3;
  p.contactPasses = 3;
  p.inlierNoiseFactor = 3.5;
  p.contactStrips = 1.5;
  const PartitionParameters q = readPartitionParametersJson(writePartitionParametersJson(p));
  EXPECT_EQ(q.voxelSize, p.voxelSize);
  EXPECT_EQ(q.knn, p.knn);
  EXPECT_EQ(q.adjacencyK, p.adjacencyK);
  EXPECT_EQ(q.lambdas, p.lambdas);
  EXPECT_EQ(q.spatialWeights, p.spatialWeights);
  EXPECT_EQ(q.minSizes, p.minSizes);
  EXPECT_EQ(q.maxIterations, p.maxIterations);
  EXPECT_EQ(q.threads, p.threads);
  EXPECT_EQ(q.elevationScale, p.elevationScale);
  EXPECT_EQ(q.groundCellSize, p.groundCellSize);
  EXPECT_EQ(q.groundOpeningRadius, p.groundOpeningRadius);
  EXPECT_EQ(q.groundMethod, GroundMethod::Ransac);
  EXPECT_EQ(q.groundRansacThreshold, p.groundRansacThreshold);
  EXPECT_EQ(q.creaseK, p.creaseK);
  EXPECT_EQ(q.creaseFloor, p.creaseFloor);
  EXPECT_EQ(q.fineVerticalityWeight, p.fineVerticalityWeight);
  EXPECT_EQ(q.verticalSpatialFactor, p.verticalSpatialFactor);
  EXPECT_EQ(q.refineContacts, p.refineContacts);
  EXPECT_EQ(q.contactMargin, p.contactMargin);
  EXPECT_EQ(q.contactPasses, p.contactPasses);
  EXPECT_EQ(q.inlierNoiseFactor, p.inlierNoiseFactor);
  EXPECT_EQ(q.contactStrips, p.contactStrips);
  EXPECT_NE(writePartitionParametersJson(p).find("\"ground_method\":\"ransac\""),
            std::string::npos);
}

TEST(PartitionParametersJson, TextsFromBeforeNewFieldsReadAsTheyWereComputed)
{
  const PartitionParameters q =
    readPartitionParametersJson(R"({"voxel_size":0.1,"ground_opening_radius":9})");
  EXPECT_EQ(q.voxelSize, 0.1);
  EXPECT_EQ(q.groundOpeningRadius, 9);
  EXPECT_EQ(q.groundMethod, GroundMethod::Terrain);
  EXPECT_EQ(q.creaseK, 0);
  EXPECT_EQ(q.fineVerticalityWeight, 0);
  EXPECT_EQ(q.verticalSpatialFactor, 1.0); // the shipped model's recipe was written before it
  EXPECT_FALSE(q.refineContacts); // and before this
  EXPECT_EQ(q.inlierNoiseFactor, 0.0); // and this
  EXPECT_EQ(q.contactStrips, 0.0); // and this
  EXPECT_EQ(readPartitionParametersJson("").knn, PartitionParameters{}.knn);
  EXPECT_THROW(readPartitionParametersJson(R"({"ground_method":"plane"})"), Error);
  EXPECT_THROW(readPartitionParametersJson(R"({"knn":"many"})"), Error);
  EXPECT_THROW(readPartitionParametersJson("[1,2]"), Error);
  EXPECT_THROW(readPartitionParametersJson("{"), Error);
}

TEST(PartitionParametersJson, RecipeDifferencesNameWhatChangesTheSuperpoints)
{
  const PartitionParameters recipe = readPartitionParametersJson(R"({"voxel_size":0.1})");
  PartitionParameters same = recipe;
  same.threads = 7; // not part of the recipe
  same.maxIterations = 3;
  EXPECT_EQ(partitionRecipeDifferences(same, recipe), "");
  PartitionParameters used; // today's defaults
  const std::string d = partitionRecipeDifferences(used, recipe);
  EXPECT_NE(d.find("voxel 0.05 m instead of 0.1 m"), std::string::npos) << d;
  EXPECT_NE(d.find("vertical factor 8 instead of 1"), std::string::npos) << d;
  EXPECT_NE(d.find("contact refinement on instead of off"), std::string::npos) << d;
  EXPECT_NE(d.find("crease k 8 instead of 0"), std::string::npos) << d;
  EXPECT_EQ(d.find("knn"), std::string::npos) << d;
}
