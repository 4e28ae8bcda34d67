#include "core/sim/BridgeAlignment.h"

#include "core/sim/MovingVehicle.h"

#include <algorithm>
#include <cmath>

namespace trestle::sim
{

Vec3 alignPoint(const BridgeParameters& p, double x, double y, double z) noexcept
{
  if (p.skewDegrees != 0)
    x += y * std::tan(p.skewDegrees * 3.14159265358979323846 / 180.0);
  if (p.curveRadius != 0)
  {
    // Centre of curvature at (0, R); the centre line (y = 0) keeps its length.
    const double R = p.curveRadius, phi = x / R, rho = R - y;
    return { rho * std::sin(phi), R - rho * std::cos(phi), z };
  }
  return { x, y, z };
}

void applyAlignment(const BridgeParameters& p, LabelledMesh& mesh)
{
  if (!p.deformed())
    return;
  std::vector<float>& xyz = mesh.positions();
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
  {
    const Vec3 q = alignPoint(p, xyz[i], xyz[i + 1], xyz[i + 2]);
    xyz[i] = static_cast<float>(q.x);
    xyz[i + 1] = static_cast<float>(q.y);
  }
  auto& c = mesh.comments;
  c.erase(std::remove_if(c.begin(), c.end(), [](const auto& kv) { return kv.first == kMovingVehiclesComment; }), c.end());
}

double alignmentMaxSegment(const BridgeParameters& p) noexcept
{
  // Sagitta of a chord s on radius R: s² / (8R) ≤ 5 mm.
  return p.curveRadius == 0 ? 0.0 : std::sqrt(8.0 * std::fabs(p.curveRadius) * 0.005);
}

} // namespace trestle::sim
