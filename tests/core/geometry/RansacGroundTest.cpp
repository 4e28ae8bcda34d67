#include "core/geometry/GroundModel.h"
#include "core/geometry/RansacGroundPlane.h"

#include <cmath>
#include <gtest/gtest.h>
#include <random>
#include <vector>

using namespace trestle;

namespace
{

GroundParameters ransacGround(double cell = 1.0)
{
  GroundParameters p;
  p.method = GroundMethod::Ransac;
  p.cellSize = cell;
  p.ransacThreshold = 0.1;
  return p;
}

} // namespace

TEST(RansacGround, RecoversATiltedPlaneUnderObjectsAndOutliers)
{
  // z = 0.08 x - 0.05 y + 3 over 60 x 40 m, 2 cm noise; on it a deck-like slab 5 m up covering
  // a fifth of the site (its cells have no ground below), boxes, and 10 % of cells whose lowest
  // point is a stray return 0.5 to 3 m below the ground.
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(0, 1);
  std::normal_distribution<float> noise(0, 0.02f);
  auto ground = [](double x, double y) { return 0.08 * x - 0.05 * y + 3; };
  std::vector<float> xyz;
  auto add = [&](double x, double y, double z)
  {
    xyz.push_back(float(x));
    xyz.push_back(float(y));
    xyz.push_back(float(z));
  };
  for (int i = 0; i < 60000; ++i)
  {
    const double x = 60 * u(rng), y = 40 * u(rng);
    if (x > 20 && x < 32) // under the slab: only the slab
      add(x, y, ground(x, y) + 5 + noise(rng));
    else
      add(x, y, ground(x, y) + noise(rng));
    if (x > 40 && x < 44 && y > 10 && y < 14) // a box standing on the ground
      add(x, y, ground(x, y) + 2 * u(rng));
  }
  for (int cx = 0; cx < 60; ++cx)
    for (int cy = 0; cy < 40; ++cy)
      if (u(rng) < 0.1f)
        add(cx + 0.5, cy + 0.5, ground(cx + 0.5, cy + 0.5) - 0.5 - 2.5 * u(rng));

  const GroundModel model(xyz.data(), xyz.size() / 3, ransacGround());
  ASSERT_EQ(model.method(), GroundMethod::Ransac);
  const GroundPlane& plane = model.plane();
  EXPECT_TRUE(plane.fitted);
  EXPECT_NEAR(plane.slopeX, 0.08, 0.005);
  EXPECT_NEAR(plane.slopeY, -0.05, 0.005);
  EXPECT_GT(plane.inliers, plane.candidates / 2);
  EXPECT_LT(plane.inliers, plane.candidates);
  for (double x : { 1.0, 25.0, 59.0 })
    for (double y : { 1.0, 20.0, 39.0 })
      EXPECT_NEAR(model.heightAt(float(x), float(y)), ground(x, y), 0.05) << x << ", " << y;
}

TEST(RansacGround, SameInputSamePlane)
{
  std::vector<float> xyz;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0, 10);
  for (int i = 0; i < 5000; ++i)
  {
    const float x = u(rng), y = u(rng);
    xyz.insert(xyz.end(), { x, y, 0.1f * x + (i % 7 == 0 ? u(rng) : 0.f) });
  }
  const GroundPlane a = fitRansacGroundPlane(xyz.data(), xyz.size() / 3, 0.05);
  const GroundPlane b = fitRansacGroundPlane(xyz.data(), xyz.size() / 3, 0.05);
  EXPECT_TRUE(a.fitted);
  EXPECT_EQ(a.slopeX, b.slopeX);
  EXPECT_EQ(a.offset, b.offset);
  EXPECT_EQ(a.inliers, b.inliers);
}

TEST(RansacGround, DegenerateInputsGiveTheHorizontalPlaneThroughTheLowestPoint)
{
  // All points in one cell: one candidate.
  {
    std::vector<float> xyz;
    for (int i = 0; i < 100; ++i)
      xyz.insert(xyz.end(), { 0.001f * i, 0.002f * i, 5.f - 0.01f * i });
    const GroundModel model(xyz.data(), 100, ransacGround(1.0));
    EXPECT_FALSE(model.plane().fitted);
    EXPECT_EQ(model.plane().candidates, 1u);
    EXPECT_FLOAT_EQ(model.heightAt(0, 0), 5.f - 0.99f);
    EXPECT_FLOAT_EQ(model.heightAt(100, -30), 5.f - 0.99f);
  }
  // Collinear points (a sloped line): no plane is defined by them.
  {
    std::vector<float> xyz;
    for (int i = 0; i < 200; ++i)
      xyz.insert(xyz.end(), { 0.5f * i, 0.25f * i, 2.f + 0.1f * i });
    const GroundModel model(xyz.data(), 200, ransacGround(1.0));
    EXPECT_FALSE(model.plane().fitted);
    EXPECT_GE(model.plane().candidates, 3u);
    EXPECT_FLOAT_EQ(model.heightAt(10, 10), 2.f);
  }
  // The feet of one vertical wall: lowest points on a vertical plane are not ground.
  {
    std::vector<float> xyz;
    for (int i = 0; i < 40; ++i)
      for (int k = 0; k < 20; ++k)
        xyz.insert(xyz.end(), { 0.5f * i, 0.01f * float(k % 3), 0.3f * k });
    const GroundPlane plane = fitRansacGroundPlane(xyz.data(), xyz.size() / 3, 0.05);
    if (plane.fitted)
      EXPECT_GE(1.0 / std::sqrt(1 + plane.slopeX * plane.slopeX + plane.slopeY * plane.slopeY),
                std::sqrt(0.5) - 1e-9);
    for (float h : { plane.heightAt(0, 0), plane.heightAt(5, 0.02f) })
      EXPECT_TRUE(std::isfinite(h));
  }
  // Nothing at all, or two points.
  EXPECT_FALSE(fitRansacGroundPlane(nullptr, 0, 0.1).fitted);
  const float two[6] = { 0, 0, 1, 1, 1, 3 };
  const GroundPlane p2 = fitRansacGroundPlane(two, 2, 0.1);
  EXPECT_FALSE(p2.fitted);
  EXPECT_FLOAT_EQ(p2.heightAt(7, 7), 1.f);
}
