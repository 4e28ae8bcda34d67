#include "core/sim/BridgeParameters.h"

#include "core/sim/Random.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace trestle::sim
{

const char* girderTypeName(GirderType t) noexcept
{
  switch (t)
  {
    case GirderType::IGirder: return "I girder";
    case GirderType::TGirder: return "T girder";
    case GirderType::BoxGirder: return "box girder";
    case GirderType::Slab: return "slab";
    case GirderType::SteelPlateGirder: return "steel plate girder";
  }
  return "?";
}
const char* parapetTypeName(ParapetType t) noexcept
{
  switch (t)
  {
    case ParapetType::ConcreteBarrier: return "concrete barrier";
    case ParapetType::SteelRailing: return "steel railing";
    case ParapetType::SolidWall: return "solid parapet wall";
    case ParapetType::MeshFence: return "mesh fence";
    case ParapetType::NoiseWall: return "noise wall";
  }
  return "?";
}
const char* pierTypeName(PierType t) noexcept
{
  switch (t)
  {
    case PierType::SingleColumn: return "single column";
    case PierType::MultiColumn: return "multi-column with cap beam";
    case PierType::WallPier: return "wall pier";
    case PierType::Hammerhead: return "hammerhead";
    case PierType::PileBent: return "pile bent";
  }
  return "?";
}
const char* crossingName(Crossing c) noexcept { return c == Crossing::Road ? "road" : "river"; }

std::vector<double> BridgeParameters::pierPositions() const
{
  std::vector<double> x;
  double at = -0.5 * length;
  for (int s = 0; s + 1 < spans; ++s)
  {
    at += spanLengths[static_cast<std::size_t>(s)];
    x.push_back(at);
  }
  return x;
}

BridgeParameters BridgeParameters::random(std::uint64_t seed)
{
  SceneRandom r(mixSeed(seed));
  BridgeParameters p;
  p.seed = seed;
  p.spans = r.integer(1, 4);
  // A single prestressed girder span rarely exceeds ~45 m; longer bridges get more spans.
  const double maxLength = p.spans == 1 ? 45.0 : 74.0;
  const double minLength = std::max(38.0, 18.0 * p.spans);
  p.length = r.uniform(minLength, std::max(minLength, maxLength));
  // Span lengths vary by up to ±12 % around the mean, then are rescaled to the total.
  double sum = 0;
  for (int s = 0; s < p.spans; ++s)
  {
    p.spanLengths.push_back(r.uniform(0.88, 1.12));
    sum += p.spanLengths.back();
  }
  for (double& s : p.spanLengths)
    s *= p.length / sum;
  p.width = r.uniform(11.0, 36.0);
  p.clearance = r.uniform(4.0, 5.0);
  const double typeDraw = r.uniform();
  p.girderType = typeDraw < 0.45 ? GirderType::IGirder
    : typeDraw < 0.8             ? GirderType::TGirder
                                 : GirderType::BoxGirder;
  const double maxSpan = *std::max_element(p.spanLengths.begin(), p.spanLengths.end());
  p.girderDepth = std::clamp(maxSpan / 18.0 + r.uniform(-0.2, 0.2), 1.2, 2.4);
  if (p.girderType == GirderType::BoxGirder)
    p.girderCount = p.width > 20 ? 2 : 1;
  else
  {
    // Girder spacing between ~1.6 and ~4.5 m.
    const int lo = std::clamp(static_cast<int>(std::ceil((p.width - 2.0) / 4.5)) + 1, 3, 8);
    const int hi = std::clamp(static_cast<int>(std::floor((p.width - 2.0) / 1.6)) + 1, 3, 8);
    p.girderCount = r.integer(std::min(lo, hi), std::max(lo, hi));
  }
  p.deckThickness = r.uniform(0.22, 0.28);
  p.crossFall = r.uniform(0.015, 0.025);
  p.parapetType = r.chance(0.65) ? ParapetType::ConcreteBarrier : ParapetType::SteelRailing;
  p.parapetHeight = p.parapetType == ParapetType::ConcreteBarrier ? r.uniform(0.81, 1.07)
                                                                  : r.uniform(1.0, 1.2);
  p.parapetBaseWidth = p.parapetType == ParapetType::ConcreteBarrier ? r.uniform(0.4, 0.55) : 0.4;
  const double pierDraw = r.uniform();
  p.pierType = pierDraw < 0.25 ? PierType::SingleColumn
    : pierDraw < 0.6           ? PierType::MultiColumn
    : pierDraw < 0.8           ? PierType::WallPier
                               : PierType::Hammerhead;
  p.columnsPerPier = p.pierType == PierType::MultiColumn
    ? std::clamp(static_cast<int>(p.width / 6.0) + r.integer(0, 1), 2, 5)
    : 1;
  p.columnDiameter = p.pierType == PierType::SingleColumn ? r.uniform(1.8, 2.6) : r.uniform(1.0, 1.4);
  p.capHeight = r.uniform(1.2, 1.6);
  p.capWidth = r.uniform(1.6, 2.2);
  p.abutmentThickness = r.uniform(1.3, 1.8);
  p.wingWallLength = r.uniform(4.0, 8.0);
  p.crossing = r.chance(0.6) ? Crossing::Road : Crossing::River;
  p.crossingSpan = p.spans / 2; // the middle span (the wider one of the two middles)
  const double crossingSpanLength = p.spanLengths[static_cast<std::size_t>(p.crossingSpan)];
  p.crossingWidth = std::min(r.uniform(7.0, 12.0), crossingSpanLength - 10.0);
  p.barrierExtension = r.uniform(8.0, 25.0);
  p.lampSpacing = r.chance(0.8) ? r.uniform(15.0, 25.0) : 0.0;
  p.lampsBothSides = r.chance(0.5);
  p.trees = r.integer(10, 40);
  p.buildings = r.integer(1, 6);
  p.vehicles = r.integer(3, 10);
  return p;
}

namespace
{
const std::pair<const char*, GirderType> kFamilies[] = {
  { "i-girder", GirderType::IGirder }, { "t-girder", GirderType::TGirder },
  { "box-girder", GirderType::BoxGirder }, { "slab", GirderType::Slab },
  { "steel-plate-girder", GirderType::SteelPlateGirder },
};
} // namespace

bool parseGirderType(const std::string& name, GirderType& type) noexcept
{
  for (const auto& [n, t] : kFamilies)
    if (name == n)
    {
      type = t;
      return true;
    }
  return false;
}

std::string girderTypeNames()
{
  std::string names;
  for (const auto& f : kFamilies)
    names += std::string(names.empty() ? "" : ", ") + f.first;
  return names;
}

BridgeParameters BridgeParameters::randomVaried(std::uint64_t seed)
{
  SceneRandom r(mixSeed(seed ^ 0xfa411e5ull));
  const double family = r.uniform();
  return randomVaried(seed, family < 0.2    ? GirderType::IGirder
                            : family < 0.35 ? GirderType::TGirder
                            : family < 0.5  ? GirderType::BoxGirder
                            : family < 0.75 ? GirderType::Slab
                                            : GirderType::SteelPlateGirder);
}

BridgeParameters BridgeParameters::randomVaried(std::uint64_t seed, GirderType familyType)
{
  BridgeParameters p = random(seed);
  SceneRandom r(mixSeed(seed ^ 0xfa411e5ull));
  r.uniform(); // the family draw of randomVaried(seed)
  p.girderType = familyType;
  // Spans: slabs are short, steel girders long.
  p.spans = r.integer(1, 5);
  const double spanLo = p.girderType == GirderType::Slab ? 8 : (p.girderType == GirderType::SteelPlateGirder ? 20 : 15);
  const double spanHi = p.girderType == GirderType::Slab ? 20 : (p.girderType == GirderType::SteelPlateGirder ? 60 : 40);
  p.spanLengths.clear();
  p.length = 0;
  for (int s = 0; s < p.spans; ++s)
  {
    p.spanLengths.push_back(r.uniform(spanLo, spanHi));
    p.length += p.spanLengths.back();
  }
  // Longer than wide, as the flight planner reads a bridge's axis from its longer side.
  p.width = std::min(r.uniform(4.0, 35.0), std::max(4.0, 0.8 * p.length));
  p.clearance = r.uniform(2.0, 15.0);
  const double maxSpan = *std::max_element(p.spanLengths.begin(), p.spanLengths.end());
  if (p.girderType == GirderType::Slab)
  {
    p.girderDepth = 0;
    p.deckThickness = std::clamp(maxSpan / 22.0, 0.45, 0.95);
  }
  else if (p.girderType == GirderType::SteelPlateGirder)
    p.girderDepth = std::clamp(maxSpan / 22.0 + r.uniform(-0.2, 0.2), 1.0, 3.0);
  else
    p.girderDepth = std::clamp(maxSpan / 18.0 + r.uniform(-0.2, 0.2), 0.9, 2.4);
  if (p.girderType == GirderType::BoxGirder)
    p.girderCount = p.width > 20 ? 2 : 1;
  else
    p.girderCount = std::clamp(static_cast<int>(p.width / 2.8) + 1, 2, 10);
  const double parapet = r.uniform();
  p.parapetType = parapet < 0.3    ? ParapetType::ConcreteBarrier
                  : parapet < 0.5  ? ParapetType::SteelRailing
                  : parapet < 0.7  ? ParapetType::SolidWall
                  : parapet < 0.85 ? ParapetType::MeshFence
                                   : ParapetType::NoiseWall;
  p.parapetHeight = p.parapetType == ParapetType::NoiseWall ? r.uniform(2.0, 4.0)
                    : p.parapetType == ParapetType::MeshFence ? r.uniform(1.2, 2.0)
                                                               : r.uniform(0.8, 1.2);
  p.parapetBaseWidth = p.parapetType == ParapetType::ConcreteBarrier ? r.uniform(0.4, 0.55) : 0.3;
  const double pier = r.uniform();
  p.pierType = pier < 0.2    ? PierType::SingleColumn
               : pier < 0.45 ? PierType::MultiColumn
               : pier < 0.65 ? PierType::WallPier
               : pier < 0.8  ? PierType::Hammerhead
                             : PierType::PileBent;
  p.columnsPerPier = p.pierType == PierType::MultiColumn ? std::clamp(static_cast<int>(p.width / 6.0) + 1, 2, 6)
                     : p.pierType == PierType::PileBent  ? std::clamp(static_cast<int>(p.width / 1.8), 3, 14)
                                                         : 1;
  p.columnDiameter = p.pierType == PierType::SingleColumn ? r.uniform(1.6, 2.6)
                     : p.pierType == PierType::PileBent   ? r.uniform(0.4, 0.6)
                                                          : r.uniform(0.9, 1.4);
  p.crossingSpan = p.spans / 2;
  const double crossingSpanLength = p.spanLengths[static_cast<std::size_t>(p.crossingSpan)];
  p.crossingWidth = std::max(3.0, std::min(r.uniform(5.0, 12.0), crossingSpanLength - 4.0));
  if (p.parapetType == ParapetType::MeshFence || p.parapetType == ParapetType::NoiseWall)
    p.lampSpacing = 0; // no lamps stand on a fence
  return p;
}

std::string BridgeParameters::describe() const
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "seed " << seed << ": " << spans << " span(s) [";
  for (std::size_t i = 0; i < spanLengths.size(); ++i)
    s << (i ? " " : "") << spanLengths[i];
  s << "] = " << length << " m long, " << width << " m wide, clearance " << clearance
    << " m; " << girderCount << " x " << girderTypeName(girderType) << " depth " << girderDepth
    << "; " << parapetTypeName(parapetType) << " " << parapetHeight << " m; piers: "
    << pierTypeName(pierType);
  if (pierType == PierType::MultiColumn)
    s << " (" << columnsPerPier << " columns)";
  s << "; crossing " << crossingName(crossing) << " " << crossingWidth << " m; "
    << trees << " trees, " << buildings << " buildings, " << vehicles << " vehicles, ";
  if (lampSpacing > 0)
    s << "lamps every " << lampSpacing << " m" << (lampsBothSides ? " both sides" : " one side");
  else
    s << "no streetlamps";
  return s.str();
}

} // namespace trestle::sim
