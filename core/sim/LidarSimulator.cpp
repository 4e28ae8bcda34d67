#include "core/sim/LidarSimulator.h"

#include "core/io/HugePages.h"
#include "core/sim/BridgeLayout.h"
#include "core/sim/Random.h"
#include "core/sim/RayCaster.h"
#include "core/sim/ScanGeometry.h"
#include "core/sim/VoxelFilter.h"
#include "core/util/Error.h"
#include "core/util/Log.h"
#include "core/util/Progress.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace trestle::sim
{
using namespace detail;

std::string trajectoryCsv(const std::vector<TrajectorySample>& trajectory)
{
  std::string s = "gps_time,x,y,z,roll,pitch,yaw\n";
  char line[200];
  for (const auto& t : trajectory)
  {
    std::snprintf(line, sizeof line, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", t.time, t.x, t.y, t.z,
      t.roll, t.pitch, t.yaw);
    s += line;
  }
  return s;
}

namespace
{

/// What every turn of a spinning scan reads: the sensor, the flight, the registration error and
/// the beam and azimuth tables (the spin is uniform, so a firing's azimuth is a table entry).
struct SpinScan
{
  const RayCaster& caster;
  const Vlp16Model& s;
  const LidarResult& result; ///< its path
  const Platform& platform;
  const RegistrationError& registration;
  Mat3 mount;
  std::uint64_t noiseSeed = 0;
  double duration = 0;
  int firingsPerTurn = 0;
  double firingRate = 0;
  std::vector<double> cosEl{}, sinEl{}, cosAz{}, sinAz{};
  float cosGrazing = 0;
};

/// The attitude is evaluated every kPoseStride firings (0.44 ms): vibration at tens of Hz is
/// still sampled finely, and the trigonometry stops dominating the loop.
constexpr int kPoseStride = 8;

/// One firing's beams, 16 per packet (a 32-beam head fires two packets), into the turn's buffer.
void fireBeams(const SpinScan& scan, int f, double t, const double pos[3], const Mat3& sensor,
  const Mat3& estimated, const PoseError& err, FastRandom& noise, RayPacket16& rays,
  HitPacket16& hits, ScanBuffer& buf)
{
  const Vlp16Model& s = scan.s;
  const LabelledMesh& mesh = scan.caster.mesh();
  const double ca = scan.cosAz[static_cast<std::size_t>(f)], sa = scan.sinAz[static_cast<std::size_t>(f)];
  for (int beam0 = 0; beam0 < s.beams; beam0 += 16)
  {
    const int beams = std::min(16, s.beams - beam0);
    double local[16][3];
    for (int b = 0; b < 16; ++b)
      rays.valid[b] = b < beams ? -1 : 0;
    for (int b = 0; b < beams; ++b)
    {
      local[b][0] = scan.cosEl[beam0 + b] * ca;
      local[b][1] = scan.cosEl[beam0 + b] * sa;
      local[b][2] = scan.sinEl[beam0 + b];
      double w[3];
      sensor.apply(local[b], w);
      setRay(rays, b, pos, w);
    }
    scan.caster.cast16(rays, hits, t); // moving vehicles where they are at t
    for (int b = 0; b < beams; ++b)
    {
      double measured;
      float cosInc, reflect;
      if (!measureHit(hits, rays, b, mesh, scan.cosGrazing, s.detectionThreshold, s.rangeNoiseSigma,
            s.minRange, s.maxRange, noise, measured, cosInc, reflect))
        continue;
      const std::uint32_t face = hits.face[b];
      const double l[3] = { local[b][0] * measured, local[b][1] * measured, local[b][2] * measured };
      double p[3];
      estimated.apply(l, p);
      buf.xyz.push_back(static_cast<float>(pos[0] + err.translation[0] + p[0]));
      buf.xyz.push_back(static_cast<float>(pos[1] + err.translation[1] + p[1]));
      buf.xyz.push_back(static_cast<float>(pos[2] + err.translation[2] + p[2]));
      buf.intensity.push_back(std::min(255.0f, 255.0f * reflect * (0.25f + 0.75f * cosInc)));
      buf.time.push_back(t);
      buf.cls.push_back(mesh.faceClass()[face]);
      buf.ring.push_back(static_cast<std::uint8_t>(beam0 + b));
    }
  }
}

/// One turn of the head: its trajectory sample and the returns of its firings.
void scanTurn(const SpinScan& scan, std::size_t turn, ScanBuffer& buf, TrajectorySample& sample)
{
  const Vlp16Model& s = scan.s;
  buf.clear();
  const double turnStart = double(turn) / s.rotationHz;
  const PoseError err = scan.registration.at(turnStart, turn);
  const Mat3 errRot = rotVec(err.rotation);
  {
    double pos[3];
    Attitude a{};
    scan.platform.pose(turnStart, pos, a);
    sample = { turnStart, pos[0], pos[1], pos[2], a.roll / kDeg, a.pitch / kDeg, a.yaw / kDeg };
  }
  RayPacket16 rays;
  HitPacket16 hits;
  for (int b = 0; b < 16; ++b)
  {
    rays.tnear[b] = static_cast<float>(s.minRange);
    rays.tfar[b] = static_cast<float>(s.maxRange);
  }
  Mat3 sensor = Mat3::identity(), estimated = Mat3::identity();
  double vibration[3] = { 0, 0, 0 };
  for (int f = 0; f < scan.firingsPerTurn; ++f)
  {
    const std::uint64_t firing = std::uint64_t(turn) * scan.firingsPerTurn + std::uint64_t(f);
    const double t = double(firing) / scan.firingRate;
    if (t > scan.duration)
      break;
    if (f % kPoseStride == 0)
    {
      double vp[3];
      Attitude a{};
      scan.platform.pose(t, vp, a);
      const Point3 smooth = scan.result.path.position(t);
      for (int k = 0; k < 3; ++k)
        vibration[k] = vp[k] - smooth[k];
      sensor = rotZ(a.yaw) * rotY(a.pitch) * rotX(a.roll) * scan.mount;
      estimated = errRot * sensor;
    }
    const Point3 onPath = scan.result.path.position(t);
    const double pos[3] = { onPath[0] + vibration[0], onPath[1] + vibration[1], onPath[2] + vibration[2] };
    FastRandom noise(streamSeed(scan.noiseSeed, firing));
    fireBeams(scan, f, t, pos, sensor, estimated, err, noise, rays, hits, buf);
  }
}

/// The output columns, allocated for every ray returning (shrunk at the end: untouched pages
/// cost nothing, and scans are copied once, straight into their final place).
struct ScanColumns
{
  float* xyz = nullptr;
  std::uint8_t* cls = nullptr;
  float* intensity = nullptr;
  double* time = nullptr;
  std::uint8_t* ring = nullptr;
};

ScanColumns allocateScanCloud(PointCloud& c, std::size_t maxPoints)
{
  c.resize(maxPoints);
  c.ensureLabels();
  ScanColumns out;
  out.xyz = c.xyz();
  out.cls = c.labels();
  out.intensity = c.addColumn("intensity", ScalarType::Float32).as<float>();
  out.time = c.addColumn("gps_time", ScalarType::Float64).as<double>();
  out.ring = c.addColumn("ring", ScalarType::UInt8).as<std::uint8_t>();
  adviseHugePages(out.xyz, 3 * maxPoints * sizeof(float));
  adviseHugePages(out.cls, maxPoints);
  adviseHugePages(out.intensity, maxPoints * sizeof(float));
  adviseHugePages(out.time, maxPoints * sizeof(double));
  adviseHugePages(out.ring, maxPoints);
  return out;
}

/// Scans in order, each one memcpy into its final place (in parallel: they do not overlap).
std::size_t placeScans(const std::vector<ScanBuffer>& buffers, std::size_t count, std::size_t written,
  const ScanColumns& out)
{
  std::vector<std::size_t> at(count + 1, written);
  for (std::size_t k = 0; k < count; ++k)
    at[k + 1] = at[k] + buffers[k].cls.size();
  tbb::parallel_for(std::size_t(0), count, [&](std::size_t k) {
    const ScanBuffer& b = buffers[k];
    const std::size_t at0 = at[k], n = b.cls.size();
    if (!n)
      return;
    std::memcpy(out.xyz + 3 * at0, b.xyz.data(), 3 * n * sizeof(float));
    std::memcpy(out.intensity + at0, b.intensity.data(), n * sizeof(float));
    std::memcpy(out.time + at0, b.time.data(), n * sizeof(double));
    std::memcpy(out.cls + at0, b.cls.data(), n);
    std::memcpy(out.ring + at0, b.ring.data(), n);
  });
  return at.back();
}

} // namespace

LidarResult simulateLidarAlong(const RayCaster& caster, FlightPath path, const LidarOptions& o,
  Progress* progress)
{
  const Vlp16Model& s = o.sensor;
  if (s.beams < 1 || s.beams > 64)
    throw Error("the sensor model must have 1 to 64 beams");
  if (!(s.rotationHz > 0) || !(s.azimuthStepDeg > 0) || !(s.maxRange > s.minRange))
    throw Error("the sensor model needs a positive rotation rate, azimuth step and range");
  LidarResult result;
  result.warnings = path.checkAndRepair(caster, o.pathClearance);
  for (const auto& w : result.warnings)
    log::warning(w);
  result.path = path;

  const Platform platform(result.path, o.motion, o.seed);
  const RegistrationError registration(o.registration, o.seed);
  SpinScan scan{ caster, s, result, platform, registration, rotY(o.motion.mountPitchDeg * kDeg) };
  scan.noiseSeed = mixSeed(o.seed ^ 0x4015eull);
  scan.duration = o.maxFlightSeconds ? std::min(*o.maxFlightSeconds, path.duration()) : path.duration();
  scan.firingsPerTurn = static_cast<int>(std::lround(360.0 / s.azimuthStepDeg));
  scan.firingRate = s.rotationHz * scan.firingsPerTurn;
  const auto turns = static_cast<std::size_t>(std::ceil(scan.duration * s.rotationHz));
  result.flightSeconds = double(turns) / s.rotationHz;
  const double azimuth0 = SceneRandom(mixSeed(o.seed ^ 0xa2ull)).uniform(0, 360);
  // Beam directions in the sensor frame are fixed per (firing-in-turn, beam).
  scan.cosEl.resize(s.beams), scan.sinEl.resize(s.beams);
  for (int b = 0; b < s.beams; ++b)
  {
    const double e = (s.lowestElevationDeg + s.elevationStepDeg * b) * kDeg;
    scan.cosEl[b] = std::cos(e);
    scan.sinEl[b] = std::sin(e);
  }
  scan.cosGrazing = static_cast<float>(std::cos(s.grazingLimitDeg * kDeg));
  scan.cosAz.resize(static_cast<std::size_t>(scan.firingsPerTurn));
  scan.sinAz.resize(scan.cosAz.size());
  for (int f = 0; f < scan.firingsPerTurn; ++f)
  {
    const double az = (azimuth0 + s.azimuthStepDeg * f) * kDeg;
    scan.cosAz[static_cast<std::size_t>(f)] = std::cos(az);
    scan.sinAz[static_cast<std::size_t>(f)] = std::sin(az);
  }

  const std::size_t maxPoints = turns * std::size_t(scan.firingsPerTurn) * std::size_t(s.beams);
  const ScanColumns out = allocateScanCloud(result.cloud, maxPoints);
  std::size_t written = 0;
  result.trajectory.resize(turns);
  const std::size_t chunk = 32;
  std::vector<ScanBuffer> buffers(chunk);
  for (std::size_t first = 0; first < turns; first += chunk)
  {
    const std::size_t last = std::min(turns, first + chunk);
    tbb::parallel_for(first, last, [&](std::size_t turn) {
      scanTurn(scan, turn, buffers[turn - first], result.trajectory[turn]);
    });
    written = placeScans(buffers, last - first, written, out);
    reportProgress(progress, 0.95 * double(last) / double(std::max<std::size_t>(1, turns)));
  }
  result.raysCast = static_cast<std::size_t>(
    std::min(scan.duration * scan.firingRate, double(turns) * scan.firingsPerTurn)) *
    static_cast<std::size_t>(s.beams);
  PointCloud& c = result.cloud;
  c.resize(written);
  c.metadata()["synthetic.method"] = "uav-lidar (" + s.name + ")";
  c.metadata()["synthetic.seed"] = std::to_string(o.seed);
  if (o.outputVoxel > 0)
    result.cloud = voxelDownsample(result.cloud, o.outputVoxel);
  reportProgress(progress, 1.0);
  return result;
}

LidarResult simulateUavLidar(const LabelledMesh& scene, const LidarOptions& options, Progress* progress)
{
  const BridgeLayout layout = estimateBridgeLayout(scene);
  const RayCaster caster(scene);
  FlightPath path = planFlightPath(layout, caster, options.plan);
  if (options.passes > 1)
  {
    std::vector<Point3> w = path.waypoints();
    const std::vector<Point3> once = w;
    for (int p = 1; p < options.passes; ++p)
      if (p % 2)
        w.insert(w.end(), once.rbegin() + 1, once.rend());
      else
        w.insert(w.end(), once.begin() + 1, once.end());
    path = FlightPath(std::move(w), path.speed());
  }
  return simulateLidarAlong(caster, std::move(path), options, progress);
}

} // namespace trestle::sim
