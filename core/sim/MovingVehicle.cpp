#include "core/sim/MovingVehicle.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace trestle::sim
{

std::array<double, 2> MovingVehicle::offset(double t) const noexcept
{
  const double length = laneMax - laneMin;
  double along = velocity * t;
  if (length > 0)
  {
    // Position in [laneMin, laneMax): the vehicle re-enters at the far end (a steady stream).
    double u = std::fmod(start - laneMin + along, length);
    if (u < 0)
      u += length;
    along = laneMin + u - start;
  }
  return alongY ? std::array<double, 2>{ 0.0, along } : std::array<double, 2>{ along, 0.0 };
}

std::string encodeMovingVehicles(const std::vector<MovingVehicle>& vehicles)
{
  std::string s;
  char item[160];
  for (const MovingVehicle& v : vehicles)
  {
    std::snprintf(item, sizeof item, "%s%u %u %c %.3f %.3f %.3f %.3f", s.empty() ? "" : "; ",
      v.firstFace, v.faceCount, v.alongY ? 'y' : 'x', v.velocity, v.start, v.laneMin, v.laneMax);
    s += item;
  }
  return s;
}

std::vector<MovingVehicle> movingVehiclesOf(const LabelledMesh& mesh)
{
  std::vector<MovingVehicle> out;
  for (const auto& [key, value] : mesh.comments)
  {
    if (key != kMovingVehiclesComment)
      continue;
    std::istringstream all(value);
    std::string item;
    while (std::getline(all, item, ';'))
    {
      std::istringstream in(item);
      MovingVehicle v;
      char axis = 0;
      if (!(in >> v.firstFace >> v.faceCount >> axis >> v.velocity >> v.start >> v.laneMin >>
            v.laneMax))
        continue;
      if ((axis != 'x' && axis != 'y') || v.faceCount == 0 ||
        std::uint64_t(v.firstFace) + v.faceCount > mesh.faceCount() ||
        !std::isfinite(v.velocity) || !std::isfinite(v.start) || !(v.laneMax >= v.laneMin))
        continue;
      v.alongY = axis == 'y';
      out.push_back(v);
    }
  }
  return out;
}

} // namespace trestle::sim
