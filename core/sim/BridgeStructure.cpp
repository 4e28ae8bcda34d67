// The bridge itself: girders and deck (superstructure), parapets, piers with caps and abutments
// with wing walls (substructure). Arches and trusses are in BridgeFamilies.cpp, what stands on
// the deck besides the parapets in DeckFurniture.cpp.

#include "core/sim/BridgeAlignment.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/MeshBuilder.h"

#include <algorithm>
#include <cmath>

namespace trestle::sim
{
namespace
{

// I girder (PSC I): bottom flange, tapered web, top flange; y-z profile centred on y = 0.
std::vector<Vec2> iGirderProfile(double depth, double z0)
{
  const double bf = 0.35, tf = 0.45, web = 0.1;
  const double bh = 0.25, bt = 0.15, th = 0.15, tt = 0.1;
  return { { -bf, z0 }, { bf, z0 }, { bf, z0 + bh }, { web, z0 + bh + bt },
    { web, z0 + depth - th - tt }, { tf, z0 + depth - th }, { tf, z0 + depth },
    { -tf, z0 + depth }, { -tf, z0 + depth - th }, { -web, z0 + depth - th - tt },
    { -web, z0 + bh + bt }, { -bf, z0 + bh } };
}

// T girder: wide top flange (half width `flange`), web with a small fillet.
std::vector<Vec2> tGirderProfile(double depth, double z0, double flange)
{
  const double web = 0.2, th = 0.2;
  return { { -web, z0 }, { web, z0 }, { web, z0 + depth - th - 0.1 },
    { web + 0.15, z0 + depth - th }, { flange, z0 + depth - th }, { flange, z0 + depth },
    { -flange, z0 + depth }, { -flange, z0 + depth - th }, { -web - 0.15, z0 + depth - th },
    { -web, z0 + depth - th - 0.1 } };
}

// New Jersey barrier profile for the barrier at y in [inner, outer] (outer = deck edge side),
// base at z0. `dir` = +1 for the +y side.
std::vector<Vec2> barrierProfile(double outer, double base, double height, double z0, double dir)
{
  const double inner = outer - dir * base;
  const double top = 0.18;
  auto y = [&](double fromOuter) { return outer - dir * fromOuter; };
  std::vector<Vec2> p = { { outer, z0 }, { inner, z0 }, { y(base - 0.05), z0 + 0.08 },
    { y(top + 0.08), z0 + 0.33 }, { y(top), z0 + height }, { outer, z0 + height } };
  (void)inner;
  if (dir < 0)
    std::reverse(p.begin(), p.end());
  return p;
}

SurfaceMaterial parapetMaterial(ParapetType t)
{
  return t == ParapetType::ConcreteBarrier || t == ParapetType::SolidWall ? SurfaceMaterial::Concrete
                                                                          : SurfaceMaterial::Steel;
}

// Welded steel plate girder: wide thin flanges, a slender web.
std::vector<Vec2> plateGirderProfile(double depth, double z0)
{
  const double bf = 0.25, tf = 0.3, web = 0.012, bt = 0.04, tt = 0.035;
  return { { -bf, z0 }, { bf, z0 }, { bf, z0 + bt }, { web, z0 + bt }, { web, z0 + depth - tt },
    { tf, z0 + depth - tt }, { tf, z0 + depth }, { -tf, z0 + depth }, { -tf, z0 + depth - tt },
    { -web, z0 + depth - tt }, { -web, z0 + bt }, { -bf, z0 + bt } };
}

// X-braced cross-frames between neighbouring steel girders every 6 m along each span.
void addCrossFrames(MeshBuilder& b, const std::vector<double>& girderY, const std::vector<double>& ends,
  double zBottom, double zTop)
{
  const double lo = zBottom + 0.1, hi = zTop - 0.1, t = 0.06;
  for (std::size_t s = 0; s + 1 < ends.size(); s += 2)
  {
    const int frames = std::max(1, static_cast<int>((ends[s + 1] - ends[s]) / 6.0));
    for (int f = 1; f < frames; ++f)
    {
      const double x = ends[s] + (ends[s + 1] - ends[s]) * f / frames;
      for (std::size_t g = 0; g + 1 < girderY.size(); ++g)
      {
        const double a = girderY[g] + 0.02, c = girderY[g + 1] - 0.02;
        b.extrudeAlongX({ { a, lo }, { a, lo + t }, { c, hi }, { c, hi - t } }, x - 0.05, x + 0.05);
        b.extrudeAlongX({ { a, hi - t }, { a, hi }, { c, lo + t }, { c, lo } }, x - 0.05, x + 0.05);
      }
    }
  }
}

} // namespace

void addBarrier(MeshBuilder& b, const BridgeParameters& p, double side, double x0, double x1,
  double z0)
{
  const double outer = side * 0.5 * p.width;
  auto across = [&](double fromOuter) { return outer - side * fromOuter; };
  auto slab = [&](double inner, double outerEdge, double zLo, double zHi, double a, double c) {
    b.box({ a, std::min(across(inner), across(outerEdge)), zLo },
          { c, std::max(across(inner), across(outerEdge)), zHi });
  };
  switch (p.parapetType)
  {
    case ParapetType::ConcreteBarrier:
      b.extrudeAlongX(barrierProfile(outer, p.parapetBaseWidth, p.parapetHeight, z0, side), x0, x1);
      return;
    case ParapetType::SolidWall:
      slab(p.parapetBaseWidth, 0, z0, z0 + p.parapetHeight, x0, x1);
      return;
    case ParapetType::MeshFence:
    case ParapetType::NoiseWall:
    {
      // A curb, posts, then wires every 0.2 m (fence) or panels (noise wall) between them.
      const double curbH = 0.2, postEvery = p.parapetType == ParapetType::NoiseWall ? 4.0 : 2.5;
      slab(0.35, 0, z0, z0 + curbH, x0, x1);
      const int posts = std::max(1, static_cast<int>((x1 - x0) / postEvery));
      for (int i = 0; i <= posts; ++i)
      {
        const double x = x0 + (x1 - x0) * i / posts;
        slab(0.22, 0.12, z0 + curbH, z0 + p.parapetHeight, x - 0.06, x + 0.06);
      }
      if (p.parapetType == ParapetType::NoiseWall)
        slab(0.2, 0.14, z0 + curbH, z0 + p.parapetHeight, x0, x1);
      else
      {
        for (double x = x0; x < x1; x += 0.2)
          slab(0.175, 0.165, z0 + curbH, z0 + p.parapetHeight, x, x + 0.01);
        for (const double h : { 0.0, 0.5, 1.0 })
        {
          const double z = z0 + curbH + (p.parapetHeight - curbH - 0.04) * h;
          slab(0.18, 0.16, z, z + 0.04, x0, x1);
        }
      }
      return;
    }
    case ParapetType::PedestrianRailing:
    {
      // Posts every 1.5 m, a handrail and a bottom rail, balusters every 0.13 m between them.
      const int posts = std::max(1, static_cast<int>((x1 - x0) / 1.5));
      for (int i = 0; i <= posts; ++i)
      {
        const double x = x0 + (x1 - x0) * i / posts;
        slab(0.15, 0.05, z0, z0 + p.parapetHeight, x - 0.04, x + 0.04);
      }
      slab(0.16, 0.04, z0 + p.parapetHeight - 0.06, z0 + p.parapetHeight, x0, x1);
      slab(0.13, 0.07, z0 + 0.08, z0 + 0.14, x0, x1);
      for (double x = x0 + 0.065; x < x1; x += 0.13)
        slab(0.11, 0.09, z0 + 0.14, z0 + p.parapetHeight - 0.06, x, x + 0.02);
      return;
    }
    case ParapetType::SteelRailing: break;
  }
  // Steel railing: a low concrete curb, posts every 2 m and three rails.
  const double curbH = 0.25;
  const double yIn = outer - side * 0.4, yMid = outer - side * 0.2;
  b.box({ x0, std::min(yIn, outer), z0 }, { x1, std::max(yIn, outer), z0 + curbH });
  const int posts = std::max(1, static_cast<int>((x1 - x0) / 2.0));
  for (int i = 0; i <= posts; ++i)
  {
    const double x = x0 + (x1 - x0) * i / posts;
    b.box({ x - 0.05, yMid - 0.05, z0 + curbH }, { x + 0.05, yMid + 0.05, z0 + p.parapetHeight });
  }
  for (double h : { 0.45, 0.75, 1.0 })
  {
    const double z = z0 + curbH + (p.parapetHeight - curbH) * h - 0.04;
    b.box({ x0, yMid - 0.06, z }, { x1, yMid + 0.06, z + 0.08 });
  }
}

namespace
{
// Deck with cross-fall and girders (or the arch or truss that carries the deck); returns the
// girders' centre lines across the bridge (empty for a slab or a truss).
std::vector<double> addSuperstructure(MeshBuilder& b, const BridgeParameters& p)
{
  const double halfW = 0.5 * p.width;
  const double halfL = 0.5 * p.length;
  const double zGb = p.clearance;
  const double zGt = p.girderTopZ();
  const double zDt = p.deckTopZ();
  const double deckEnd = p.deckEndX();
  const double girderEnd = halfL + 1.0; // 0.1 m into the backwall: hidden from every sensor
  const std::vector<double> piers = p.pierPositions();

  // ---- superstructure: deck with cross-fall, girders ------------------------------------------
  b.setClass(kSuperstructure, SurfaceMaterial::Concrete);
  const double crown = zDt + p.crossFall * halfW;
  b.extrudeAlongX({ { -halfW, zGt }, { halfW, zGt }, { halfW, zDt }, { 0, crown }, { -halfW, zDt } },
    -deckEnd, deckEnd);

  std::vector<double> girderY;
  if (p.girderType == GirderType::BoxGirder)
  {
    // Trapezoidal single-cell boxes, continuous over the piers.
    const int n = p.girderCount;
    const double topW = 0.55 * p.width / n;
    for (int i = 0; i < n; ++i)
    {
      const double yc = -halfW + p.width * (i + 0.5) / n;
      girderY.push_back(yc);
      const double t = 0.5 * topW, bt = 0.35 * topW;
      b.extrudeAlongX({ { yc - bt, zGb }, { yc + bt, zGb }, { yc + t, zGt }, { yc - t, zGt } },
        -girderEnd, girderEnd);
    }
  }
  else if (p.girderType != GirderType::Slab)
  {
    const int n = p.girderCount;
    const double overhang = std::min(1.2, 0.08 * p.width);
    const double spacing = (p.width - 2 * overhang) / (n - 1);
    if (p.girderType != GirderType::ThroughTruss)
      for (int i = 0; i < n; ++i)
        girderY.push_back(-halfW + overhang + i * spacing);
    // Simply supported spans stop 5 cm short of the pier centre line on each side; continuous
    // girders (and an arch's deck girders) run through.
    std::vector<double> ends = { -girderEnd };
    if (!p.continuous && p.girderType != GirderType::DeckArch)
      for (double x : piers)
      {
        ends.push_back(x - 0.05);
        ends.push_back(x + 0.05);
      }
    ends.push_back(girderEnd);
    const bool steel = p.girderType == GirderType::SteelPlateGirder;
    if (steel)
      b.setClass(kSuperstructure, SurfaceMaterial::Steel);
    if (p.girderType == GirderType::ThroughTruss)
      addThroughTruss(b, p, ends);
    for (std::size_t s = 0; s + 1 < ends.size(); s += 2)
      for (double yc : girderY)
      {
        std::vector<Vec2> prof = steel ? plateGirderProfile(p.girderDepth, zGb)
          : p.girderType == GirderType::IGirder
          ? iGirderProfile(p.girderDepth, zGb)
          : p.girderType == GirderType::DeckArch
          ? std::vector<Vec2>{ { -0.2, zGb }, { 0.2, zGb }, { 0.2, zGt }, { -0.2, zGt } }
          : tGirderProfile(p.girderDepth, zGb, std::min(0.5 * spacing - 0.02, 1.2));
        for (Vec2& v : prof)
          v.x += yc;
        b.extrudeAlongX(prof, ends[s], ends[s + 1]);
      }
    if (steel)
      addCrossFrames(b, girderY, ends, zGb, zGt);
    b.setClass(kSuperstructure, SurfaceMaterial::Concrete);
  }
  if (p.girderType == GirderType::DeckArch)
    addDeckArch(b, p);
  return girderY;
}

// Half the width of the bearing line the piers and abutments carry.
double supportHalfWidth(const BridgeParameters& p, const std::vector<double>& girderY)
{
  const double halfW = 0.5 * p.width;
  return p.girderType == GirderType::BoxGirder
    ? 0.5 * p.width * (1.0 - 0.45 / p.girderCount) // boxes sit inside the width
    : p.girderType == GirderType::ThroughTruss ? trussHalfSpacing(p) + 0.5
    : girderY.empty() ? std::max(1.0, halfW - 0.5) // a slab rests on its full width
                      : std::max(std::fabs(girderY.front()), std::fabs(girderY.back())) + 0.6;
}

// Piers with caps and footings.
void addPiers(MeshBuilder& b, const BridgeParameters& p, double supportHalf)
{
  const double zGb = p.clearance;
  const std::vector<double> piers = p.pierPositions();
  // ---- substructure: piers, caps, footings ----------------------------------------------------
  b.setClass(kSubstructure, SurfaceMaterial::Concrete);
  const double zCapBottom = zGb - p.capHeight;
  for (double xp : piers)
  {
    const double cw = 0.5 * p.capWidth;
    const double footingZ = -2.0, footingTop = -0.6;
    switch (p.pierType)
    {
      case PierType::SingleColumn:
      {
        b.box({ xp - cw, -supportHalf, zCapBottom }, { xp + cw, supportHalf, zGb });
        b.cylinder({ xp, 0, footingTop }, 0.5 * p.columnDiameter, 0.5 * p.columnDiameter,
          zCapBottom - footingTop + 0.05, 24);
        b.box({ xp - 2.0, -2.5, footingZ }, { xp + 2.0, 2.5, footingTop });
        break;
      }
      case PierType::MultiColumn:
      {
        b.box({ xp - cw, -supportHalf, zCapBottom }, { xp + cw, supportHalf, zGb });
        const int m = p.columnsPerPier;
        const double span = 2 * (supportHalf - 1.2);
        for (int c = 0; c < m; ++c)
        {
          const double yc = m == 1 ? 0.0 : -0.5 * span + span * c / (m - 1);
          b.cylinder({ xp, yc, footingTop }, 0.5 * p.columnDiameter, 0.5 * p.columnDiameter,
            zCapBottom - footingTop + 0.05, 20);
          b.box({ xp - 1.3, yc - 1.3, footingZ }, { xp + 1.3, yc + 1.3, footingTop });
        }
        break;
      }
      case PierType::WallPier:
      {
        b.box({ xp - cw, -supportHalf, zCapBottom }, { xp + cw, supportHalf, zGb });
        const double t = 0.5 * std::min(1.2, p.capWidth - 0.4);
        b.box({ xp - t, -(supportHalf - 0.8), footingTop }, { xp + t, supportHalf - 0.8, zCapBottom + 0.05 });
        b.box({ xp - 1.8, -(supportHalf - 0.3), footingZ }, { xp + 1.8, supportHalf - 0.3, footingTop });
        break;
      }
      case PierType::PileBent:
      {
        b.box({ xp - cw, -supportHalf, zCapBottom }, { xp + cw, supportHalf, zGb });
        const int m = p.columnsPerPier;
        const double r = 0.5 * p.columnDiameter;
        for (int c = 0; c < m; ++c)
        {
          const double yc = -supportHalf + r + (2 * supportHalf - 2 * r) * (m == 1 ? 0.5 : double(c) / (m - 1));
          b.box({ xp - r, yc - r, -1.0 }, { xp + r, yc + r, zCapBottom + 0.05 });
        }
        break;
      }
      case PierType::Hammerhead:
      {
        // Tapered cantilever cap over a rectangular shaft.
        const double shaftHalfY = std::clamp(0.12 * p.width, 1.5, 2.8);
        const double capH = p.capHeight * 1.3;
        b.extrudeAlongX({ { -supportHalf, zGb - 0.6 * capH }, { -shaftHalfY, zGb - capH },
                          { shaftHalfY, zGb - capH }, { supportHalf, zGb - 0.6 * capH },
                          { supportHalf, zGb }, { -supportHalf, zGb } },
          xp - cw, xp + cw);
        b.box({ xp - 0.75, -shaftHalfY, footingTop }, { xp + 0.75, shaftHalfY, zGb - capH + 0.05 });
        b.box({ xp - 2.2, -shaftHalfY - 1.0, footingZ }, { xp + 2.2, shaftHalfY + 1.0, footingTop });
        break;
      }
    }
  }
}

// Abutments with backwall and wing walls, partly buried in the embankment.
void addAbutments(MeshBuilder& b, const BridgeParameters& p, double supportHalf)
{
  const double halfW = 0.5 * p.width;
  const double halfL = 0.5 * p.length;
  const double zGb = p.clearance;
  const double zDt = p.deckTopZ();
  for (double s : { -1.0, 1.0 })
  {
    const double front = s * halfL;
    const double back = s * (halfL + p.abutmentThickness);
    const double backwallFront = s * (halfL + 0.9);
    auto lo = [](double a, double c) { return std::min(a, c); };
    auto hi = [](double a, double c) { return std::max(a, c); };
    const double ay = std::max(halfW + 0.3, supportHalf);
    double wingLength = p.wingWallLength;
    if (p.abutmentType == AbutmentType::SpillThrough)
    {
      // A cap beam on a row of columns; the embankment slopes up through the columns to just
      // under the cap, so mostly the cap and the column tops show. Short wing walls.
      const double capBottom = zGb - 1.4;
      b.box({ lo(front, back), -ay, capBottom }, { hi(front, back), ay, zGb });
      const int columns = std::clamp(static_cast<int>(p.width / 5.0) + 1, 2, 7);
      const double xc = 0.5 * (front + back);
      for (int c = 0; c < columns; ++c)
      {
        const double y = -ay + 0.8 + (2 * ay - 1.6) * c / (columns - 1);
        b.cylinder({ xc, y, -2.0 }, 0.45, 0.45, capBottom + 2.05, 16);
      }
      wingLength = std::min(wingLength, 3.0);
    }
    else
      b.box({ lo(front, back), -ay, -2.0 }, { hi(front, back), ay, zGb }); // stem + seat
    b.box({ lo(backwallFront, back), -ay, zGb }, { hi(backwallFront, back), ay, zDt }); // backwall
    b.box({ lo(front, back) - 0.8, -ay - 0.5, -3.0 }, { hi(front, back) + 0.8, ay + 0.5, -2.0 });
    const double wingEnd = s * (halfL + p.abutmentThickness + wingLength);
    for (double side : { -1.0, 1.0 })
    {
      const double y0 = side * ay, y1 = side * (ay + 0.45);
      // Wing top falls from the deck top at the abutment to 1.5 m lower at its far end.
      b.extrudeAlongY({ { front, -2.0 }, { wingEnd, -2.0 }, { wingEnd, zDt - 1.5 }, { front, zDt + 0.2 } },
        lo(y0, y1), hi(y0, y1));
    }
  }
}
} // namespace

void addBridgeStructure(const BridgeParameters& p, LabelledMesh& mesh)
{
  MeshBuilder b(mesh);
  b.setMaxSegment(alignmentMaxSegment(p));
  const std::vector<double> girderY = addSuperstructure(b, p);
  b.setClass(kParapet, parapetMaterial(p.parapetType));
  for (double side : { -1.0, 1.0 })
    addBarrier(b, p, side, -p.deckEndX(), p.deckEndX(), p.parapetBaseZ());
  addDeckFurniture(b, p);
  const double supportHalf = supportHalfWidth(p, girderY);
  addPiers(b, p, supportHalf);
  addAbutments(b, p, supportHalf);
}

BridgeScene generateBridgeScene(const BridgeParameters& parameters)
{
  BridgeScene scene;
  scene.parameters = parameters;
  scene.mesh.reserve(200000, 300000);
  addBridgeStructure(parameters, scene.mesh);
  addSceneBackground(parameters, scene.mesh);
  applyAlignment(parameters, scene.mesh);
  scene.mesh.comments.emplace_back("generator", "trestle bridge generator 1");
  scene.mesh.comments.emplace_back("seed", std::to_string(parameters.seed));
  return scene;
}

BridgeScene generateBridgeScene(std::uint64_t seed)
{
  return generateBridgeScene(BridgeParameters::random(seed));
}

} // namespace trestle::sim
