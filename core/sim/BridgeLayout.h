#pragma once
// Where the parts of a bridge are, estimated from any labelled mesh (generated or a user's): the
// superstructure's extent and the substructure units along the bridge axis. The flight planner
// needs nothing else. The bridge axis is x or y, whichever the superstructure is longer along.

#include "core/mesh/LabelledMesh.h"

#include <vector>

namespace trestle::sim
{

struct SubstructureUnit
{
  double alongMin = 0, alongMax = 0; ///< extent along the bridge axis (above ground)
  double acrossMin = 0, acrossMax = 0;
  bool abutment = false; ///< at a bridge end: only its span side is flown past
};

struct BridgeLayout
{
  bool alongY = false; ///< the bridge axis is y (coordinates below are then swapped)
  double alongMin = 0, alongMax = 0; ///< superstructure extent
  double acrossMin = 0, acrossMax = 0;
  double bottomZ = 0, topZ = 0; ///< superstructure underside and top
  double groundZ = 0; ///< typical ground height under the bridge
  std::vector<SubstructureUnit> substructure; ///< sorted along the axis

  double acrossCentre() const noexcept { return 0.5 * (acrossMin + acrossMax); }
};

/// Estimates the layout; throws Error when the mesh has no superstructure faces (class 2).
BridgeLayout estimateBridgeLayout(const LabelledMesh& mesh);

} // namespace trestle::sim
