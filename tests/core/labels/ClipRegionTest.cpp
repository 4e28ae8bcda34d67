#include "core/labels/ClipRegion.h"

#include <gtest/gtest.h>
#include <stdexcept>

using namespace trestle;

namespace
{
const double kBounds[6] = { -30, 30, -4, 4, 0, 6 };
const std::array<double, 3> kOrigin{ 352100.0, 4132300.0, 40.0 };
} // namespace

TEST(ClipRegion, InactiveKeepsEverything)
{
  const ClipRegion none;
  EXPECT_TRUE(none.contains(1e9f, -1e9f, 0));
  std::vector<std::uint32_t> points{ 0, 1 };
  const float xyz[6] = { 0, 0, 0, 100, 100, 100 };
  none.keepInside(xyz, points);
  EXPECT_EQ(points.size(), 2u);
}

TEST(ClipRegion, BoxContainsAndInverts)
{
  ClipRegion box = ClipRegion::boxIn(kBounds, 0.5);
  EXPECT_DOUBLE_EQ(box.boxMin[0], -15);
  EXPECT_DOUBLE_EQ(box.boxMax[2], 4.5);
  EXPECT_TRUE(box.contains(0, 0, 3));
  EXPECT_FALSE(box.contains(20, 0, 3));
  EXPECT_FALSE(box.contains(0, 0, 5));
  box.invert = true;
  EXPECT_FALSE(box.contains(0, 0, 3));
  EXPECT_TRUE(box.contains(20, 0, 3));
}

TEST(ClipRegion, SlabKeepsBetweenPlanes)
{
  const ClipRegion slab = ClipRegion::slabIn(kBounds, 0.5); // z in [0, 3]
  EXPECT_TRUE(slab.contains(100, 100, 2.9f));
  EXPECT_FALSE(slab.contains(0, 0, 3.1f));
  EXPECT_FALSE(slab.contains(0, 0, -0.1f));
}

TEST(ClipRegion, KeepInsideFiltersInOrder)
{
  const ClipRegion slab = ClipRegion::slabIn(kBounds, 0.5);
  const float xyz[12] = { 0, 0, 1, 0, 0, 5, 0, 0, 2, 0, 0, 9 };
  std::vector<std::uint32_t> points{ 0, 1, 2, 3 };
  slab.keepInside(xyz, points);
  EXPECT_EQ(points, (std::vector<std::uint32_t>{ 0, 2 }));
}

TEST(ClipRegion, NudgesMoveFacesAndKeepItNonEmpty)
{
  ClipRegion slab = ClipRegion::slabIn(kBounds, 0.5);
  slab.moveFace(true, 1.0);
  EXPECT_DOUBLE_EQ(slab.slabMax, 4.0);
  slab.moveFace(false, 10.0);
  EXPECT_DOUBLE_EQ(slab.slabMin, 4.0); // stopped at the upper plane
  ClipRegion box = ClipRegion::boxIn(kBounds, 0.5);
  box.translate(1, 2, 0);
  EXPECT_DOUBLE_EQ(box.boxMin[0], -14);
  EXPECT_DOUBLE_EQ(box.boxMax[1], 4);
  box.grow(-100);
  EXPECT_DOUBLE_EQ(box.boxMin[0], box.boxMax[0]);
}

TEST(ClipRegion, TextRoundTripsInWorldCoordinates)
{
  ClipRegion box = ClipRegion::boxIn(kBounds, 0.5);
  box.invert = true;
  const std::string text = box.toText(kOrigin);
  EXPECT_EQ(text.rfind("box 352085 ", 0), 0u) << text;
  EXPECT_NE(text.find(" invert"), std::string::npos);
  EXPECT_EQ(ClipRegion::fromText(text, kOrigin), box);

  ClipRegion slab = ClipRegion::slabIn(kBounds, 0.25);
  slab.dimOutside = true;
  const ClipRegion back = ClipRegion::fromText(slab.toText(kOrigin), kOrigin);
  EXPECT_EQ(back.shape, ClipRegion::Shape::Slab);
  EXPECT_NEAR(back.slabMax, 1.5, 1e-9);
  EXPECT_TRUE(back.dimOutside);
  EXPECT_FALSE(ClipRegion::fromText("none", kOrigin).active());
  EXPECT_FALSE(ClipRegion::fromText("", kOrigin).active());
}

TEST(ClipRegion, BadTextNamesTheBadValue)
{
  try
  {
    ClipRegion::fromText("box 1 2 three 4 5 6", kOrigin);
    FAIL() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("\"three\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(ClipRegion::fromText("sphere 1 2 3", kOrigin), std::invalid_argument);
  EXPECT_THROW(ClipRegion::fromText("slab 0 0 0 1 2", kOrigin), std::invalid_argument);
  EXPECT_THROW(ClipRegion::fromText("box 0 0 0 1 1", kOrigin), std::invalid_argument);
  EXPECT_THROW(ClipRegion::fromText("box 5 0 0 1 1 1", kOrigin), std::invalid_argument);
  EXPECT_THROW(ClipRegion::fromText("slab 0 0 1 0 1 upside", kOrigin), std::invalid_argument);
}
