#include "core/cloud/PointCloud.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace trestle;

TEST(PointCloud, ResizeKeepsColumnsInStep)
{
  PointCloud c;
  c.resize(4);
  c.addColumn("intensity", ScalarType::UInt16);
  c.ensureLabels();
  c.resize(10);
  EXPECT_EQ(c.size(), 10u);
  EXPECT_EQ(c.findColumn("intensity")->size(), 10u);
  EXPECT_TRUE(c.hasLabels());
  EXPECT_EQ(c.columnBytes(), 10u * 12 + 10u * 2 + 10u);
}

TEST(PointCloud, DuplicateColumnNameIsRefused)
{
  PointCloud c;
  c.resize(1);
  c.addColumn("a", ScalarType::Float32);
  EXPECT_THROW(c.addColumn("a", ScalarType::Float32), std::invalid_argument);
}

TEST(PointCloud, BoundsAreInWorldCoordinates)
{
  PointCloud c;
  c.resize(3);
  c.setOrigin({ 352000.0, 4132000.0, 40.0 });
  const float p[9] = { 0, 0, 0, 134.125f, 345.5f, 5.75f, -1, 2, 3 };
  std::copy(p, p + 9, c.xyz());
  Bounds b = c.bounds();
  ASSERT_FALSE(b.empty);
  EXPECT_DOUBLE_EQ(b.min[0], 351999.0);
  EXPECT_DOUBLE_EQ(b.max[0], 352134.125);
  EXPECT_DOUBLE_EQ(b.max[1], 4132345.5);
  EXPECT_DOUBLE_EQ(b.max[2], 45.75);
  auto w = c.worldPosition(1);
  EXPECT_DOUBLE_EQ(w[2], 45.75);
}

TEST(PointCloud, EmptyCloudHasEmptyBounds)
{
  PointCloud c;
  EXPECT_TRUE(c.bounds().empty);
}

TEST(Column, SetRoundsAndClampsIntegers)
{
  Column c("v", ScalarType::UInt8, 3);
  c.set(0, 3.6);
  c.set(1, -5);
  c.set(2, 1000);
  EXPECT_EQ(c.get(0), 4);
  EXPECT_EQ(c.get(1), 0);
  EXPECT_EQ(c.get(2), 255);
  EXPECT_THROW(c.as<float>(), std::logic_error);
}

TEST(Column, RangeSkipsNaN)
{
  Column c("v", ScalarType::Float32, 4);
  float* p = c.as<float>();
  p[0] = 2;
  p[1] = std::nanf("");
  p[2] = -1;
  p[3] = 7;
  auto [lo, hi] = c.range();
  EXPECT_EQ(lo, -1);
  EXPECT_EQ(hi, 7);
}

TEST(LabelDetection, ScalarClassificationFloatBecomesClassColumn)
{
  PointCloud c;
  c.resize(5);
  Column& col = c.addColumn("scalar_Classification", ScalarType::Float32);
  const float v[5] = { 0, 1, 2.5f, -1, 3 };
  std::copy(v, v + 5, col.as<float>());
  c.addColumn("pred", ScalarType::Int32).as<std::int32_t>()[0] = 2;
  adoptLabelColumns(c);
  ASSERT_TRUE(c.hasLabels());
  EXPECT_EQ(c.labelOrigin().name, "scalar_Classification");
  EXPECT_EQ(c.labelOrigin().type, ScalarType::Float32);
  EXPECT_EQ(c.labels()[0], 0);
  EXPECT_EQ(c.labels()[1], 1);
  EXPECT_EQ(c.labels()[2], kUnlabelled); // fractional
  EXPECT_EQ(c.labels()[3], kUnlabelled); // negative
  EXPECT_EQ(c.labels()[4], 3);
  EXPECT_TRUE(c.hasPrediction());
  EXPECT_EQ(c.prediction()[0], 2);
  EXPECT_EQ(c.findColumn("scalar_Classification"), nullptr);
  EXPECT_EQ(c.findColumn("pred"), nullptr);
}

TEST(LabelDetection, OtherNamesStayAttributes)
{
  PointCloud c;
  c.resize(1);
  c.addColumn("classes_of_things", ScalarType::UInt8);
  adoptLabelColumns(c);
  EXPECT_FALSE(c.hasLabels());
  EXPECT_NE(c.findColumn("classes_of_things"), nullptr);
  EXPECT_TRUE(isLabelFieldName("sem_class"));
  EXPECT_TRUE(isLabelFieldName("Label"));
  EXPECT_TRUE(isPredictionFieldName("prediction"));
}

TEST(LabelDetection, UcharClassColumnIsCopiedAsIs)
{
  PointCloud c;
  c.resize(200000); // several parallel blocks
  Column& col = c.addColumn("class", ScalarType::UInt8);
  for (std::size_t i = 0; i < c.size(); ++i)
    col.as<std::uint8_t>()[i] = static_cast<std::uint8_t>(i % 7 == 0 ? 255 : i % 4);
  adoptLabelColumns(c);
  ASSERT_TRUE(c.hasLabels());
  for (std::size_t i = 0; i < c.size(); ++i)
    ASSERT_EQ(c.labels()[i], i % 7 == 0 ? 255 : i % 4) << i;
}
