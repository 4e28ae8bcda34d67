// Superstructures that are not girders under a deck: the deck arch (ribs below the deck carrying
// it on spandrel columns) and the through truss (the deck between two trusses). Every member of
// either is superstructure; the arch's springing blocks are substructure, as foundations are.

#include "core/sim/BridgeGenerator.h"
#include "core/sim/MeshBuilder.h"

#include <algorithm>
#include <cmath>

namespace trestle::sim
{

ArchGeometry archGeometry(const BridgeParameters& p)
{
  ArchGeometry a;
  double x = -0.5 * p.length;
  for (int s = 0; s < p.crossingSpan; ++s)
    x += p.spanLengths[static_cast<std::size_t>(s)];
  const double span = p.spanLengths[static_cast<std::size_t>(p.crossingSpan)];
  a.centreX = x + 0.5 * span;
  a.halfSpan = 0.5 * span;
  a.ribHalfDepth = std::clamp(span / 70.0, 0.45, 0.85);
  a.ribHalfWidth = 0.5;
  a.rise = p.archRise;
  // The crown's rib top touches the deck girders' undersides.
  a.springZ = p.clearance - a.ribHalfDepth - a.rise;
  return a;
}

std::vector<double> archRibY(const BridgeParameters& p)
{
  const double rib = 0.5 * p.width - std::max(1.5, 0.2 * p.width);
  return p.width >= 14 ? std::vector<double>{ -rib, 0.0, rib } : std::vector<double>{ -rib, rib };
}

void addDeckArch(MeshBuilder& b, const BridgeParameters& p)
{
  const ArchGeometry a = archGeometry(p);
  const std::vector<double> ribY = archRibY(p);
  const double x0 = a.centreX - a.halfSpan, x1 = a.centreX + a.halfSpan;
  b.setClass(kSuperstructure, SurfaceMaterial::Concrete);
  // Ribs as chains of straight pieces about 1 m long.
  const int pieces = std::max(8, static_cast<int>(std::ceil(2 * a.halfSpan)));
  for (const double y : ribY)
    for (int k = 0; k < pieces; ++k)
    {
      const double xa = x0 + (x1 - x0) * k / pieces, xb = x0 + (x1 - x0) * (k + 1) / pieces;
      b.beam({ xa, y, a.ribZ(xa) }, { xb, y, a.ribZ(xb) }, a.ribHalfWidth, a.ribHalfDepth);
    }
  // Spandrel columns from the rib tops to the deck girders, about every 5 m; none where the rib
  // already meets the deck.
  const double deckUnder = p.clearance;
  const int bays = std::max(4, static_cast<int>(std::round(2 * a.halfSpan / 5.0)));
  for (int k = 1; k < bays; ++k)
  {
    const double x = x0 + (x1 - x0) * k / bays;
    const double top = a.ribZ(x) + a.ribHalfDepth;
    if (deckUnder - top < 0.4)
      continue;
    for (const double y : ribY)
      b.box({ x - 0.25, y - 0.35, top - 0.1 }, { x + 0.25, y + 0.35, deckUnder + 0.02 });
    // A cross beam on the columns, under the girders.
    b.box({ x - 0.3, ribY.front() - 0.35, deckUnder - 0.5 }, { x + 0.3, ribY.back() + 0.35, deckUnder });
  }
  // Struts between the ribs about every 10 m.
  const int struts = std::max(2, static_cast<int>(std::round(2 * a.halfSpan / 10.0)));
  for (int k = 1; k < struts; ++k)
  {
    const double x = x0 + (x1 - x0) * k / struts, z = a.ribZ(x);
    for (std::size_t i = 0; i + 1 < ribY.size(); ++i)
      b.beam({ x, ribY[i] + a.ribHalfWidth, z }, { x, ribY[i + 1] - a.ribHalfWidth, z }, 0.25, 0.35);
  }
  // Springing blocks (skewbacks), set into the valley's slopes.
  b.setClass(kSubstructure, SurfaceMaterial::Concrete);
  for (const double xs : { x0, x1 })
  {
    // 2.5 m outwards (away from the arch's centre), 0.8 m inwards.
    const bool left = xs < a.centreX;
    b.box({ left ? xs - 2.5 : xs - 0.8, ribY.front() - 1.5, a.springZ - 3.0 },
      { left ? xs + 0.8 : xs + 2.5, ribY.back() + 1.5, a.springZ + 1.2 });
  }
}

double trussHalfSpacing(const BridgeParameters& p) noexcept { return 0.5 * p.width + 0.45; }

void addThroughTruss(MeshBuilder& b, const BridgeParameters& p, const std::vector<double>& ends)
{
  b.setClass(kSuperstructure, SurfaceMaterial::Steel);
  const double yt = trussHalfSpacing(p);
  const double zb = p.girderTopZ() + 0.1; // bottom chord centre, beside the deck slab
  const double zt = zb + p.trussHeight;
  for (std::size_t s = 0; s + 1 < ends.size(); s += 2)
  {
    const double xa = ends[s], xb = ends[s + 1];
    int n = std::max(4, static_cast<int>(std::round((xb - xa) / 5.5)));
    n += n % 2; // an even number of panels, symmetric about mid-span
    auto nodeX = [&](int k) { return xa + (xb - xa) * k / n; };
    for (const double y : { -yt, yt })
    {
      b.beam({ xa, y, zb }, { xb, y, zb }, 0.3, 0.35); // bottom chord
      b.beam({ nodeX(1), y, zt }, { nodeX(n - 1), y, zt }, 0.3, 0.35); // top chord
      b.beam({ xa, y, zb }, { nodeX(1), y, zt }, 0.3, 0.3); // end posts
      b.beam({ xb, y, zb }, { nodeX(n - 1), y, zt }, 0.3, 0.3);
      for (int k = 1; k < n; ++k)
        b.beam({ nodeX(k), y, zb + 0.3 }, { nodeX(k), y, zt - 0.3 }, 0.2, 0.2); // verticals
      // Pratt diagonals, falling towards mid-span.
      for (int k = 1; k < n / 2; ++k)
        b.beam({ nodeX(k), y, zt - 0.3 }, { nodeX(k + 1), y, zb + 0.3 }, 0.18, 0.18);
      for (int k = n / 2 + 1; k < n; ++k)
        b.beam({ nodeX(k), y, zt - 0.3 }, { nodeX(k - 1), y, zb + 0.3 }, 0.18, 0.18);
    }
    // Overhead bracing: struts at the top nodes, X braces between them, deeper portal struts.
    for (int k = 1; k < n; ++k)
    {
      const bool portal = k == 1 || k == n - 1;
      b.beam({ nodeX(k), -yt + 0.3, zt }, { nodeX(k), yt - 0.3, zt }, portal ? 0.2 : 0.12, portal ? 0.45 : 0.18);
      if (k + 1 < n)
      {
        b.beam({ nodeX(k), -yt + 0.3, zt + 0.1 }, { nodeX(k + 1), yt - 0.3, zt + 0.1 }, 0.07, 0.07);
        b.beam({ nodeX(k), yt - 0.3, zt + 0.1 }, { nodeX(k + 1), -yt + 0.3, zt + 0.1 }, 0.07, 0.07);
      }
    }
    // Floor beams under the deck at every bottom node.
    for (int k = 0; k <= n; ++k)
    {
      const double x = std::clamp(nodeX(k), xa + 0.25, xb - 0.25);
      b.box({ x - 0.2, -yt, p.clearance }, { x + 0.2, yt, p.girderTopZ() });
    }
  }
  b.setClass(kSuperstructure, SurfaceMaterial::Concrete);
}

} // namespace trestle::sim
