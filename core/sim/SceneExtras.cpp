// Background beyond the paper's scenes, all class 0: a railway under the bridge, trees whose
// crowns hang over the deck, shrubs under the bridge, buildings close to the abutments, a power
// line over the deck and rock armour (riprap) on the banks and round the pier footings.

#include "core/sim/BridgeGenerator.h"
#include "core/sim/MeshBuilder.h"
#include "core/sim/Random.h"

#include <algorithm>
#include <cmath>

namespace trestle::sim
{
namespace
{
std::function<double(int)> jitterFrom(std::uint64_t seed)
{
  return [seed](int i) { return 2.0 * FastRandom(streamSeed(seed, std::uint64_t(i))).uniform() - 1.0; };
}

bool nearPier(const BridgeParameters& p, double x, double margin)
{
  for (const double xp : p.pierPositions())
    if (std::fabs(x - xp) < 0.5 * p.capWidth + margin)
      return true;
  return false;
}

void addRailway(MeshBuilder& b, const BridgeParameters& p, double extY)
{
  const double xc = crossingCentreX(p), halfW = 0.5 * p.width;
  const std::vector<double> tracks = p.crossingWidth >= 8 ? std::vector<double>{ xc - 2.25, xc + 2.25 }
                                                          : std::vector<double>{ xc };
  for (const double t : tracks)
  {
    b.setClass(kBackground, SurfaceMaterial::Soil); // ballast
    b.extrudeAlongY({ { t - 2.2, -0.05 }, { t + 2.2, -0.05 }, { t + 1.6, 0.35 }, { t - 1.6, 0.35 } }, -extY, extY);
    b.setClass(kBackground, SurfaceMaterial::Concrete);
    for (double y = -extY + 0.3; y < extY - 0.3; y += 0.6)
      b.box({ t - 1.3, y - 0.13, 0.3 }, { t + 1.3, y + 0.13, 0.5 }); // sleepers
    b.setClass(kBackground, SurfaceMaterial::Steel);
    for (const double r : { -0.7175, 0.7175 })
      b.box({ t + r - 0.035, -extY, 0.5 }, { t + r + 0.035, extY, 0.65 });
    // Contact wire 5.5 m over the rails on masts every 50 m, none under the deck.
    for (double y = -extY + 5; y < extY - 5; y += 50)
    {
      if (std::fabs(y) < halfW + 4)
        continue;
      const double mx = t + (t >= xc ? 2.6 : -2.6);
      b.box({ mx - 0.15, y - 0.15, 0.0 }, { mx + 0.15, y + 0.15, 7.0 });
      b.beam({ mx, y, 6.6 }, { t, y, 6.6 }, 0.05, 0.08);
    }
    b.beam({ t, -extY, 6.15 }, { t, extY, 6.15 }, 0.015, 0.015);
  }
}

void addOverhangingTrees(MeshBuilder& b, const BridgeParameters& p, SceneRandom& r)
{
  const double halfL = 0.5 * p.length, halfW = 0.5 * p.width, xc = crossingCentreX(p);
  for (int t = 0, attempts = 0; t < p.overhangingTrees && attempts < 40 * p.overhangingTrees; ++attempts)
  {
    const double x = r.uniform(-halfL + 4, halfL - 4);
    const double side = r.chance(0.5) ? 1.0 : -1.0;
    const double y = side * (halfW + r.uniform(1.5, 4.0));
    const double crown = r.uniform(3.0, 5.5);
    const double crownZ = p.deckTopZ() + r.uniform(0.5, 3.0);
    if (nearPier(p, x, 2.0) || std::fabs(x - xc) < 0.5 * p.crossingWidth + 2.0)
      continue;
    const double z = sceneGroundHeight(p, x, y) - 0.3;
    const double trunk = crownZ - 0.8 * crown - z;
    if (trunk < 1.5 || trunk > 22)
      continue;
    ++t;
    b.setClass(kBackground, SurfaceMaterial::Bark);
    b.cylinder({ x, y, z }, r.uniform(0.25, 0.45), 0.18, trunk + 0.5 * crown, 8);
    b.setClass(kBackground, SurfaceMaterial::Foliage);
    b.blob({ x, y, crownZ }, { crown, crown * r.uniform(0.8, 1.2), crown * r.uniform(0.7, 1.0) }, jitterFrom(r.bits()));
  }
}

void addShrubsUnder(MeshBuilder& b, const BridgeParameters& p, SceneRandom& r)
{
  const double halfL = 0.5 * p.length, halfW = 0.5 * p.width, xc = crossingCentreX(p);
  for (int k = 0, attempts = 0; k < p.bushesUnder && attempts < 40 * p.bushesUnder; ++attempts)
  {
    const double x = r.uniform(-halfL + 2, halfL - 2), y = r.uniform(-halfW - 3, halfW + 3);
    const double radius = r.uniform(0.5, 1.5);
    if (nearPier(p, x, radius + 0.5) || std::fabs(x - xc) < 0.5 * p.crossingWidth + radius + 0.5)
      continue;
    const double z = sceneGroundHeight(p, x, y);
    if (z > p.clearance - 2.5)
      continue; // no room under the girders
    ++k;
    b.setClass(kBackground, SurfaceMaterial::Foliage);
    b.blob({ x, y, z + 0.6 * radius }, { radius, radius * r.uniform(0.7, 1.3), 0.8 * radius }, jitterFrom(r.bits()));
  }
}

void addBuildingsNearAbutments(MeshBuilder& b, const BridgeParameters& p, SceneRandom& r)
{
  const double halfL = 0.5 * p.length, halfW = 0.5 * p.width;
  for (int k = 0; k < p.buildingsNearAbutments; ++k)
  {
    const double lx = r.uniform(8, 14), ly = r.uniform(8, 12), h = r.uniform(4, 10);
    const double x = (r.chance(0.5) ? 1 : -1) * (halfL + p.abutmentThickness + r.uniform(2, 10) + 0.5 * lx);
    const double y = (r.chance(0.5) ? 1 : -1) * (halfW + r.uniform(6, 10) + 0.5 * ly);
    double z = sceneGroundHeight(p, x, y);
    for (double sx : { -0.5, 0.5 })
      for (double sy : { -0.5, 0.5 })
        z = std::min(z, sceneGroundHeight(p, x + sx * lx, y + sy * ly));
    b.setClass(kBackground, r.chance(0.5) ? SurfaceMaterial::Brick : SurfaceMaterial::Concrete);
    b.box({ x - lx / 2, y - ly / 2, z - 0.5 }, { x + lx / 2, y + ly / 2, z + h });
    b.setClass(kBackground, SurfaceMaterial::Asphalt); // flat roof
    b.box({ x - lx / 2 - 0.05, y - ly / 2 - 0.05, z + h }, { x + lx / 2 + 0.05, y + ly / 2 + 0.05, z + h + 0.25 });
  }
}

void addPowerLine(MeshBuilder& b, const BridgeParameters& p, SceneRandom& r, double extY)
{
  const double halfL = 0.5 * p.length, halfW = 0.5 * p.width;
  const double x = r.uniform(-halfL - 20, halfL + 20);
  const double wireZ = std::max(sceneGroundHeight(p, x, 0) + 9.0, p.deckTopZ() + r.uniform(6.0, 10.0));
  // Poles every 45 m along y, none on the deck or the approach road.
  std::vector<double> poles;
  for (double y = -extY + 5; y < extY - 5; y += 45)
    if (std::fabs(y) > halfW + 4)
      poles.push_back(y);
  for (const double y : poles)
  {
    const double z = sceneGroundHeight(p, x, y) - 0.5;
    b.setClass(kBackground, SurfaceMaterial::Bark);
    b.cylinder({ x, y, z }, 0.16, 0.12, wireZ + 0.6 - z, 10);
    b.box({ x - 1.3, y - 0.06, wireZ + 0.3 }, { x + 1.3, y + 0.06, wireZ + 0.45 });
  }
  // Three wires sagging 0.6 m between poles, in 5 m pieces.
  b.setClass(kBackground, SurfaceMaterial::Steel);
  for (std::size_t i = 0; i + 1 < poles.size(); ++i)
    for (const double dx : { -1.2, 0.0, 1.2 })
    {
      const double y0 = poles[i], y1 = poles[i + 1];
      const int pieces = std::max(1, static_cast<int>((y1 - y0) / 5.0));
      auto sag = [&](double u) { return wireZ + 0.45 - 0.6 * 4.0 * u * (1.0 - u); };
      for (int k = 0; k < pieces; ++k)
      {
        const double u0 = double(k) / pieces, u1 = double(k + 1) / pieces;
        b.beam({ x + dx, y0 + (y1 - y0) * u0, sag(u0) }, { x + dx, y0 + (y1 - y0) * u1, sag(u1) }, 0.02, 0.02);
      }
    }
}

void addRiprap(MeshBuilder& b, const BridgeParameters& p, SceneRandom& r)
{
  const double halfW = 0.5 * p.width, xc = crossingCentreX(p);
  b.setClass(kBackground, SurfaceMaterial::Concrete); // rock, as grey as concrete to a LiDAR
  auto rock = [&](double x, double y) {
    const double radius = r.uniform(0.3, 0.8);
    const double z = sceneGroundHeight(p, x, y);
    b.blob({ x, y, z + 0.3 * radius }, { radius, radius * r.uniform(0.7, 1.2), 0.6 * radius }, jitterFrom(r.bits()));
  };
  if (p.crossing == Crossing::River || p.crossing == Crossing::Valley)
  {
    const double bank = p.crossing == Crossing::River ? 0.5 * p.crossingWidth : std::max(1.5, p.crossingWidth / 6.0);
    for (int k = 0; k < 160; ++k)
    {
      const double side = k % 2 ? 1.0 : -1.0;
      rock(xc + side * (bank + r.uniform(0.0, 2.5)), r.uniform(-halfW - 15, halfW + 15));
    }
  }
  for (const double xp : p.pierPositions())
    for (int k = 0; k < 24; ++k)
    {
      const double a = 6.283185307179586 * k / 24.0;
      rock(xp + (0.5 * p.capWidth + 1.8) * std::cos(a), (halfW + 1.0) * std::sin(a));
    }
}
} // namespace

void addSceneExtras(MeshBuilder& b, const BridgeParameters& p)
{
  SceneRandom r(streamSeed(p.seed, 505));
  const double extY = 0.5 * p.width + 55;
  if (p.crossing == Crossing::Railway)
    addRailway(b, p, extY);
  addOverhangingTrees(b, p, r);
  addShrubsUnder(b, p, r);
  addBuildingsNearAbutments(b, p, r);
  if (p.powerLine)
    addPowerLine(b, p, r, extY);
  if (p.riprap)
    addRiprap(b, p, r);
}

} // namespace trestle::sim
