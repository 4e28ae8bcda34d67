// What stands on or hangs from a deck besides its edge parapets. The classes follow one rule:
// a barrier is a parapet wherever it stands on the deck (so a median barrier is parapet, and the
// same barrier continuing past the bridge ends is background, like the edge barriers); a raised
// sidewalk is part of the deck (superstructure); furniture fixed to the bridge (sign gantries,
// streetlamps, utility pipes) is background, even where it is bolted to a parapet or hung from a
// girder, as the paper labels its streetlamps.

#include "core/sim/BridgeGenerator.h"
#include "core/sim/MeshBuilder.h"
#include "core/sim/Random.h"

#include <algorithm>
#include <cmath>

namespace trestle::sim
{
namespace
{
std::vector<Vec2> medianProfile(double z0, double height)
{
  return { { -0.3, z0 }, { 0.3, z0 }, { 0.27, z0 + 0.08 }, { 0.12, z0 + 0.33 }, { 0.1, z0 + height },
    { -0.1, z0 + height }, { -0.12, z0 + 0.33 }, { -0.27, z0 + 0.08 } };
}
} // namespace

void addDeckFurniture(MeshBuilder& b, const BridgeParameters& p)
{
  const double halfW = 0.5 * p.width, zDt = p.deckTopZ(), deckEnd = p.deckEndX();
  const double crown = zDt + p.crossFall * halfW;
  SceneRandom r(streamSeed(p.seed, 404));

  if (p.sidewalkWidth > 0)
  {
    b.setClass(kSuperstructure, SurfaceMaterial::Concrete);
    for (const double side : { -1.0, 1.0 })
    {
      const double inner = side * (halfW - p.sidewalkWidth), outer = side * halfW;
      b.box({ -deckEnd, std::min(inner, outer), zDt - 0.05 }, { deckEnd, std::max(inner, outer), zDt + 0.2 });
    }
  }

  if (p.medianBarrier)
  {
    const double h = r.uniform(0.8, 1.05);
    b.setClass(kParapet, SurfaceMaterial::Concrete);
    b.extrudeAlongX(medianProfile(crown - 0.02, h), -deckEnd, deckEnd);
    b.setClass(kBackground, SurfaceMaterial::Concrete);
    b.extrudeAlongX(medianProfile(crown - 0.05, h), deckEnd + 0.02, deckEnd + p.barrierExtension);
    b.extrudeAlongX(medianProfile(crown - 0.05, h), -deckEnd - p.barrierExtension, -deckEnd - 0.02);
  }

  if (p.signGantry)
  {
    // Two posts just inside the parapets, a box beam across, a sign over one carriageway.
    b.setClass(kBackground, SurfaceMaterial::Steel);
    const double x = (r.chance(0.5) ? 1 : -1) * r.uniform(0.15, 0.35) * p.length;
    const double yPost = halfW - std::max(p.parapetBaseWidth, p.sidewalkWidth) - 0.35;
    const double top = zDt + r.uniform(6.0, 7.5);
    for (const double side : { -1.0, 1.0 })
      b.box({ x - 0.2, side * yPost - 0.2, zDt - 0.02 }, { x + 0.2, side * yPost + 0.2, top });
    b.box({ x - 0.4, -yPost, top - 0.9 }, { x + 0.4, yPost, top });
    const double lane = (r.chance(0.5) ? 1 : -1) * 0.25 * p.width;
    const double half = std::min(2.5, 0.2 * p.width);
    b.box({ x - 0.45, lane - half, top - 3.2 }, { x - 0.4, lane + half, top - 0.9 });
  }

  if (p.utilityPipes)
  {
    // One or two pipes under the deck overhang on one side, hung from brackets every 3 m.
    b.setClass(kBackground, SurfaceMaterial::Steel);
    const double side = r.chance(0.5) ? 1.0 : -1.0;
    const int pipes = r.integer(1, 2);
    const double halfL = 0.5 * p.length;
    for (int k = 0; k < pipes; ++k)
    {
      const double radius = r.uniform(0.1, 0.25);
      const double y = side * (halfW - 0.35 - 0.6 * k);
      const double z = p.girderTopZ() - 0.15 - radius;
      b.box({ -halfL - 0.5, y - radius, z - radius }, { halfL + 0.5, y + radius, z + radius });
      for (double x = -halfL + 1.5; x < halfL - 1.0; x += 3.0)
        b.box({ x - 0.05, y - radius - 0.05, z - radius - 0.06 }, { x + 0.05, y + radius + 0.05, p.girderTopZ() });
    }
  }
}

} // namespace trestle::sim
