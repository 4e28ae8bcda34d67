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
  const LabelledMesh& mesh = caster.mesh();

  const double duration = o.maxFlightSeconds ? std::min(*o.maxFlightSeconds, path.duration())
                                             : path.duration();
  const int firingsPerTurn = static_cast<int>(std::lround(360.0 / s.azimuthStepDeg));
  const double firingRate = s.rotationHz * firingsPerTurn;
  const auto turns = static_cast<std::size_t>(std::ceil(duration * s.rotationHz));
  result.flightSeconds = double(turns) / s.rotationHz;

  const Platform platform(result.path, o.motion, o.seed);
  const RegistrationError registration(o.registration, o.seed);
  const Mat3 mount = rotY(o.motion.mountPitchDeg * kDeg);
  const std::uint64_t noiseSeed = mixSeed(o.seed ^ 0x4015eull);
  const double azimuth0 = SceneRandom(mixSeed(o.seed ^ 0xa2ull)).uniform(0, 360);

  // Beam directions in the sensor frame are fixed per (firing-in-turn, beam).
  std::vector<double> cosEl(s.beams), sinEl(s.beams);
  for (int b = 0; b < s.beams; ++b)
  {
    const double e = (s.lowestElevationDeg + s.elevationStepDeg * b) * kDeg;
    cosEl[b] = std::cos(e);
    sinEl[b] = std::sin(e);
  }
  const float cosGrazing = static_cast<float>(std::cos(s.grazingLimitDeg * kDeg));

  // The cloud is allocated for every ray returning and shrunk at the end: untouched pages cost
  // nothing, and scans are copied once, straight into their final place.
  const std::size_t maxPoints = turns * std::size_t(firingsPerTurn) * std::size_t(s.beams);
  PointCloud& c = result.cloud;
  c.resize(maxPoints);
  c.ensureLabels();
  float* outXyz = c.xyz();
  std::uint8_t* outCls = c.labels();
  float* outIntensity = c.addColumn("intensity", ScalarType::Float32).as<float>();
  double* outTime = c.addColumn("gps_time", ScalarType::Float64).as<double>();
  std::uint8_t* outRing = c.addColumn("ring", ScalarType::UInt8).as<std::uint8_t>();
  adviseHugePages(outXyz, 3 * maxPoints * sizeof(float));
  adviseHugePages(outCls, maxPoints);
  adviseHugePages(outIntensity, maxPoints * sizeof(float));
  adviseHugePages(outTime, maxPoints * sizeof(double));
  adviseHugePages(outRing, maxPoints);
  std::size_t written = 0;
  result.trajectory.resize(turns);

  // Azimuth of firing k within a turn, as a table (the spin is uniform).
  std::vector<double> cosAz(static_cast<std::size_t>(firingsPerTurn)), sinAz(cosAz.size());
  for (int f = 0; f < firingsPerTurn; ++f)
  {
    const double az = (azimuth0 + s.azimuthStepDeg * f) * kDeg;
    cosAz[static_cast<std::size_t>(f)] = std::cos(az);
    sinAz[static_cast<std::size_t>(f)] = std::sin(az);
  }
  // The attitude is evaluated every kPoseStride firings (0.44 ms): vibration at tens of Hz is
  // still sampled finely, and the trigonometry stops dominating the loop.
  constexpr int kPoseStride = 8;

  const std::size_t chunk = 32;
  std::vector<ScanBuffer> buffers(chunk);
  for (std::size_t first = 0; first < turns; first += chunk)
  {
    const std::size_t last = std::min(turns, first + chunk);
    tbb::parallel_for(first, last, [&](std::size_t turn) {
      ScanBuffer& buf = buffers[turn - first];
      buf.clear();
      const double turnStart = double(turn) / s.rotationHz;
      const PoseError err = registration.at(turnStart, turn);
      const Mat3 errRot = rotVec(err.rotation);
      {
        double pos[3];
        Attitude a{};
        platform.pose(turnStart, pos, a);
        result.trajectory[turn] = { turnStart, pos[0], pos[1], pos[2], a.roll / kDeg, a.pitch / kDeg,
          a.yaw / kDeg };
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
      for (int f = 0; f < firingsPerTurn; ++f)
      {
        const std::uint64_t firing = std::uint64_t(turn) * firingsPerTurn + std::uint64_t(f);
        const double t = double(firing) / firingRate;
        if (t > duration)
          break;
        if (f % kPoseStride == 0)
        {
          double vp[3];
          Attitude a{};
          platform.pose(t, vp, a);
          const Point3 smooth = result.path.position(t);
          for (int k = 0; k < 3; ++k)
            vibration[k] = vp[k] - smooth[k];
          sensor = rotZ(a.yaw) * rotY(a.pitch) * rotX(a.roll) * mount;
          estimated = errRot * sensor;
        }
        const Point3 onPath = result.path.position(t);
        const double pos[3] = { onPath[0] + vibration[0], onPath[1] + vibration[1], onPath[2] + vibration[2] };
        const double ca = cosAz[static_cast<std::size_t>(f)], sa = sinAz[static_cast<std::size_t>(f)];
        FastRandom noise(streamSeed(noiseSeed, firing));
        // One packet of 16 beams per cast (a 32-beam head fires two).
        for (int beam0 = 0; beam0 < s.beams; beam0 += 16)
        {
          const int beams = std::min(16, s.beams - beam0);
          double local[16][3];
          for (int b = 0; b < 16; ++b)
            rays.valid[b] = b < beams ? -1 : 0;
          for (int b = 0; b < beams; ++b)
          {
            local[b][0] = cosEl[beam0 + b] * ca;
            local[b][1] = cosEl[beam0 + b] * sa;
            local[b][2] = sinEl[beam0 + b];
            double w[3];
            sensor.apply(local[b], w);
            setRay(rays, b, pos, w);
          }
          caster.cast16(rays, hits, t); // moving vehicles where they are at t
          for (int b = 0; b < beams; ++b)
          {
            double measured;
            float cosInc, reflect;
            if (!measureHit(hits, rays, b, mesh, cosGrazing, s.detectionThreshold, s.rangeNoiseSigma,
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
    });
    // Scans in order, each one memcpy into its final place (in parallel: they do not overlap).
    std::vector<std::size_t> at(last - first + 1, written);
    for (std::size_t k = 0; k < last - first; ++k)
      at[k + 1] = at[k] + buffers[k].cls.size();
    tbb::parallel_for(std::size_t(0), last - first, [&](std::size_t k) {
      const ScanBuffer& b = buffers[k];
      const std::size_t at0 = at[k], n = b.cls.size();
      if (!n)
        return;
      std::memcpy(outXyz + 3 * at0, b.xyz.data(), 3 * n * sizeof(float));
      std::memcpy(outIntensity + at0, b.intensity.data(), n * sizeof(float));
      std::memcpy(outTime + at0, b.time.data(), n * sizeof(double));
      std::memcpy(outCls + at0, b.cls.data(), n);
      std::memcpy(outRing + at0, b.ring.data(), n);
    });
    written = at.back();
    reportProgress(progress, 0.95 * double(last) / double(std::max<std::size_t>(1, turns)));
  }
  result.raysCast = static_cast<std::size_t>(std::min(duration * firingRate, double(turns) * firingsPerTurn)) *
    static_cast<std::size_t>(s.beams);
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
