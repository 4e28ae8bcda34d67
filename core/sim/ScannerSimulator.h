#pragma once
// LiDAR sensors beyond the UAV's VLP-16, each with its own scan pattern, range noise, intensity
// scale and acquisition plan, so that simulated clouds look like the ones users bring:
//   vlp16          Velodyne VLP-16 on the paper's close inspection flight (LidarSimulator.h)
//   hdl32          a 32-beam spinning scanner (Velodyne HDL-32E's beam layout) on the same flight
//   livox          a Livox-like non-repetitive rosette (DJI Zenmuse L1/L2), nadir mapping lines
//   livox-oblique  the same scanner tilted 40 degrees, flown round the bridge looking at it
//   als            airborne nadir strips from a fixed-wing aircraft (5-50 points/m²), seen from
//                  above only, two overlapping strips
//   tls            static terrestrial stations around and under the bridge
// Every sensor returns the same columns: class, gps_time and (unless turned off) intensity, in
// the sensor's own scale (8-bit reflectance, 16-bit amplitude or 0-1 reflectance).

#include "core/sim/LidarSimulator.h"

#include <optional>
#include <string>
#include <vector>

namespace trestle::sim
{

enum class SensorKind
{
  Spinning,
  Rosette,
  Airborne,
  Terrestrial
};

struct SensorSpec
{
  const char* name;
  SensorKind kind;
  const char* description;
};

/// Every sensor the simulator knows, in the order `--sensor` lists them.
const std::vector<SensorSpec>& sensorCatalogue();
/// The sensor of that name, or nullptr.
const SensorSpec* findSensor(const std::string& name);
/// "vlp16, hdl32, ..." for messages.
std::string sensorNames();

struct ScanOptions
{
  std::string sensor = "vlp16";
  std::uint64_t seed = 0;
  /// ALS: points per m² on open ground (default 15; 5-50 in national programmes).
  double density = 0;
  /// Rosette and ALS: flight height above the deck in metres (default 45 m and 600 m).
  double altitude = 0;
  /// TLS: angular step of the stations in degrees (default 0.05: 9 mm at 10 m).
  double angularStepDeg = 0;
  /// False: the cloud has no intensity column, as many exports do not.
  bool intensity = true;
  /// Keep the first point per voxel of this size (m); 0 = every return.
  double outputVoxel = 0;
  /// Keep only points within this many metres of the bridge's footprint; 0 = all.
  double crop = 0;
  /// Moving sensors: stop after this many seconds of acquisition.
  std::optional<double> maxSeconds;
  /// The spinning sensors' options (platform motion, registration error, flight plan).
  LidarOptions uav;
};

/// The points whose horizontal position lies within `margin` metres of the bridge's footprint
/// (the faces of classes 1-3). Throws Error when the scene has no bridge faces.
PointCloud cropToBridge(const PointCloud& cloud, const LabelledMesh& mesh, double margin);

/// The sensor and its settings for bridge `seed` of a dataset: `sensor` pins one (its settings
/// still drawn), empty draws it too, every sensor equally often. Flight heights, ALS density and
/// TLS angular step are drawn in the ranges real surveys use; one cloud in five has no intensity.
/// Throws Error naming the sensors when `sensor` is not one.
ScanOptions drawScanOptions(std::uint64_t seed, const std::string& sensor = {});

/// The draw as JSON members for a manifest: "sensor": ..., "intensity": ..., and the settings the
/// sensor uses.
std::string describeScan(const ScanOptions& options);

/// Simulates `options.sensor` over the scene with its own plan. Throws Error naming the sensors
/// when the name is unknown, and on parameters out of range.
LidarResult simulateScan(const LabelledMesh& scene, const ScanOptions& options,
  Progress* progress = nullptr);

} // namespace trestle::sim
