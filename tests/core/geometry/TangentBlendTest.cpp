#include "core/geometry/TangentBlend.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace trestle;

namespace
{

/// Samples on the side of a vertical cylinder (axis z through the origin) at the azimuths
/// given, at height z, with outward normals.
void cylinderSamples(double radius, const std::vector<double>& azimuths, double z,
  std::vector<Eigen::Vector3d>& positions, std::vector<Eigen::Vector3d>& normals)
{
  for (double a : azimuths)
  {
    normals.emplace_back(std::cos(a), std::sin(a), 0.0);
    positions.push_back(radius * normals.back() + Eigen::Vector3d(0, 0, z));
  }
}

double distanceToCylinder(const Eigen::Vector3d& p, double radius)
{
  return std::abs(std::hypot(p.x(), p.y()) - radius);
}

} // namespace

TEST(TangentBlend, FollowsACylinderWhereOnePlaneMissesIt)
{
  // Voxel-sized sampling (10 cm along the arc, two rows) of a 0.6 m pier, as at a cylinder's
  // foot: between the samples the blend stays within 5 mm of the cylinder (it sits inside by
  // about 4 mm: the farther tangents' sagitta, a bias of order h^2 / r), where the plane fitted
  // through the same samples is centimetres off.
  const double radius = 0.6, h = 0.1;
  std::vector<double> azimuths;
  for (int i = -4; i <= 4; ++i)
    azimuths.push_back(i * 0.1 / radius);
  std::vector<Eigen::Vector3d> x, n;
  cylinderSamples(radius, azimuths, 0.05, x, n);
  cylinderSamples(radius, azimuths, 0.15, x, n);
  const TangentBlend blend{ x.data(), n.data(), std::uint32_t(x.size()), h };

  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& p : x)
    centre += p;
  centre /= double(x.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : x)
    cov += (p - centre) * (p - centre).transpose();
  const Eigen::Vector3d planeNormal =
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);

  double worstBlend = 0, worstPlane = 0;
  for (double a = -0.3 / radius; a <= 0.3 / radius; a += 0.01 / radius)
    for (double z : { 0.0, 0.1, 0.2 })
    {
      const Eigen::Vector3d p(radius * std::cos(a), radius * std::sin(a), z);
      worstBlend = std::max(worstBlend, blend.distance(p));
      worstPlane = std::max(worstPlane, std::abs(planeNormal.dot(p - centre)));
    }
  EXPECT_LT(worstBlend, 0.005);
  EXPECT_GT(worstPlane, 0.02);
  // Off the surface the value is the distance, within that bias.
  for (double offset : { -0.03, 0.02, 0.05 })
  {
    const Eigen::Vector3d p(
      (radius + offset) * std::cos(0.05), (radius + offset) * std::sin(0.05), 0.1);
    EXPECT_NEAR(blend.distance(p), distanceToCylinder(p, radius), 0.005) << offset;
  }
  // A point 3.8 cm above a floor at the pier's foot is on the pier, not the floor.
  EXPECT_LT(blend.distance({ radius * std::cos(0.1), radius * std::sin(0.1), 0.038 }), 0.01);
}

TEST(TangentBlend, NormalsNeedNoOrientationAndAFoldIsFollowed)
{
  // A fold (a floor meeting a wall), normals of random sign: at points on either face away
  // from the fold the blend is that face; flipping normals changes nothing.
  std::vector<Eigen::Vector3d> x, n;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> coin(0, 1);
  for (int i = 0; i < 6; ++i)
    for (int j = -2; j <= 2; ++j)
    {
      x.emplace_back(0.1 + 0.1 * i, 0.1 * j, 0.0); // floor, z = 0, x > 0
      n.emplace_back(0, 0, coin(rng) ? 1 : -1);
      x.emplace_back(0.0, 0.1 * j, 0.1 + 0.1 * i); // wall, x = 0, z > 0
      n.emplace_back(coin(rng) ? 1 : -1, 0, 0);
    }
  const TangentBlend blend{ x.data(), n.data(), std::uint32_t(x.size()), 0.1 };
  EXPECT_NEAR(blend.distance({ 0.45, 0.05, 0.02 }), 0.02, 1e-3); // above the floor
  EXPECT_NEAR(blend.distance({ 0.03, 0.05, 0.45 }), 0.03, 1e-3); // off the wall
  std::vector<Eigen::Vector3d> flipped = n;
  for (auto& m : flipped)
    m = -m;
  const TangentBlend other{ x.data(), flipped.data(), std::uint32_t(x.size()), 0.1 };
  for (const Eigen::Vector3d& p : { Eigen::Vector3d(0.3, 0, 0.01), Eigen::Vector3d(0.02, 0.1, 0.3) })
    EXPECT_DOUBLE_EQ(blend.distance(p), other.distance(p));
  // The samples lie on their surface: a small spread, against one plane through a fold.
  EXPECT_LT(blend.spread(), 0.01);
}

TEST(TangentBlend, EdgeCases)
{
  std::vector<Eigen::Vector3d> x{ { 0, 0, 0 } }, n{ { 0, 0, 1 } };
  const TangentBlend none{ x.data(), n.data(), 0, 0.1 };
  EXPECT_TRUE(std::isinf(none.distance({ 0, 0, 1 })));
  const TangentBlend one{ x.data(), n.data(), 1, 0.1 };
  EXPECT_DOUBLE_EQ(one.distance({ 0.05, 0, 0.02 }), 0.02);
  EXPECT_EQ(one.spread(), 0.0);
  EXPECT_TRUE(std::isinf(one.distance({ 0, 0, 1 }, 0))); // its only sample left out
  // So far away that every weight underflows: the nearest sample's tangent plane.
  EXPECT_NEAR(one.distance({ 1000, 0, 3 }), 3.0, 1e-9);
}
