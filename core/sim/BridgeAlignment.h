#pragma once
// The bridge's alignment: the generator builds every scene straight along x, then maps it onto
// the alignment. A skew shears the scene along the bridge (x += y · tan θ), so the supports and
// the crossing below run at θ to the bridge's normal, as on a skewed bridge. A curve bends the
// scene round a vertical axis at distance R from the bridge's centre line: the straight frame's
// x becomes arc length and y the offset from the centre line, so the deck, its parapets and the
// ground along it follow the arc. Both keep heights.

#include "core/mesh/LabelledMesh.h"
#include "core/sim/BridgeParameters.h"
#include "core/sim/MeshBuilder.h"

namespace trestle::sim
{

/// Where the point (x, y, z) of the straight frame lands; the identity for a straight bridge.
Vec3 alignPoint(const BridgeParameters& p, double x, double y, double z) noexcept;

/// Maps every vertex of the scene. Vehicles cannot drive along a bent road, so a deformed
/// scene's moving-vehicle record is dropped (its vehicles stand where they are).
void applyAlignment(const BridgeParameters& p, LabelledMesh& mesh);

/// Largest extrusion length that keeps a bent alignment within 5 mm of the arc; 0 when straight.
double alignmentMaxSegment(const BridgeParameters& p) noexcept;

} // namespace trestle::sim
