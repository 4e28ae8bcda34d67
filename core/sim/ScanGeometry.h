#pragma once
// Geometry shared by the LiDAR simulators (internal to core/sim): rotations, the platform's pose
// along a flight path, the scan buffer a block of firings fills, and what a ray's hit becomes.

#include "core/mesh/LabelledMesh.h"
#include "core/sim/FlightPath.h"
#include "core/sim/LidarSimulator.h"
#include "core/sim/Random.h"
#include "core/sim/RayCaster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace trestle::sim::detail
{
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct Mat3
{
  double m[3][3];
  static Mat3 identity() { return { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }; }
  Mat3 operator*(const Mat3& o) const
  {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = m[i][0] * o.m[0][j] + m[i][1] * o.m[1][j] + m[i][2] * o.m[2][j];
    return r;
  }
  void apply(const double v[3], double out[3]) const
  {
    for (int i = 0; i < 3; ++i)
      out[i] = m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2];
  }
};

inline Mat3 rotZ(double a)
{
  const double c = std::cos(a), s = std::sin(a);
  return { { { c, -s, 0 }, { s, c, 0 }, { 0, 0, 1 } } };
}
inline Mat3 rotY(double a)
{
  const double c = std::cos(a), s = std::sin(a);
  return { { { c, 0, s }, { 0, 1, 0 }, { -s, 0, c } } };
}
inline Mat3 rotX(double a)
{
  const double c = std::cos(a), s = std::sin(a);
  return { { { 1, 0, 0 }, { 0, c, -s }, { 0, s, c } } };
}
/// Rotation by a rotation vector (Rodrigues).
inline Mat3 rotVec(const std::array<double, 3>& v)
{
  const double a = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (a < 1e-15)
    return Mat3::identity();
  const double x = v[0] / a, y = v[1] / a, z = v[2] / a, c = std::cos(a), s = std::sin(a), t = 1 - c;
  return { { { t * x * x + c, t * x * y - s * z, t * x * z + s * y },
    { t * x * y + s * z, t * y * y + c, t * y * z - s * x },
    { t * x * z - s * y, t * y * z + s * x, t * z * z + c } } };
}

/// The returns of one block of firings, copied into the cloud in order once the block is done.
struct ScanBuffer
{
  std::vector<float> xyz;
  std::vector<float> intensity;
  std::vector<double> time;
  std::vector<std::uint8_t> cls, ring;
  void clear()
  {
    xyz.clear();
    intensity.clear();
    time.clear();
    cls.clear();
    ring.clear();
  }
};

struct Attitude
{
  double roll, pitch, yaw; // radians
};

/// Platform pose at time t: smooth flight attitude plus vibration.
class Platform
{
public:
  Platform(const FlightPath& path, const PlatformMotion& m, std::uint64_t seed)
    : path_(path)
    , m_(m)
  {
    SceneRandom r(mixSeed(seed ^ 0xa77ull));
    for (double& p : phase_)
      p = r.uniform(0, 2 * kPi);
  }
  void pose(double t, double pos[3], Attitude& att) const
  {
    const Point3 p = path_.position(t);
    const auto h = path_.heading(t);
    const double w = 2 * kPi * m_.wobbleHz * t, v = 2 * kPi * m_.vibrationHz * t;
    const double vib = m_.vibrationDeg * kDeg;
    const double vp = m_.vibrationPosition;
    pos[0] = p[0] + vp * std::sin(v * 1.13 + phase_[6]);
    pos[1] = p[1] + vp * std::sin(v * 0.91 + phase_[7]);
    pos[2] = p[2] + vp * std::sin(v * 1.37 + phase_[8]);
    att.yaw = std::atan2(h[1], h[0]) + 0.5 * m_.wobbleDeg * kDeg * std::sin(0.61 * w + phase_[0]) +
      0.5 * vib * std::sin(1.21 * v + phase_[5]);
    att.pitch = -m_.cruisePitchDeg * kDeg + m_.wobbleDeg * kDeg * std::sin(0.83 * w + phase_[1]) +
      vib * std::sin(v + phase_[2]);
    att.roll = m_.wobbleDeg * kDeg * std::sin(w + phase_[3]) + vib * std::sin(1.57 * v + phase_[4]);
  }

private:
  const FlightPath& path_;
  PlatformMotion m_;
  double phase_[9];
};


/// Ray `b` of a packet from `origin` along world direction `w`.
inline void setRay(RayPacket16& rays, int b, const double origin[3], const double w[3])
{
  rays.ox[b] = static_cast<float>(origin[0]);
  rays.oy[b] = static_cast<float>(origin[1]);
  rays.oz[b] = static_cast<float>(origin[2]);
  rays.dx[b] = static_cast<float>(w[0]);
  rays.dy[b] = static_cast<float>(w[1]);
  rays.dz[b] = static_cast<float>(w[2]);
}

/// Whether a hit gives a return, and where: the checks every sensor applies (incidence, water,
/// signal strength, range), then the measured range with Gaussian noise. `cosInc` and `reflect`
/// are left for the intensity model.
inline bool measureHit(const HitPacket16& hits, const RayPacket16& rays, int b, const LabelledMesh& mesh,
  float cosGrazing, double detectionThreshold, double sigma, double minRange, double maxRange,
  FastRandom& noise, double& measured, float& cosInc, float& reflect)
{
  const std::uint32_t face = hits.face[b];
  if (face == kNoFace)
    return false;
  const float r = hits.distance[b];
  const float n2 = hits.nx[b] * hits.nx[b] + hits.ny[b] * hits.ny[b] + hits.nz[b] * hits.nz[b];
  if (!(n2 > 0))
    return false;
  cosInc = std::fabs(hits.nx[b] * rays.dx[b] + hits.ny[b] * rays.dy[b] + hits.nz[b] * rays.dz[b]) /
    std::sqrt(n2);
  if (cosInc < cosGrazing)
    return false;
  const auto material = static_cast<SurfaceMaterial>(mesh.faceMaterial()[face]);
  reflect = materialReflectivity(material);
  // Calm water is a mirror: it returns only close to normal incidence.
  if (material == SurfaceMaterial::Water && cosInc < 0.9f)
    return false;
  const float fall = std::min(1.0f, (25.0f / r) * (25.0f / r));
  if (reflect * cosInc * fall < detectionThreshold)
    return false;
  measured = r + sigma * noise.normal();
  return !(measured > maxRange || measured < minRange);
}

} // namespace trestle::sim::detail
