#pragma once
// Simulated UAV-mounted LiDAR: a Velodyne VLP-16 on a multicopter flying a FlightPath past the
// scene, every beam ray cast with Embree (occlusion by all geometry), Gaussian range noise, no
// return past range, on grazing hits or from too weak a surface, tilt and vibration of the
// platform, and the registration error SLAM leaves. The output is the registered cloud with
// class, intensity, gps_time and ring, plus the trajectory.

#include "core/cloud/PointCloud.h"
#include "core/mesh/LabelledMesh.h"
#include "core/sim/FlightPath.h"
#include "core/sim/RegistrationError.h"

#include <optional>
#include <string>
#include <vector>

namespace trestle
{
class Progress;
}

namespace trestle::sim
{

class RayCaster;

/// A spinning multi-beam scanner, by default the Velodyne VLP-16 (Puck) as its data sheet gives
/// it: `beams` (up to 64) evenly spaced in elevation, spinning at `rotationHz`.
struct Vlp16Model
{
  std::string name = "VLP-16";
  int beams = 16;
  double lowestElevationDeg = -15;
  double elevationStepDeg = 2;
  double rotationHz = 10;
  double azimuthStepDeg = 0.2; ///< 1800 firings per turn: 288 k points/s at 10 Hz
  double maxRange = 100;
  double minRange = 0.5;
  double rangeNoiseSigma = 0.008; ///< m (the paper's Gaussian noise)
  double grazingLimitDeg = 85; ///< no return when the incidence angle is larger
  /// Returns weaker than this (reflectivity · cos(incidence) · (25 m / range)²) are lost.
  double detectionThreshold = 0.002;
};

struct PlatformMotion
{
  double mountPitchDeg = 0; ///< tilt of the sensor's spin axis from vertical, about body y
  double cruisePitchDeg = 3; ///< nose-down tilt while flying
  double wobbleDeg = 0.8; ///< slow attitude wobble (wind, control)
  double wobbleHz = 0.3;
  double vibrationDeg = 0.06; ///< motor / frame vibration
  double vibrationHz = 38;
  double vibrationPosition = 0.003; ///< m
};

struct LidarOptions
{
  Vlp16Model sensor;
  PlatformMotion motion;
  RegistrationErrorModel registration;
  FlightPlanOptions plan;
  std::uint64_t seed = 0;
  /// The planned path is flown this many times, alternately forwards and backwards (long
  /// flights for benchmarks; the paper's real flights took 273–782 s).
  int passes = 1;
  /// Stop after this many seconds of flight (the whole path when unset).
  std::optional<double> maxFlightSeconds;
  /// Side of the output voxel grid (keeps the first point per voxel, as a SLAM map filter
  /// does); 0 = every return.
  double outputVoxel = 0;
  /// Distance the path must keep from any geometry; closer parts are moved with a warning.
  double pathClearance = 0.8;
};

struct TrajectorySample
{
  double time = 0;
  double x = 0, y = 0, z = 0;
  double roll = 0, pitch = 0, yaw = 0; ///< degrees
};

struct LidarResult
{
  PointCloud cloud;
  FlightPath path;
  std::vector<TrajectorySample> trajectory; ///< 10 Hz, one per scan
  std::vector<std::string> warnings;
  std::size_t raysCast = 0;
  double flightSeconds = 0;
};

/// Plans the paper's path over the scene (BridgeLayout + planFlightPath, repaired with
/// checkAndRepair) and flies it. Throws Error when the scene has no superstructure.
LidarResult simulateUavLidar(const LabelledMesh& scene, const LidarOptions& options,
  Progress* progress = nullptr);

/// Flies a given path (checked and repaired first) over a prepared caster.
LidarResult simulateLidarAlong(const RayCaster& caster, FlightPath path, const LidarOptions& options,
  Progress* progress = nullptr);

/// Writes the trajectory as CSV: gps_time,x,y,z,roll,pitch,yaw.
std::string trajectoryCsv(const std::vector<TrajectorySample>& trajectory);

} // namespace trestle::sim
