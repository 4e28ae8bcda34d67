// The rosette, airborne and terrestrial sensors: one ray per firing, cast 16 firings at a time.
// An acquisition is a list of segments (a mapping flight, an ALS strip, a TLS station); each
// segment is cut into blocks of firings that are simulated in parallel and copied into the cloud
// in order, so the output is the same bytes for the same seed on any number of threads.
#include "core/sim/ScannerSimulator.h"

#include "core/sim/BridgeLayout.h"
#include "core/sim/ScanGeometry.h"
#include "core/sim/VoxelFilter.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <tbb/parallel_for.h>

#include <cstdio>
#include <cstring>

namespace trestle::sim
{
using namespace detail;

namespace
{
/// One part of an acquisition: a moving platform along `path`, or a station (a path of one
/// waypoint that does not move).
struct Segment
{
  FlightPath path;
  bool moving = true;
  double startTime = 0; ///< gps_time of its first firing
  double seconds = 0;   ///< how long it fires
  double yawDeg = 0;    ///< stations: heading of azimuth 0
};

/// How a sensor points its one ray per firing, and what it measures.
struct Pattern
{
  SensorKind kind = SensorKind::Rosette;
  double rate = 240000;       ///< firings per second
  double halfFovRad = 0.614;  ///< rosette cone / ALS swath half angle
  double tanHalfFov = 0.706;
  double f1 = 0, f2 = 0;      ///< rosette prism rates (Hz); ALS mirror rate in f1
  double stepRad = 0;         ///< TLS angular step
  double minElevRad = 0, maxElevRad = 0;
  std::uint64_t rows = 1;     ///< TLS: firings per vertical line
  double minRange = 1, maxRange = 200, sigma = 0.02, grazingDeg = 85, threshold = 0.002;
  Mat3 mount = Mat3::identity(); ///< sensor frame in the platform frame

  /// Unit direction of firing `i` of a segment (fired at `t` seconds into it), sensor frame.
  void direction(std::uint64_t i, double t, double d[3]) const
  {
    switch (kind)
    {
      case SensorKind::Rosette:
      {
        // Two counter-rotating prisms at rates with an irrational ratio: the pattern never
        // repeats and fills the cone as the scan goes on (Livox's non-repetitive scanning). The
        // two deflections add on the image plane of the boresight.
        const double a1 = 2 * kPi * f1 * t, a2 = -2 * kPi * f2 * t;
        const double ox = 0.5 * tanHalfFov * (std::cos(a1) + std::cos(a2));
        const double oy = 0.5 * tanHalfFov * (std::sin(a1) + std::sin(a2));
        const double norm = 1 / std::sqrt(ox * ox + oy * oy + 1);
        d[0] = ox * norm;
        d[1] = oy * norm;
        d[2] = -norm;
        return;
      }
      case SensorKind::Airborne:
      {
        // An oscillating mirror sweeps across track in a zig-zag.
        const double phase = std::fmod(f1 * t, 1.0);
        const double tri = phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase;
        const double a = halfFovRad * tri;
        d[0] = 0;
        d[1] = std::sin(a);
        d[2] = -std::cos(a);
        return;
      }
      default:
      {
        const auto column = static_cast<double>(i / rows), row = static_cast<double>(i % rows);
        const double az = column * stepRad, el = minElevRad + row * stepRad;
        d[0] = std::cos(el) * std::cos(az);
        d[1] = std::cos(el) * std::sin(az);
        d[2] = std::sin(el);
        return;
      }
    }
  }

  /// The sensor's intensity for a return: 8-bit reflectance (rosette), 16-bit amplitude falling
  /// with range (ALS), reflectance in [0, 1] (TLS).
  float intensity(float reflect, float cosInc, double range, FastRandom& noise) const
  {
    switch (kind)
    {
      case SensorKind::Rosette:
        return std::clamp(200.0f * reflect * (0.4f + 0.6f * cosInc) +
                            4.0f * static_cast<float>(noise.normal()), 0.0f, 255.0f);
      case SensorKind::Airborne:
      {
        const double fall = (600.0 / range) * (600.0 / range);
        return static_cast<float>(std::clamp(
          45000.0 * reflect * cosInc * fall * (1 + 0.05 * noise.normal()), 0.0, 65535.0));
      }
      default:
        return std::clamp(reflect * (0.3f + 0.7f * cosInc) + 0.01f * static_cast<float>(noise.normal()),
                          0.0f, 1.0f);
    }
  }
};

constexpr std::uint64_t kBlockFirings = 1u << 15;

struct Acquisition
{
  Pattern pattern;
  std::vector<Segment> segments;
  PlatformMotion motion;
  RegistrationErrorModel registration;
};

/// Fires block `block` of a segment into `buf`.
void fireBlock(const RayCaster& caster, const Acquisition& a, const Segment& seg,
  const Platform* platform, const RegistrationError& registration, std::uint64_t segIndex,
  std::uint64_t block, std::uint64_t seed, ScanBuffer& buf)
{
  const Pattern& p = a.pattern;
  const LabelledMesh& mesh = caster.mesh();
  const auto total = static_cast<std::uint64_t>(seg.seconds * p.rate);
  const std::uint64_t begin = block * kBlockFirings, end = std::min(total, begin + kBlockFirings);
  const float cosGrazing = static_cast<float>(std::cos(p.grazingDeg * kDeg));
  const double blockTime = double(begin) / p.rate;
  const PoseError err = registration.at(seg.startTime + blockTime, segIndex * 1000003u + block);
  const Mat3 errRot = rotVec(err.rotation);
  FastRandom noise(streamSeed(seed, segIndex * 0x100000000ull + block));
  RayPacket16 rays;
  HitPacket16 hits;
  Mat3 sensor = Mat3::identity(), estimated = Mat3::identity();
  double pos[3] = { seg.path.waypoints().front()[0], seg.path.waypoints().front()[1],
                    seg.path.waypoints().front()[2] };
  if (!seg.moving)
  {
    sensor = rotZ(seg.yawDeg * kDeg) * p.mount;
    estimated = errRot * sensor;
  }
  double local[16][3];
  double when[16];
  for (std::uint64_t i0 = begin; i0 < end; i0 += 16)
  {
    const int n = static_cast<int>(std::min<std::uint64_t>(16, end - i0));
    for (int b = 0; b < 16; ++b)
    {
      rays.valid[b] = b < n ? -1 : 0;
      rays.tnear[b] = static_cast<float>(p.minRange);
      rays.tfar[b] = static_cast<float>(p.maxRange);
    }
    if (seg.moving)
    {
      Attitude att{};
      platform->pose(double(i0) / p.rate, pos, att);
      sensor = rotZ(att.yaw) * rotY(att.pitch) * rotX(att.roll) * p.mount;
      estimated = errRot * sensor; // where the registration puts the sensor
    }
    for (int b = 0; b < n; ++b)
    {
      when[b] = double(i0 + std::uint64_t(b)) / p.rate;
      p.direction(i0 + std::uint64_t(b), when[b], local[b]);
      double w[3];
      sensor.apply(local[b], w);
      setRay(rays, b, pos, w);
    }
    caster.cast16(rays, hits, seg.startTime + when[0]);
    for (int b = 0; b < n; ++b)
    {
      double measured;
      float cosInc, reflect;
      if (!measureHit(hits, rays, b, mesh, cosGrazing, p.threshold, p.sigma, p.minRange, p.maxRange,
            noise, measured, cosInc, reflect))
        continue;
      // Water takes in the near infrared: a nadir look at a river returns nothing from it.
      if (static_cast<SurfaceMaterial>(mesh.faceMaterial()[hits.face[b]]) == SurfaceMaterial::Water &&
          p.kind != SensorKind::Terrestrial)
        continue;
      double l[3] = { local[b][0] * measured, local[b][1] * measured, local[b][2] * measured };
      double q[3];
      estimated.apply(l, q);
      buf.xyz.push_back(static_cast<float>(pos[0] + err.translation[0] + q[0]));
      buf.xyz.push_back(static_cast<float>(pos[1] + err.translation[1] + q[1]));
      buf.xyz.push_back(static_cast<float>(pos[2] + err.translation[2] + q[2]));
      buf.intensity.push_back(p.intensity(reflect, cosInc, measured, noise));
      buf.time.push_back(seg.startTime + when[b]);
      buf.cls.push_back(mesh.faceClass()[hits.face[b]]);
      buf.ring.push_back(0);
    }
  }
}

LidarResult acquire(const RayCaster& caster, const Acquisition& a, const ScanOptions& o,
  Progress* progress)
{
  LidarResult result;
  const RegistrationError registration(a.registration, o.seed);
  std::uint64_t blocksTotal = 0, blocksDone = 0, firingsTotal = 0;
  for (const Segment& seg : a.segments)
  {
    const auto firings = static_cast<std::uint64_t>(seg.seconds * a.pattern.rate);
    firingsTotal += firings;
    blocksTotal += (firings + kBlockFirings - 1) / kBlockFirings;
  }
  // As for the VLP-16: the cloud is allocated for every ray returning and shrunk at the end
  // (untouched pages cost nothing), and blocks are copied once, straight into their place.
  PointCloud& c = result.cloud;
  c.resize(static_cast<std::size_t>(firingsTotal));
  c.ensureLabels();
  float* intensity = o.intensity ? c.addColumn("intensity", ScalarType::Float32).as<float>() : nullptr;
  double* time = c.addColumn("gps_time", ScalarType::Float64).as<double>();
  float* xyz = c.xyz();
  std::uint8_t* cls = c.labels();
  std::size_t written = 0;
  constexpr std::size_t kParallelBlocks = 16;
  std::vector<ScanBuffer> buffers(kParallelBlocks);
  for (std::size_t s = 0; s < a.segments.size(); ++s)
  {
    const Segment& seg = a.segments[s];
    const Platform platform(seg.path, a.motion, o.seed + s);
    const auto firings = static_cast<std::uint64_t>(seg.seconds * a.pattern.rate);
    const std::uint64_t blocks = (firings + kBlockFirings - 1) / kBlockFirings;
    for (std::uint64_t b0 = 0; b0 < blocks; b0 += kParallelBlocks)
    {
      const std::uint64_t b1 = std::min(blocks, b0 + kParallelBlocks);
      tbb::parallel_for(b0, b1, [&](std::uint64_t b) {
        ScanBuffer& buf = buffers[b - b0];
        buf.clear();
        fireBlock(caster, a, seg, &platform, registration, s, b, mixSeed(o.seed ^ 0x5ca7ull), buf);
      });
      for (std::uint64_t b = b0; b < b1; ++b)
      {
        const ScanBuffer& buf = buffers[b - b0];
        const std::size_t k = buf.cls.size();
        std::memcpy(xyz + 3 * written, buf.xyz.data(), 3 * k * sizeof(float));
        std::memcpy(cls + written, buf.cls.data(), k);
        std::memcpy(time + written, buf.time.data(), k * sizeof(double));
        if (intensity)
          std::memcpy(intensity + written, buf.intensity.data(), k * sizeof(float));
        written += k;
      }
      result.raysCast += static_cast<std::size_t>(std::min(firings, b1 * kBlockFirings) - b0 * kBlockFirings);
      blocksDone += b1 - b0;
      reportProgress(progress, 0.95 * double(blocksDone) / double(std::max<std::uint64_t>(1, blocksTotal)));
    }
    result.flightSeconds += seg.seconds;
    // The trajectory: the platform every 0.1 s, or the station once.
    for (double t = 0; t <= seg.seconds; t += 0.1)
    {
      double pos[3];
      Attitude att{};
      platform.pose(t, pos, att);
      if (!seg.moving)
        att = { 0, 0, seg.yawDeg * kDeg };
      result.trajectory.push_back({ seg.startTime + t, pos[0], pos[1], pos[2], att.roll / kDeg,
                                    att.pitch / kDeg, att.yaw / kDeg });
      if (!seg.moving)
        break;
    }
  }
  c.resize(written);
  if (!a.segments.empty())
    result.path = a.segments.front().path;
  if (o.outputVoxel > 0)
    result.cloud = voxelDownsample(result.cloud, o.outputVoxel);
  reportProgress(progress, 1.0);
  return result;
}

/// Across and along in the layout's frame to world x, y.
Point3 world(const BridgeLayout& L, double along, double across, double z)
{
  return L.alongY ? Point3{ across, along, z } : Point3{ along, across, z };
}

/// Nadir or oblique mapping lines of a UAV with a rosette scanner.
Acquisition planRosette(const BridgeLayout& L, const ScanOptions& o, bool oblique)
{
  Acquisition a;
  Pattern& p = a.pattern;
  p.kind = SensorKind::Rosette;
  p.rate = 240000;
  p.halfFovRad = 35.2 * kDeg;
  p.tanHalfFov = std::tan(p.halfFovRad);
  p.f1 = 121.7;
  p.f2 = 121.7 * 0.6180339887;
  p.minRange = 1;
  p.maxRange = 250;
  p.sigma = 0.02;
  p.threshold = 0.0004;
  const double h = o.altitude > 0 ? o.altitude : 45;
  const double speed = 6;
  const double top = L.topZ + h;
  const double runOut = 25 + h * std::tan(p.halfFovRad);
  const double start = L.alongMin - runOut, end = L.alongMax + runOut;
  std::vector<Point3> w;
  if (oblique)
  {
    // Both sides, looking right at the bridge: out along one side, back along the other.
    const double tilt = 40 * kDeg, offset = h * std::tan(tilt);
    p.mount = rotX(-tilt);
    w = { world(L, start, L.acrossMax + offset, top), world(L, end, L.acrossMax + offset, top),
          world(L, end, L.acrossMin - offset, top), world(L, start, L.acrossMin - offset, top) };
  }
  else
  {
    const double swath = 2 * h * std::tan(p.halfFovRad), spacing = 0.4 * swath;
    bool forward = true;
    for (double across = L.acrossMin - 15; across <= L.acrossMax + 15 + 1e-9; across += spacing)
    {
      w.push_back(world(L, forward ? start : end, across, top));
      w.push_back(world(L, forward ? end : start, across, top));
      forward = !forward;
    }
  }
  Segment s{ FlightPath(w, speed), true, 0, 0, 0 };
  s.seconds = o.maxSeconds ? std::min(*o.maxSeconds, s.path.duration()) : s.path.duration();
  a.segments.push_back(std::move(s));
  a.motion.cruisePitchDeg = 2;
  a.motion.wobbleDeg = 0.3; // a gimbal-stabilised payload
  a.motion.vibrationDeg = 0.02;
  a.registration.driftTranslation = 0.03; // RTK positioning
  a.registration.driftVertical = 0.03;
  a.registration.scanTranslationSigma = 0.005;
  return a;
}

/// Two overlapping strips of a fixed-wing ALS flight at `altitude` over the scene.
Acquisition planAirborne(const LabelledMesh& scene, const BridgeLayout& L, const ScanOptions& o)
{
  Acquisition a;
  Pattern& p = a.pattern;
  p.kind = SensorKind::Airborne;
  p.halfFovRad = 20 * kDeg;
  p.f1 = 70;
  p.minRange = 50;
  p.maxRange = 3000;
  p.sigma = 0.03;
  p.threshold = 0.00005;
  const double h = o.altitude > 0 ? o.altitude : 600;
  const double density = o.density > 0 ? o.density : 15;
  if (!(density >= 0.5 && density <= 200))
    throw Error("ALS density " + std::to_string(density) + " points/m² is out of range (0.5 to 200)");
  const double speed = 60, swath = 2 * h * std::tan(p.halfFovRad);
  p.rate = density * speed * swath;
  const auto b = scene.bounds();
  // Strips along the bridge, 30 % of a swath apart, flown in opposite directions.
  const double along0 = (L.alongY ? b[1] : b[0]) - 20, along1 = (L.alongY ? b[4] : b[3]) + 20;
  const double centre = L.acrossCentre();
  double start = 0;
  for (int strip = 0; strip < 2; ++strip)
  {
    const double across = centre + (strip == 0 ? -0.35 : 0.35) * swath;
    const double z = L.topZ + h;
    std::vector<Point3> w = { world(L, strip ? along1 : along0, across, z),
                              world(L, strip ? along0 : along1, across, z) };
    Segment s{ FlightPath(w, speed), true, start, 0, 0 };
    s.seconds = s.path.duration();
    start += s.seconds + 120; // the turn between strips
    a.segments.push_back(std::move(s));
  }
  a.motion.cruisePitchDeg = 0;
  a.motion.wobbleDeg = 0.2;
  a.motion.vibrationDeg = 0.005;
  a.motion.vibrationPosition = 0;
  a.registration.driftTranslation = 0.05; // GNSS/INS over a strip
  a.registration.driftVertical = 0.04;
  a.registration.driftRotationDeg = 0.005;
  a.registration.scanTranslationSigma = 0.002;
  return a;
}

/// Height of the ground (any face) under a point, or `fallback`.
double groundUnder(const RayCaster& caster, double x, double y, double fromZ, double fallback)
{
  const float o[3] = { float(x), float(y), float(fromZ) };
  const float down[3] = { 0, 0, -1 };
  const RayHit h = caster.cast(o, down, 200.0f);
  return h.hit ? fromZ - h.distance : fallback;
}

/// Stations on both sides of the bridge, a third and two thirds along it, and one under the
/// deck in the middle of each span that has room for a tripod.
Acquisition planTerrestrial(const RayCaster& caster, const BridgeLayout& L, const ScanOptions& o)
{
  Acquisition a;
  Pattern& p = a.pattern;
  p.kind = SensorKind::Terrestrial;
  p.stepRad = (o.angularStepDeg > 0 ? o.angularStepDeg : 0.05) * kDeg;
  if (!(o.angularStepDeg == 0 || (o.angularStepDeg >= 0.01 && o.angularStepDeg <= 1)))
    throw Error("TLS angular step " + std::to_string(o.angularStepDeg) +
                " degrees is out of range (0.01 to 1)");
  p.minElevRad = -60 * kDeg;
  p.maxElevRad = 90 * kDeg;
  p.rows = static_cast<std::uint64_t>((p.maxElevRad - p.minElevRad) / p.stepRad) + 1;
  p.rate = 1e6;
  p.minRange = 0.6;
  p.maxRange = 150;
  p.grazingDeg = 88; // a tripod's view of the ground reaches some 45 m
  p.sigma = 0.003;
  p.threshold = 0.0001;
  const double columns = std::floor(2 * kPi / p.stepRad);
  const double seconds = columns * double(p.rows) / p.rate;
  std::vector<std::pair<double, double>> spots; // (along, across)
  const double len = L.alongMax - L.alongMin;
  const double side = 12 + 0.15 * (L.acrossMax - L.acrossMin);
  for (const double f : { 1.0 / 3, 2.0 / 3 })
  {
    spots.push_back({ L.alongMin + f * len, L.acrossMin - side });
    spots.push_back({ L.alongMin + (1 - f) * len, L.acrossMax + side });
  }
  for (std::size_t i = 0; i + 1 < L.substructure.size(); ++i)
  {
    const double mid = 0.5 * (L.substructure[i].alongMax + L.substructure[i + 1].alongMin);
    if (L.bottomZ - L.groundZ > 3)
      spots.push_back({ mid, L.acrossCentre() + 0.3 * (L.acrossMax - L.acrossMin) });
  }
  double start = 0;
  int k = 0;
  for (const auto& [along, across] : spots)
  {
    const Point3 top = world(L, along, across, L.bottomZ - 0.5);
    const double ground = groundUnder(caster, top[0], top[1], top[2], L.groundZ);
    Segment s{ FlightPath({ { top[0], top[1], ground + 1.6 } }, 1), false, start, seconds,
               37.0 * k++ };
    start += seconds + 600; // moving and levelling the tripod
    a.segments.push_back(std::move(s));
  }
  a.registration.driftTranslation = 0; // target-based registration: a small error per station
  a.registration.driftVertical = 0;
  a.registration.driftRotationDeg = 0;
  a.registration.scanTranslationSigma = 0.003;
  a.registration.scanRotationSigmaDeg = 0.003;
  return a;
}

LidarResult simulateSpinning(const LabelledMesh& scene, const ScanOptions& o, bool hdl32,
  Progress* progress)
{
  LidarOptions lo = o.uav;
  lo.seed = o.seed;
  lo.outputVoxel = o.outputVoxel;
  if (o.maxSeconds)
    lo.maxFlightSeconds = o.maxSeconds;
  if (hdl32)
  {
    // Velodyne HDL-32E: 32 beams from -30.67 to +10.67 degrees, 2 cm range accuracy.
    lo.sensor.name = "HDL-32E";
    lo.sensor.beams = 32;
    lo.sensor.lowestElevationDeg = -30.67;
    lo.sensor.elevationStepDeg = 4.0 / 3.0;
    lo.sensor.azimuthStepDeg = 0.16;
    lo.sensor.rangeNoiseSigma = 0.02;
  }
  LidarResult r = simulateUavLidar(scene, lo, progress);
  if (!o.intensity)
    r.cloud.takeColumn("intensity");
  return r;
}
} // namespace

const std::vector<SensorSpec>& sensorCatalogue()
{
  static const std::vector<SensorSpec> list = {
    { "vlp16", SensorKind::Spinning, "Velodyne VLP-16 on the paper's UAV inspection flight" },
    { "hdl32", SensorKind::Spinning, "32-beam spinning scanner on the same flight" },
    { "livox", SensorKind::Rosette, "Livox-like rosette scanner (DJI L1/L2), nadir mapping lines" },
    { "livox-oblique", SensorKind::Rosette, "the rosette scanner tilted 40 degrees, round the bridge" },
    { "als", SensorKind::Airborne, "airborne nadir strips, 5-50 points/m2, seen from above only" },
    { "tls", SensorKind::Terrestrial, "static terrestrial stations around and under the bridge" },
  };
  return list;
}

const SensorSpec* findSensor(const std::string& name)
{
  for (const auto& s : sensorCatalogue())
    if (name == s.name)
      return &s;
  return nullptr;
}

std::string sensorNames()
{
  std::string names;
  for (const auto& s : sensorCatalogue())
    names += std::string(names.empty() ? "" : ", ") + s.name;
  return names;
}

PointCloud cropToBridge(const PointCloud& cloud, const LabelledMesh& mesh, double margin)
{
  const auto& origin = cloud.origin();
  float lo[2] = { 1e30f, 1e30f }, hi[2] = { -1e30f, -1e30f };
  for (std::size_t f = 0; f < mesh.faceCount(); ++f)
    if (mesh.faceClass()[f] >= 1 && mesh.faceClass()[f] <= 3)
      for (int k = 0; k < 3; ++k)
      {
        const auto v = mesh.vertex(mesh.triangles()[3 * f + k]);
        for (int a = 0; a < 2; ++a)
        {
          lo[a] = std::min(lo[a], v[a]);
          hi[a] = std::max(hi[a], v[a]);
        }
      }
  if (lo[0] > hi[0])
    throw Error("cropping to the bridge needs bridge faces (classes 1-3) in the scene");
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < cloud.size(); ++i)
  {
    const float* q = cloud.xyz() + 3 * i;
    const double p[2] = { q[0] + origin[0], q[1] + origin[1] };
    if (p[0] >= lo[0] - margin && p[0] <= hi[0] + margin && p[1] >= lo[1] - margin && p[1] <= hi[1] + margin)
      keep.push_back(i);
  }
  PointCloud out;
  out.resize(keep.size());
  out.setOrigin(cloud.origin());
  out.ensureLabels();
  for (std::size_t j = 0; j < keep.size(); ++j)
  {
    std::copy_n(cloud.xyz() + 3 * keep[j], 3, out.xyz() + 3 * j);
    out.labels()[j] = cloud.labels()[keep[j]];
  }
  for (const Column& c : cloud.columns())
  {
    Column& d = out.addColumn(c.name(), c.type());
    const std::size_t w = scalarSize(c.type());
    for (std::size_t j = 0; j < keep.size(); ++j)
      std::memcpy(static_cast<std::byte*>(d.data()) + j * w,
        static_cast<const std::byte*>(c.data()) + keep[j] * w, w);
  }
  out.metadata() = cloud.metadata();
  return out;
}

ScanOptions drawScanOptions(std::uint64_t seed, const std::string& sensor)
{
  const auto& list = sensorCatalogue();
  if (!sensor.empty() && !findSensor(sensor))
    throw Error("unknown sensor '" + sensor + "' (known: " + sensorNames() + ")");
  SceneRandom r(mixSeed(seed ^ 0x5e7507ull));
  ScanOptions o;
  o.seed = seed;
  // Every sensor once in each run of as many consecutive seeds as there are sensors.
  const int pick = stratifiedChoice(seed, static_cast<int>(list.size()), 0x5e7507ull);
  o.sensor = sensor.empty() ? list[static_cast<std::size_t>(pick)].name : sensor;
  const auto logUniform = [&r](double lo, double hi) { return lo * std::pow(hi / lo, r.uniform()); };
  const double altitude = r.uniform(), density = logUniform(5, 50), step = logUniform(0.03, 0.15);
  o.intensity = !r.chance(0.2);
  const SensorKind kind = findSensor(o.sensor)->kind;
  if (kind == SensorKind::Rosette)
    o.altitude = 30 + 50 * altitude;
  else if (kind == SensorKind::Airborne)
  {
    o.altitude = 400 + 800 * altitude;
    o.density = density;
  }
  else if (kind == SensorKind::Terrestrial)
    o.angularStepDeg = step;
  // A survey of a bridge is cut to its surroundings, 20-60 m; a mapping flight's closer (ALS
  // 5-15 m, nadir rosette 10-30 m), as its points on a deck would otherwise be lost among the
  // ground's; the close UAV flight keeps what it saw.
  const double margin = r.uniform(20, 60);
  if (kind == SensorKind::Airborne)
    o.crop = 5 + 0.25 * (margin - 20);
  else if (o.sensor == std::string("livox"))
    o.crop = 10 + 0.5 * (margin - 20);
  else if (kind != SensorKind::Spinning)
    o.crop = margin;
  // Registered clouds are thinned as a SLAM map or a TLS registration would leave them, to a
  // voxel drawn per bridge: 3-10 cm for the UAV sensors (about 100-1,100 points/m² on a
  // surface), 2-6 cm for the stations (300-2,500 points/m²); ALS is sparse already (5-50).
  const double voxel = r.uniform();
  o.outputVoxel = kind == SensorKind::Airborne ? 0
                  : kind == SensorKind::Terrestrial ? 0.02 * std::pow(3.0, voxel)
                                                    : 0.03 * std::pow(10.0 / 3.0, voxel);
  return o;
}

std::string describeScan(const ScanOptions& o)
{
  char text[256];
  std::snprintf(text, sizeof text, "\"sensor\": \"%s\", \"intensity\": %s, \"altitude\": %.1f, "
                "\"als_density\": %.1f, \"tls_step_deg\": %.3f, \"output_voxel\": %g, \"crop\": %.1f",
                o.sensor.c_str(), o.intensity ? "true" : "false", o.altitude, o.density,
                o.angularStepDeg, o.outputVoxel, o.crop);
  return text;
}

LidarResult simulateScan(const LabelledMesh& scene, const ScanOptions& o, Progress* progress)
{
  const SensorSpec* spec = findSensor(o.sensor);
  if (!spec)
    throw Error("unknown sensor '" + o.sensor + "' (known: " + sensorNames() + ")");
  if (o.altitude < 0 || o.altitude > 3000)
    throw Error("flight height " + std::to_string(o.altitude) + " m is out of range (0 to 3000)");
  if (spec->kind == SensorKind::Spinning)
  {
    LidarResult r = simulateSpinning(scene, o, o.sensor == "hdl32", progress);
    r.cloud.metadata()["synthetic.sensor"] = spec->name;
    return r;
  }
  const BridgeLayout layout = estimateBridgeLayout(scene);
  const RayCaster caster(scene);
  Acquisition a;
  if (spec->kind == SensorKind::Rosette)
    a = planRosette(layout, o, o.sensor == "livox-oblique");
  else if (spec->kind == SensorKind::Airborne)
    a = planAirborne(scene, layout, o);
  else
    a = planTerrestrial(caster, layout, o);
  LidarResult r = acquire(caster, a, o, progress);
  r.cloud.metadata()["synthetic.method"] = std::string("lidar (") + spec->name + ")";
  r.cloud.metadata()["synthetic.seed"] = std::to_string(o.seed);
  r.cloud.metadata()["synthetic.sensor"] = spec->name;
  if (o.crop > 0)
    r.cloud = cropToBridge(r.cloud, scene, o.crop);
  return r;
}

} // namespace trestle::sim
