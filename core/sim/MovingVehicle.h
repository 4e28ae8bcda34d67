#pragma once
// A vehicle of a generated scene that drives along its lane during a simulated flight. The scene
// mesh holds every vehicle at its position at t = 0 (exports and sampling see that frozen
// instant); the movers are listed in the mesh's comments under kMovingVehiclesComment so that
// the UAV simulator, given only the mesh, moves their faces: at time t a mover's faces are
// translated along its lane by speed · t, wrapping from the lane's end back to its start.

#include "core/mesh/LabelledMesh.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace trestle::sim
{

inline constexpr const char* kMovingVehiclesComment = "moving_vehicles";

struct MovingVehicle
{
  std::uint32_t firstFace = 0; ///< its faces are [firstFace, firstFace + faceCount) of the mesh
  std::uint32_t faceCount = 0;
  bool alongY = false; ///< the lane runs along y (else along x)
  double velocity = 0; ///< m/s along the lane axis, signed
  double start = 0; ///< lane coordinate of the vehicle's centre at t = 0
  double laneMin = 0, laneMax = 0; ///< the centre wraps from one end to the other

  /// Horizontal translation {dx, dy} of the vehicle at time t relative to t = 0.
  std::array<double, 2> offset(double t) const noexcept;
};

/// One line: "first count axis velocity start laneMin laneMax" per vehicle, separated by ';'.
std::string encodeMovingVehicles(const std::vector<MovingVehicle>& vehicles);
/// The movers listed in the mesh's comments (none when there is no such comment). Entries that
/// do not parse or whose faces lie outside the mesh are skipped: a scene from elsewhere simply
/// has no moving vehicles.
std::vector<MovingVehicle> movingVehiclesOf(const LabelledMesh& mesh);

} // namespace trestle::sim
