#include "core/sim/BridgeParameters.h"

#include "core/sim/Random.h"
#include "core/util/Error.h"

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
    case GirderType::DeckArch: return "deck arch";
    case GirderType::ThroughTruss: return "through truss";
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
    case ParapetType::PedestrianRailing: return "pedestrian railing on a sidewalk";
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
const char* crossingName(Crossing c) noexcept
{
  switch (c)
  {
    case Crossing::Road: return "road";
    case Crossing::River: return "river";
    case Crossing::Railway: return "railway";
    case Crossing::Valley: return "valley";
  }
  return "?";
}
const char* abutmentTypeName(AbutmentType a) noexcept
{
  return a == AbutmentType::Cantilever ? "cantilever" : "spill-through";
}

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
  { "steel-plate-girder", GirderType::SteelPlateGirder }, { "deck-arch", GirderType::DeckArch },
  { "through-truss", GirderType::ThroughTruss },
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
  // Every family once in each run of 7 consecutive seeds.
  return randomVaried(seed, kFamilies[stratifiedChoice(seed, 7, 0xfa411e5ull)].second);
}

namespace
{
// Spans for the family: slabs short, steel girders and trusses long; a deck arch is one long
// arch span, with a short approach span at each end or none.
void drawSpans(BridgeParameters& p, SceneRandom& r)
{
  double lo = 15, hi = 40;
  int most = 5;
  switch (p.girderType)
  {
    case GirderType::Slab: lo = p.voidedSlab ? 12 : 8, hi = p.voidedSlab ? 25 : 20; break;
    case GirderType::SteelPlateGirder: lo = 20, hi = 60; break;
    case GirderType::BoxGirder: lo = 25, hi = 50; break;
    case GirderType::ThroughTruss: lo = 30, hi = 60, most = 3; break;
    default: break;
  }
  p.spanLengths.clear();
  if (p.girderType == GirderType::DeckArch)
  {
    const double arch = r.uniform(30, 60);
    if (r.chance(0.5))
    {
      const double approach = r.uniform(8, 14);
      p.spanLengths = { approach, arch, approach };
    }
    else
      p.spanLengths = { arch };
  }
  else
  {
    const int spans = r.integer(1, most);
    for (int s = 0; s < spans; ++s)
      p.spanLengths.push_back(r.uniform(lo, hi));
  }
  p.spans = static_cast<int>(p.spanLengths.size());
  p.length = 0;
  for (const double s : p.spanLengths)
    p.length += s;
}

// Every parapet type once in each run of 6 consecutive seeds (a truss's, inside it, is a curb
// barrier or a railing).
ParapetType drawParapet(std::uint64_t seed, GirderType family)
{
  const int pick = stratifiedChoice(seed, 6, 0x9a4a9e7ull);
  if (family == GirderType::ThroughTruss)
    return pick % 2 ? ParapetType::SteelRailing : ParapetType::ConcreteBarrier;
  return static_cast<ParapetType>(pick);
}

// Every pier type once in each run of 5 consecutive seeds.
PierType drawPier(std::uint64_t seed)
{
  return static_cast<PierType>(stratifiedChoice(seed, 5, 0x91e7ull));
}
} // namespace

BridgeParameters BridgeParameters::randomVaried(std::uint64_t seed, GirderType familyType)
{
  BridgeParameters p = random(seed); // trees, buildings, vehicles, lamps, deck details
  SceneRandom r(mixSeed(seed ^ 0xfa411e5ull));
  p.girderType = familyType;
  const bool arch = familyType == GirderType::DeckArch, truss = familyType == GirderType::ThroughTruss;
  p.voidedSlab = familyType == GirderType::Slab && r.chance(0.4);
  drawSpans(p, r);
  const double maxSpan = *std::max_element(p.spanLengths.begin(), p.spanLengths.end());

  // Longer than wide, as the flight planner reads a bridge's axis from its longer side; trusses
  // are narrow, as their floor beams span between the two trusses.
  p.width = std::min(r.uniform(4.0, 35.0), std::max(4.0, 0.8 * p.length));
  if (truss)
    p.width = r.uniform(6.0, 14.0);

  // What the bridge crosses, and how high above it.
  // Pile bents stand in shallow water or on low ground, not in a deep valley.
  p.pierType = drawPier(seed);
  const double crossing = r.uniform();
  p.crossing = arch            ? Crossing::Valley
               : crossing < 0.35 ? Crossing::Road
               : crossing < 0.65 ? Crossing::River
               : crossing < 0.8  ? Crossing::Railway
               : p.pierType == PierType::PileBent ? Crossing::River
                                 : Crossing::Valley;
  switch (p.crossing)
  {
    case Crossing::Road: p.clearance = r.uniform(4.5, 12.0); break;
    case Crossing::River: p.clearance = r.uniform(2.0, 12.0); break;
    case Crossing::Railway: p.clearance = r.uniform(6.5, 12.0); break;
    case Crossing::Valley: p.clearance = r.uniform(12.0, 40.0); break;
  }
  if (p.crossing == Crossing::Valley) // walls no steeper than about 1:1
    p.clearance = std::max(12.0, std::min(p.clearance, 0.5 * p.length + 4.0));

  // Depth of the superstructure for its span.
  switch (familyType)
  {
    case GirderType::Slab:
      p.girderDepth = 0;
      p.deckThickness = p.voidedSlab ? std::clamp(maxSpan / 20.0, 0.6, 1.25) : std::clamp(maxSpan / 22.0, 0.45, 0.95);
      break;
    case GirderType::SteelPlateGirder: p.girderDepth = std::clamp(maxSpan / 22.0 + r.uniform(-0.2, 0.2), 1.0, 3.0); break;
    case GirderType::DeckArch: p.girderDepth = r.uniform(0.7, 1.1); break; // deck girders on the spandrel columns
    case GirderType::ThroughTruss: p.girderDepth = r.uniform(0.8, 1.2); break; // floor beams
    default: p.girderDepth = std::clamp(maxSpan / 18.0 + r.uniform(-0.2, 0.2), 0.9, 2.4); break;
  }
  p.girderCount = familyType == GirderType::BoxGirder ? (p.width > 20 ? 2 : 1)
                                                      : std::clamp(static_cast<int>(p.width / 2.8) + 1, 2, 10);
  p.continuous = familyType == GirderType::BoxGirder ||
    ((familyType == GirderType::SteelPlateGirder || familyType == GirderType::IGirder ||
       familyType == GirderType::TGirder) && r.chance(0.4));
  if (arch)
    p.archRise = std::min(maxSpan * r.uniform(0.18, 0.3), p.clearance - 3.0);
  if (truss)
    p.trussHeight = std::clamp(maxSpan / 7.0 + r.uniform(-0.5, 0.5), 5.0, 9.0);

  // Parapets and what stands on the deck.
  p.parapetType = drawParapet(seed, familyType);
  p.parapetHeight = p.parapetType == ParapetType::NoiseWall ? r.uniform(2.0, 4.0)
                    : p.parapetType == ParapetType::MeshFence ? r.uniform(1.2, 2.0)
                                                               : r.uniform(0.8, 1.2);
  p.parapetBaseWidth = p.parapetType == ParapetType::ConcreteBarrier ? r.uniform(0.4, 0.55) : 0.3;
  const bool sidewalk = p.parapetType == ParapetType::PedestrianRailing || (!truss && r.chance(0.2));
  p.sidewalkWidth = sidewalk ? std::min(r.uniform(1.5, 3.0), 0.2 * p.width) : 0.0;
  p.medianBarrier = !truss && p.width >= 16 && r.chance(0.5);
  p.signGantry = !truss && p.width >= 9 && r.chance(0.2);
  p.utilityPipes = !truss && familyType != GirderType::Slab && r.chance(0.3);
  if (p.parapetType == ParapetType::MeshFence || p.parapetType == ParapetType::NoiseWall || truss)
    p.lampSpacing = 0; // no lamps stand on a fence, nor inside a truss

  // Substructure.
  p.columnsPerPier = p.pierType == PierType::MultiColumn ? std::clamp(static_cast<int>(p.width / 6.0) + 1, 2, 6)
                     : p.pierType == PierType::PileBent  ? std::clamp(static_cast<int>(p.width / 1.8), 3, 14)
                                                         : 1;
  if (p.pierType == PierType::PileBent && p.clearance > 12)
    p.pierType = PierType::MultiColumn, p.columnsPerPier = std::clamp(static_cast<int>(p.width / 6.0) + 1, 2, 6);
  // Tall piers are thicker.
  const double tall = std::max(0.0, p.clearance - 10.0) / 30.0;
  p.columnDiameter = p.pierType == PierType::SingleColumn ? r.uniform(1.6, 2.6) + tall
                     : p.pierType == PierType::PileBent   ? r.uniform(0.4, 0.6)
                                                          : r.uniform(0.9, 1.4) + 0.6 * tall;
  // Spill-through only where the end spans have room for the embankment's 1:1.5 slope.
  const double endSpan = std::min(p.spanLengths.front(), p.spanLengths.back());
  p.abutmentType = r.chance(0.4) && !arch && 1.5 * p.clearance + 4.0 < endSpan ? AbutmentType::SpillThrough
                                                                            : AbutmentType::Cantilever;
  p.crossingSpan = p.spans / 2;
  const double crossingSpanLength = p.spanLengths[static_cast<std::size_t>(p.crossingSpan)];
  p.crossingWidth = std::max(3.0, std::min(r.uniform(5.0, 12.0), crossingSpanLength - 4.0));

  // Alignment: girders and slabs may be skewed or curved (a simply supported span on a curve
  // is a chord of it, as real ones are built).
  const double alignment = r.uniform();
  const double sign = r.chance(0.5) ? 1.0 : -1.0;
  // A skew shifts a support's ends along the bridge by width · tan θ; keep that under half the
  // shortest span, so that the supports stay apart.
  const double minSpan = *std::min_element(p.spanLengths.begin(), p.spanLengths.end());
  const double maxSkew = std::atan(0.5 * minSpan / p.width) * 180.0 / 3.14159265358979323846;
  if (!arch && !truss && alignment < 0.25)
    p.skewDegrees = sign * std::min(r.uniform(10.0, 40.0), maxSkew);
  else if (!arch && !truss && alignment < 0.45)
    p.curveRadius = sign * r.uniform(std::max(150.0, 1.2 * p.length), 600.0);

  // Surroundings beyond the paper's.
  p.overhangingTrees = r.chance(0.3) ? r.integer(3, 10) : 0;
  p.bushesUnder = r.chance(0.5) ? r.integer(3, 20) : 0;
  p.buildingsNearAbutments = r.chance(0.3) ? r.integer(1, 2) : 0;
  p.powerLine = r.chance(0.25);
  p.riprap = r.chance(p.crossing == Crossing::River || p.crossing == Crossing::Valley ? 0.7 : 0.2);
  return p;
}

BridgeParameters BridgeParameters::draw(std::uint64_t seed, bool varied, const std::string& family)
{
  if (!family.empty())
  {
    GirderType type;
    if (!parseGirderType(family, type))
      throw Error("unknown bridge family '" + family + "' (known: " + girderTypeNames() + ")");
    return randomVaried(seed, type);
  }
  return varied ? randomVaried(seed) : random(seed);
}

const char* BridgeParameters::alignmentName() const noexcept
{
  return curveRadius != 0 ? "curved" : skewDegrees != 0 ? "skewed" : "straight";
}

std::string BridgeParameters::toJson() const
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  auto b = [](bool v) { return v ? "true" : "false"; };
  s << "{\"family\": \"" << girderTypeName(girderType) << "\", \"spans\": [";
  for (std::size_t i = 0; i < spanLengths.size(); ++i)
    s << (i ? ", " : "") << spanLengths[i];
  s << "], \"length\": " << length << ", \"width\": " << width << ", \"clearance\": " << clearance
    << ", \"girders\": " << girderCount << ", \"girder_depth\": " << girderDepth
    << ", \"deck_thickness\": " << deckThickness << ", \"continuous\": " << b(continuous)
    << ", \"voided\": " << b(voidedSlab) << ", \"arch_rise\": " << archRise
    << ", \"truss_height\": " << trussHeight << ", \"alignment\": \"" << alignmentName()
    << "\", \"skew_deg\": " << skewDegrees << ", \"curve_radius\": " << curveRadius
    << ", \"parapet\": \"" << parapetTypeName(parapetType) << "\", \"parapet_height\": " << parapetHeight
    << ", \"sidewalk_width\": " << sidewalkWidth << ", \"median_barrier\": " << b(medianBarrier)
    << ", \"sign_gantry\": " << b(signGantry) << ", \"utility_pipes\": " << b(utilityPipes)
    << ", \"piers\": \"" << pierTypeName(pierType) << "\", \"columns_per_pier\": " << columnsPerPier
    << ", \"abutments\": \"" << abutmentTypeName(abutmentType) << "\", \"crossing\": \""
    << crossingName(crossing) << "\", \"crossing_width\": " << crossingWidth << ", \"trees\": " << trees
    << ", \"overhanging_trees\": " << overhangingTrees << ", \"shrubs_under\": " << bushesUnder
    << ", \"buildings\": " << buildings << ", \"buildings_near_abutments\": " << buildingsNearAbutments
    << ", \"vehicles\": " << vehicles << ", \"power_line\": " << b(powerLine) << ", \"riprap\": " << b(riprap)
    << ", \"lamp_spacing\": " << lampSpacing << "}";
  return s.str();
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
    << " m; ";
  if (girderType == GirderType::Slab)
    s << girderTypeName(girderType) << " " << deckThickness << " m thick";
  else if (girderType == GirderType::ThroughTruss)
    s << girderTypeName(girderType) << ", floor beams " << girderDepth << " m deep";
  else if (girderType == GirderType::DeckArch)
    s << girderTypeName(girderType) << " under " << girderCount << " deck girders " << girderDepth << " m deep";
  else
    s << girderCount << " x " << girderTypeName(girderType) << " depth " << girderDepth;
  s
    << "; " << parapetTypeName(parapetType) << " " << parapetHeight << " m; piers: "
    << pierTypeName(pierType);
  if (pierType == PierType::MultiColumn)
    s << " (" << columnsPerPier << " columns)";
  if (continuous)
    s << "; continuous";
  if (voidedSlab)
    s << "; voided";
  if (archRise > 0)
    s << "; arch rise " << archRise;
  if (trussHeight > 0)
    s << "; truss height " << trussHeight;
  if (skewDegrees != 0)
    s << "; skew " << skewDegrees << " deg";
  if (curveRadius != 0)
    s << "; curve radius " << curveRadius;
  if (abutmentType != AbutmentType::Cantilever)
    s << "; " << abutmentTypeName(abutmentType) << " abutments";
  if (sidewalkWidth > 0)
    s << "; sidewalks " << sidewalkWidth << " m";
  if (medianBarrier)
    s << "; median barrier";
  if (signGantry)
    s << "; sign gantry";
  if (utilityPipes)
    s << "; utility pipes";
  s << "; crossing " << crossingName(crossing) << " " << crossingWidth << " m; "
    << trees << " trees, " << buildings << " buildings, " << vehicles << " vehicles, ";
  if (overhangingTrees)
    s << overhangingTrees << " overhanging trees, ";
  if (bushesUnder)
    s << bushesUnder << " shrubs under, ";
  if (buildingsNearAbutments)
    s << buildingsNearAbutments << " buildings by the abutments, ";
  if (powerLine)
    s << "a power line, ";
  if (riprap)
    s << "riprap, ";
  if (lampSpacing > 0)
    s << "lamps every " << lampSpacing << " m" << (lampsBothSides ? " both sides" : " one side");
  else
    s << "no streetlamps";
  return s.str();
}

} // namespace trestle::sim
