// Everything around the bridge, labelled background: terrain with embankments and a road or a
// river under the bridge, barriers continuing past the bridge ends, streetlamps standing on the
// parapets, parked and moving vehicles (MovingVehicle.h), trees and buildings.

#include "core/sim/BridgeAlignment.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/MeshBuilder.h"
#include "core/sim/MovingVehicle.h"
#include "core/sim/Random.h"

#include <algorithm>
#include <cmath>

namespace trestle::sim
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

struct TerrainShape
{
  double phase[4];
};

TerrainShape terrainShape(const BridgeParameters& p)
{
  SceneRandom r(streamSeed(p.seed, 101));
  TerrainShape t{};
  for (double& ph : t.phase)
    ph = r.uniform(0, 2 * kPi);
  return t;
}

// A valley's walls: from the stream's banks up to the height the ground meets the abutments, then
// on to just under the road past the bridge ends. The walls' curvature sets a deck arch's
// springings on the slopes.
double valleyWall(const BridgeParameters& p, double x, double bank)
{
  const double halfL = 0.5 * p.length, xc = crossingCentreX(p);
  const double front = abutmentFrontGround(p);
  const double ax = std::fabs(x);
  if (ax >= halfL)
    return front + (p.deckTopZ() - 1.0 - front) * std::clamp((ax - halfL) / 30.0, 0.0, 1.0);
  const double reach = std::max(1.0, (x < xc ? xc + halfL : halfL - xc) - bank);
  const double t = std::clamp((std::fabs(x - xc) - bank) / reach, 0.0, 1.0);
  double exponent = 1.5;
  if (p.girderType == GirderType::DeckArch && p.spans > 1)
  {
    const ArchGeometry a = archGeometry(p);
    const double ts = std::clamp((a.halfSpan - bank) / reach, 0.05, 0.95);
    const double want = std::clamp((a.springZ - 1.0) / std::max(front, 1.0), 0.02, 0.98);
    exponent = std::clamp(std::log(want) / std::log(ts), 0.4, 3.0);
  }
  return front * std::pow(t, exponent);
}

double naturalGround(const BridgeParameters& p, const TerrainShape& t, double x, double y)
{
  double z = 0.35 * std::sin(0.045 * x + t.phase[0]) * std::cos(0.06 * y + t.phase[1]) +
    0.2 * std::sin(0.11 * x + 0.07 * y + t.phase[2]) + 0.1 * std::cos(0.23 * y + t.phase[3]);
  const double xc = crossingCentreX(p);
  const double d = std::fabs(x - xc);
  const double half = 0.5 * p.crossingWidth;
  // Under the bridge the valley floor is levelled (the clearance is measured from it).
  const double halfL = 0.5 * p.length;
  const double level = std::clamp((std::fabs(x) - halfL) / 20.0, 0.0, 1.0);
  z *= level;
  if (p.crossing == Crossing::Road || p.crossing == Crossing::Railway)
  {
    if (d < half + 1.5)
      z = 0;
    else if (d < half + 4.0)
      z *= (d - half - 1.5) / 2.5;
  }
  else if (p.crossing == Crossing::River)
  {
    if (d < half)
      z = -1.8;
    else if (d < half + 2.5)
      z = -1.8 + (z + 1.8) * (d - half) / 2.5;
  }
  else
  {
    // A stream a third of the crossing wide, a floor, then the walls.
    const double stream = std::max(1.5, half / 3.0);
    if (d < stream)
      z = -1.4;
    else if (d < stream + 1.5)
      z = -1.4 + 1.4 * (d - stream) / 1.5;
    else
      z = std::max(0.0, z) + valleyWall(p, x, stream + 1.5);
  }
  return z;
}

double embankment(const BridgeParameters& p, double x, double y)
{
  const double halfL = 0.5 * p.length, halfW = 0.5 * p.width;
  const double zA = p.deckTopZ() - 0.03;
  const double hb = zA - abutmentFrontGround(p);
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double roadway = halfW + 0.3; // between the wing walls
  double drop;
  if (ax < halfL + 0.3 && p.crossing == Crossing::Valley)
    return -1e9; // the valley's own walls meet the abutments
  if (ax < halfL + 0.3)
    drop = hb + std::max(0.0, halfL - ax) / 1.5;
  else if (ay < roadway)
    drop = 0;
  else
    drop = hb * std::clamp(1.0 - (ax - halfL) / (p.abutmentThickness + 0.8 * p.wingWallLength), 0.0, 1.0);
  const double lateral = std::max(0.0, ay - (halfW + 1.0)) / 1.5;
  return zA - drop - lateral;
}

void addVehicle(MeshBuilder& b, double x, double y, double z, double yaw, SceneRandom& r)
{
  const double len = r.uniform(4.0, 4.9), wid = r.uniform(1.7, 1.95), h = r.uniform(0.75, 0.95);
  b.setClass(kBackground, SurfaceMaterial::VehiclePaint);
  b.box({ x - len / 2, y - wid / 2, z + 0.3 }, { x + len / 2, y + wid / 2, z + 0.3 + h }, yaw);
  // Cabin, offset backwards along the vehicle's own axis.
  const double off = -0.15 * len;
  const double cx = x + off * std::cos(yaw), cy = y + off * std::sin(yaw);
  b.setClass(kBackground, SurfaceMaterial::Glass);
  b.box({ cx - 0.28 * len, cy - wid / 2 + 0.08, z + 0.3 + h },
    { cx + 0.28 * len, cy + wid / 2 - 0.08, z + 0.3 + h + 0.6 }, yaw);
  // Wheels as short boxes so the body does not float.
  b.setClass(kBackground, SurfaceMaterial::Asphalt);
  for (double sx : { -0.32, 0.32 })
    for (double sy : { -0.42, 0.42 })
    {
      const double wx = x + sx * len * std::cos(yaw) - sy * wid * std::sin(yaw);
      const double wy = y + sx * len * std::sin(yaw) + sy * wid * std::cos(yaw);
      b.box({ wx - 0.33, wy - 0.12, z }, { wx + 0.33, wy + 0.12, z + 0.62 }, yaw);
    }
}

void addStreetlamp(MeshBuilder& b, double x, double y, double z, double towardRoad)
{
  b.setClass(kBackground, SurfaceMaterial::Steel);
  b.box({ x - 0.18, y - 0.18, z }, { x + 0.18, y + 0.18, z + 0.3 }); // base plate and anchor box
  const double h = 7.0;
  b.cylinder({ x, y, z + 0.3 }, 0.1, 0.07, h, 10);
  const double top = z + 0.3 + h;
  b.tube({ x, y, top - 0.1 }, { x, y + towardRoad * 1.8, top + 0.25 }, 0.05, 8);
  b.box({ x - 0.25, y + towardRoad * 1.8 - 0.35, top + 0.05 }, { x + 0.25, y + towardRoad * 1.8 + 0.35, top + 0.3 });
}

} // namespace

double abutmentFrontGround(const BridgeParameters& p)
{
  if (p.abutmentType == AbutmentType::SpillThrough)
    return p.clearance - 1.6; // the slope reaches just under the cap beam
  if (p.girderType == GirderType::DeckArch && p.spans == 1)
    return std::max(0.0, archGeometry(p).springZ - 0.8); // the arch springs at the abutments
  return 0.55 * p.clearance; // ground meets the abutment face at 55 % of clearance
}

double crossingCentreX(const BridgeParameters& p)
{
  double x = -0.5 * p.length;
  for (int s = 0; s < p.crossingSpan; ++s)
    x += p.spanLengths[static_cast<std::size_t>(s)];
  return x + 0.5 * p.spanLengths[static_cast<std::size_t>(p.crossingSpan)];
}

double sceneGroundHeight(const BridgeParameters& p, double x, double y)
{
  static thread_local std::uint64_t cachedSeed = ~0ull;
  static thread_local TerrainShape shape{};
  if (cachedSeed != p.seed)
  {
    shape = terrainShape(p);
    cachedSeed = p.seed;
  }
  return std::max(naturalGround(p, shape, x, y), embankment(p, x, y));
}

namespace
{

/// The ground around a bridge and the sizes every part of the background reads.
struct Surroundings
{
  const BridgeParameters& p;
  LabelledMesh& mesh;
  MeshBuilder& b;
  double halfL, halfW, zA, xc, extX, extY;
  TerrainShape shape;

  double height(double x, double y) const
  {
    return std::max(naturalGround(p, shape, x, y), embankment(p, x, y));
  }
  /// Inside the bridge, its approaches and embankments, or the road or river it crosses.
  bool blocked(double x, double y, double margin) const
  {
    return std::fabs(y) < halfW + 6 + margin || std::fabs(x - xc) < 0.5 * p.crossingWidth + 3 + margin;
  }
};

/// Terrain, embankments, roads and the water surface of a river or valley.
void addTerrain(const Surroundings& s)
{
  const BridgeParameters& p = s.p;
  MeshBuilder& b = s.b;
  b.setClass(kBackground, SurfaceMaterial::Grass);
  auto material = [&](double x, double y) {
    const double ax = std::fabs(x), ay = std::fabs(y);
    if (p.crossing == Crossing::Road && std::fabs(x - s.xc) < 0.5 * p.crossingWidth)
      return SurfaceMaterial::Asphalt;
    if (p.crossing == Crossing::Railway && std::fabs(x - s.xc) < 0.5 * p.crossingWidth)
      return SurfaceMaterial::Soil; // ballast
    if (ax > s.halfL + p.abutmentThickness && ay < s.halfW - p.parapetBaseWidth)
      return SurfaceMaterial::Asphalt;
    const double nat = naturalGround(p, s.shape, x, y);
    if (embankment(p, x, y) > nat + 0.2 || nat < -0.3)
      return SurfaceMaterial::Soil;
    return SurfaceMaterial::Grass;
  };
  b.heightField(-s.extX, -s.extY, s.extX, s.extY, 1.0,
    [&](double x, double y) { return s.height(x, y); }, material);
  if (p.crossing == Crossing::River || p.crossing == Crossing::Valley)
  {
    b.setClass(kBackground, SurfaceMaterial::Water);
    const double w = 0.5 * p.crossingWidth + 1.8;
    b.quad({ s.xc - w, -s.extY, -0.6 }, { s.xc + w, -s.extY, -0.6 }, { s.xc + w, s.extY, -0.6 },
      { s.xc - w, s.extY, -0.6 });
  }
}

/// Barriers continuing past the bridge ends (the parapet's shape, background) and streetlamps
/// standing on the parapets.
void addBarriersAndLamps(const Surroundings& s)
{
  const BridgeParameters& p = s.p;
  MeshBuilder& b = s.b;
  b.setClass(kBackground, (p.parapetType == ParapetType::ConcreteBarrier || p.parapetType == ParapetType::SolidWall)
      ? SurfaceMaterial::Concrete
      : SurfaceMaterial::Steel);
  const double deckEnd = p.deckEndX();
  for (double side : { -1.0, 1.0 })
  {
    addBarrier(b, p, side, deckEnd + 0.02, deckEnd + p.barrierExtension, s.zA);
    addBarrier(b, p, side, -deckEnd - p.barrierExtension, -deckEnd - 0.02, s.zA);
  }
  if (p.lampSpacing <= 0)
    return;
  const double topZ = p.parapetBaseZ() + p.parapetHeight;
  const double inset = p.parapetType == ParapetType::ConcreteBarrier ? 0.09 : 0.2;
  const int count = std::max(1, static_cast<int>(2 * deckEnd / p.lampSpacing));
  const double first = -0.5 * (count - 1) * p.lampSpacing;
  for (int i = 0; i < count; ++i)
  {
    const double x = first + i * p.lampSpacing;
    addStreetlamp(b, x, s.halfW - inset, topZ, -1.0);
    if (p.lampsBothSides)
      addStreetlamp(b, x + 0.5 * p.lampSpacing * (i + 1 < count ? 1 : 0), -s.halfW + inset, topZ, 1.0);
  }
}

/// Vehicles on the deck, on the approaches, on (or parked beside) the road below. Which drive,
/// and how fast, comes from a stream of its own (`traffic`): the draws of `r` (and so every
/// seed's mesh) stay what they were before vehicles moved. A vehicle drives with probability
/// `share` along x or y at 8-20 m/s over the whole road within the scene (wrapping at its end);
/// in the mesh it stands where it is at t = 0.
void addVehicles(const Surroundings& s, SceneRandom& r, SceneRandom& traffic)
{
  const BridgeParameters& p = s.p;
  std::vector<MovingVehicle> moving;
  auto drive = [&](std::uint32_t firstFace, double share, bool alongY, double sign, double start,
                 double laneHalfLength) {
    const bool drives = traffic.chance(share);
    const double speed = traffic.uniform(8.0, 20.0);
    if (!drives)
      return;
    MovingVehicle v;
    v.firstFace = firstFace;
    v.faceCount = static_cast<std::uint32_t>(s.mesh.faceCount()) - firstFace;
    v.alongY = alongY;
    v.velocity = sign * speed;
    v.start = start;
    v.laneMin = -laneHalfLength;
    v.laneMax = laneHalfLength;
    moving.push_back(v);
  };
  const double deckEnd = p.deckEndX();
  for (int v = 0; v < p.vehicles; ++v)
  {
    const auto firstFace = static_cast<std::uint32_t>(s.mesh.faceCount());
    const double where = r.uniform();
    if (where < 0.4)
    {
      const double lane = (r.chance(0.5) ? 1 : -1) * r.uniform(0.2, 0.35) * p.width;
      const double x = r.uniform(-s.halfL + 3, s.halfL - 3);
      const double z = p.deckTopZ() + p.crossFall * (s.halfW - std::fabs(lane));
      addVehicle(s.b, x, lane, z, lane > 0 ? 0 : kPi, r);
      drive(firstFace, 0.6, false, lane > 0 ? 1 : -1, x, s.extX - 3);
    }
    else if (where < 0.7 || p.crossing != Crossing::Road)
    {
      const double sgn = r.chance(0.5) ? 1 : -1;
      const double x = sgn * r.uniform(deckEnd + 4, deckEnd + 45);
      const double lane = (r.chance(0.5) ? 1 : -1) * r.uniform(0.15, 0.3) * p.width;
      addVehicle(s.b, x, lane, s.height(x, lane) - 0.02, lane > 0 ? 0 : kPi, r);
      drive(firstFace, 0.6, false, lane > 0 ? 1 : -1, x, s.extX - 3);
    }
    else
    {
      const bool parked = r.chance(0.5);
      const double off = parked ? 0.5 * p.crossingWidth - 1.2 : r.uniform(1.2, 2.5);
      const double x = s.xc + (r.chance(0.5) ? off : -off);
      const double y = r.uniform(-s.extY + 10, s.extY - 10);
      addVehicle(s.b, x, y, 0.0, 0.5 * kPi, r);
      // Right-hand traffic in the lanes; the ones beside the road stay parked.
      drive(firstFace, parked ? 0.0 : 1.0, true, x > s.xc ? 1 : -1, y, s.extY - 3);
    }
  }
  if (!moving.empty())
    s.mesh.comments.emplace_back(kMovingVehiclesComment, encodeMovingVehicles(moving));
}

/// Trees and buildings where the bridge, its approaches and the crossing leave room.
void addTreesAndBuildings(const Surroundings& s, SceneRandom& r)
{
  const BridgeParameters& p = s.p;
  MeshBuilder& b = s.b;
  for (int t = 0, attempts = 0; t < p.trees && attempts < 50 * p.trees; ++attempts)
  {
    const double x = r.uniform(-s.extX + 3, s.extX - 3), y = r.uniform(-s.extY + 3, s.extY - 3);
    const double crown = r.uniform(1.5, 3.5);
    if (s.blocked(x, y, crown))
      continue;
    ++t;
    const double trunkH = r.uniform(2.0, 4.5);
    const double z = s.height(x, y) - 0.3;
    b.setClass(kBackground, SurfaceMaterial::Bark);
    b.cylinder({ x, y, z }, r.uniform(0.15, 0.3), 0.12, trunkH + 0.3 + 0.5 * crown, 8);
    b.setClass(kBackground, SurfaceMaterial::Foliage);
    const std::uint64_t jitterSeed = r.bits();
    b.blob({ x, y, z + 0.3 + trunkH + 0.8 * crown }, { crown, crown * r.uniform(0.8, 1.2), crown * r.uniform(0.8, 1.3) },
      [jitterSeed](int i) { return 2.0 * FastRandom(streamSeed(jitterSeed, std::uint64_t(i))).uniform() - 1.0; });
  }
  for (int k = 0, attempts = 0; k < p.buildings && attempts < 100 * p.buildings; ++attempts)
  {
    const double x = r.uniform(-s.extX + 12, s.extX - 12), y = r.uniform(-s.extY + 10, s.extY - 10);
    const double lx = r.uniform(8, 20), ly = r.uniform(8, 14), h = r.uniform(4, 14);
    if (s.blocked(x, y, 0.5 * std::max(lx, ly) + 18))
      continue;
    ++k;
    double z = s.height(x, y);
    for (double sx : { -0.5, 0.5 })
      for (double sy : { -0.5, 0.5 })
        z = std::min(z, s.height(x + sx * lx, y + sy * ly));
    b.setClass(kBackground, r.chance(0.5) ? SurfaceMaterial::Brick : SurfaceMaterial::Concrete);
    const double yaw = r.uniform(-0.3, 0.3);
    b.box({ x - lx / 2, y - ly / 2, z - 0.5 }, { x + lx / 2, y + ly / 2, z + h }, yaw);
    b.setClass(kBackground, SurfaceMaterial::Glass);
    b.box({ x - lx / 2 - 0.05, y - ly / 2 - 0.05, z + h }, { x + lx / 2 + 0.05, y + ly / 2 + 0.05, z + h + 0.3 }, yaw);
  }
}

} // namespace

void addSceneBackground(const BridgeParameters& p, LabelledMesh& mesh)
{
  MeshBuilder b(mesh);
  b.setMaxSegment(alignmentMaxSegment(p));
  const double halfL = 0.5 * p.length, halfW = 0.5 * p.width;
  const Surroundings s{ p, mesh, b, halfL, halfW, p.deckTopZ() - 0.03, crossingCentreX(p),
    halfL + 70, halfW + 55, terrainShape(p) };
  addTerrain(s);
  addBarriersAndLamps(s);
  SceneRandom r(streamSeed(p.seed, 202));
  SceneRandom traffic(streamSeed(p.seed, 303));
  addVehicles(s, r, traffic);
  addTreesAndBuildings(s, r);
  addSceneExtras(b, p);
}

} // namespace trestle::sim
