#pragma once
// Small hand-made scenes for the simulator tests.

#include "core/mesh/LabelledMesh.h"
#include "core/sim/LidarSimulator.h"

namespace trestle::sim::test
{

/// A horizontal square [x0,x1]x[y0,y1] at height z (two triangles facing up).
inline void addSquare(LabelledMesh& m, float x0, float y0, float x1, float y1, float z,
  std::uint8_t cls, SurfaceMaterial mat = SurfaceMaterial::Concrete)
{
  const auto a = m.addVertex(x0, y0, z), b = m.addVertex(x1, y0, z), c = m.addVertex(x1, y1, z),
             d = m.addVertex(x0, y1, z);
  m.addTriangle(a, b, c, cls, mat);
  m.addTriangle(a, c, d, cls, mat);
}

/// A sensor with no platform motion and no registration error: ranges are then exact but for
/// the Gaussian noise.
inline LidarOptions stillSensor()
{
  LidarOptions o;
  o.motion.cruisePitchDeg = 0;
  o.motion.wobbleDeg = 0;
  o.motion.vibrationDeg = 0;
  o.motion.vibrationPosition = 0;
  o.registration.enabled = false;
  o.pathClearance = 0.3;
  return o;
}

} // namespace trestle::sim::test
