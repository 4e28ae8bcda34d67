#include "core/geometry/RansacGroundPlane.h"

#include <algorithm>
#include <cmath>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

namespace trestle
{

GroundPlane fitRansacGroundPlane(const float* xyz, std::size_t count, double threshold)
{
  GroundPlane plane;
  plane.candidates = count;
  if (count == 0)
    return plane;
  // Fallback: the horizontal plane through the lowest candidate.
  float lowest = xyz[2];
  double centre[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < count; ++i)
  {
    lowest = std::min(lowest, xyz[3 * i + 2]);
    for (int a = 0; a < 3; ++a)
      centre[a] += xyz[3 * i + a];
  }
  plane.offset = lowest;
  if (count < 3 || !(threshold > 0))
    return plane;
  for (double& c : centre)
    c /= double(count);

  // PCL works in float: fit relative to the candidates' centre so that wide sites keep precision.
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(count);
  for (std::size_t i = 0; i < count; ++i)
    (*cloud)[i] = pcl::PointXYZ(float(xyz[3 * i] - centre[0]),
                                float(xyz[3 * i + 1] - centre[1]),
                                float(xyz[3 * i + 2] - centre[2]));
  // random = false: PCL seeds its sampler with a constant, so a cloud always gets the same plane.
  pcl::SampleConsensusModelPlane<pcl::PointXYZ>::Ptr model(
    new pcl::SampleConsensusModelPlane<pcl::PointXYZ>(cloud, false));
  pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, threshold);
  ransac.setMaxIterations(2000);
  ransac.setProbability(0.999);
  if (!ransac.computeModel())
    return plane; // collinear or otherwise degenerate samples only
  pcl::Indices inliers;
  ransac.getInliers(inliers);
  Eigen::VectorXf coefficients;
  ransac.getModelCoefficients(coefficients);
  if (inliers.size() >= 3)
  {
    Eigen::VectorXf refined;
    model->optimizeModelCoefficients(inliers, coefficients, refined);
    if (refined.size() == 4 && refined.allFinite())
      coefficients = refined;
  }
  if (coefficients.size() != 4 || !coefficients.allFinite())
    return plane;
  // n . p + d = 0 with |n| = 1; a plane steeper than 45 degrees is a wall's foot, not ground.
  const double nx = coefficients[0], ny = coefficients[1], nz = coefficients[2];
  const double d = coefficients[3];
  const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
  if (!(norm > 0) || std::abs(nz) / norm < std::sqrt(0.5))
    return plane;
  // z' = -(nx x' + ny y' + d) / nz in centred coordinates; back to local ones.
  plane.slopeX = -nx / nz;
  plane.slopeY = -ny / nz;
  plane.offset = -d / nz + centre[2] - plane.slopeX * centre[0] - plane.slopeY * centre[1];
  plane.inliers = inliers.size();
  plane.fitted = true;
  return plane;
}

} // namespace trestle
