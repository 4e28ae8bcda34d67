// The varied generator's families, furniture, alignments and surroundings: each builds the
// geometry it names, in the class the labelling rule gives it.

#include "core/sim/BridgeAlignment.h"
#include "core/sim/BridgeGenerator.h"
#include "core/sim/BridgeLayout.h"
#include "core/sim/MovingVehicle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

using namespace trestle;
using namespace trestle::sim;

namespace
{
/// The first varied draw from seed 1 on that satisfies `want` (the draws are deterministic).
BridgeParameters findVaried(const std::function<bool(const BridgeParameters&)>& want)
{
  for (std::uint64_t seed = 1; seed < 5000; ++seed)
  {
    const BridgeParameters p = BridgeParameters::randomVaried(seed);
    if (want(p))
      return p;
  }
  ADD_FAILURE() << "no varied draw in 5000 seeds has the property";
  return BridgeParameters::randomVaried(1);
}

struct Extent
{
  double lo[3] = { 1e300, 1e300, 1e300 }, hi[3] = { -1e300, -1e300, -1e300 };
  std::size_t faces = 0;
};

/// Extent of the faces of `cls` (any class when negative) whose centroid passes `where`.
Extent extentOf(const LabelledMesh& m, int cls, const std::function<bool(double, double, double)>& where = {})
{
  Extent e;
  for (std::size_t f = 0; f < m.faceCount(); ++f)
  {
    if (cls >= 0 && m.faceClass()[f] != cls)
      continue;
    double c[3] = {};
    for (int k = 0; k < 3; ++k)
    {
      const auto v = m.vertex(m.triangles()[3 * f + k]);
      for (int a = 0; a < 3; ++a)
        c[a] += v[a] / 3.0;
    }
    if (where && !where(c[0], c[1], c[2]))
      continue;
    ++e.faces;
    for (int a = 0; a < 3; ++a)
    {
      e.lo[a] = std::min(e.lo[a], c[a]);
      e.hi[a] = std::max(e.hi[a], c[a]);
    }
  }
  return e;
}
} // namespace

TEST(BridgeFamilies, DeckArchRibsRiseFromSpringingsBelowTheDeck)
{
  const BridgeParameters p = findVaried([](const BridgeParameters& q) { return q.girderType == GirderType::DeckArch; });
  ASSERT_GT(p.archRise, 3.0);
  const BridgeScene s = generateBridgeScene(p);
  const ArchGeometry a = archGeometry(p);
  // Superstructure well under the deck girders: the ribs, down to their springings.
  const Extent low = extentOf(s.mesh, kSuperstructure, [&](double, double, double z) { return z < p.clearance - 1.0; });
  EXPECT_GT(low.faces, 100u);
  EXPECT_NEAR(low.lo[2], a.springZ, a.ribHalfDepth + 0.5);
  EXPECT_NEAR(low.hi[0] - low.lo[0], 2 * a.halfSpan, 2.0);
  // The springing blocks are substructure, at the rib ends.
  const Extent blocks = extentOf(s.mesh, kSubstructure, [&](double x, double, double z) {
    return std::fabs(z - a.springZ) < 1.5 && std::fabs(std::fabs(x - a.centreX) - a.halfSpan) < 2.5;
  });
  EXPECT_GT(blocks.faces, 0u);
  EXPECT_EQ(crossingName(p.crossing), std::string("valley"));
}

TEST(BridgeFamilies, ThroughTrussRisesAboveTheParapetsBesideTheDeck)
{
  const BridgeParameters p = findVaried([](const BridgeParameters& q) { return q.girderType == GirderType::ThroughTruss; });
  const BridgeScene s = generateBridgeScene(p);
  const double parapetTop = p.parapetBaseZ() + p.parapetHeight;
  const Extent high = extentOf(s.mesh, kSuperstructure, [&](double, double, double z) { return z > parapetTop + 1.0; });
  EXPECT_GT(high.faces, 200u);
  EXPECT_NEAR(high.hi[2], p.girderTopZ() + 0.1 + p.trussHeight, 0.6);
  // Both trusses stand just outside the deck edges; bracing spans between them overhead.
  EXPECT_GT(high.hi[1], 0.5 * p.width);
  EXPECT_LT(high.lo[1], -0.5 * p.width);
  // The parapets stay inside the trusses.
  const Extent parapet = extentOf(s.mesh, kParapet);
  EXPECT_LE(parapet.hi[1], 0.5 * p.width + 1e-3);
  EXPECT_LT(parapet.hi[2], p.girderTopZ() + 0.1 + p.trussHeight);
}

TEST(BridgeFamilies, ContinuousGirdersRunThroughThePiers)
{
  const auto girderGapAtPier = [](const BridgeParameters& p) {
    const BridgeScene s = generateBridgeScene(p);
    const double xp = p.pierPositions().front();
    // Girder faces whose centroid lies within 3 cm of the pier centre line: only a continuous
    // girder has side faces spanning it... so look for faces that straddle it instead.
    std::size_t straddling = 0;
    for (std::size_t f = 0; f < s.mesh.faceCount(); ++f)
    {
      if (s.mesh.faceClass()[f] != kSuperstructure)
        continue;
      double lo = 1e300, hi = -1e300, zlo = 1e300;
      for (int k = 0; k < 3; ++k)
      {
        const auto v = s.mesh.vertex(s.mesh.triangles()[3 * f + k]);
        lo = std::min(lo, double(v[0])), hi = std::max(hi, double(v[0])), zlo = std::min(zlo, double(v[2]));
      }
      if (lo < xp - 0.1 && hi > xp + 0.1 && zlo < p.girderTopZ() - 0.2)
        ++straddling;
    }
    return straddling;
  };
  const BridgeParameters continuous = findVaried([](const BridgeParameters& q) {
    return q.continuous && q.girderType == GirderType::SteelPlateGirder && q.spans > 1 && !q.deformed();
  });
  const BridgeParameters simple = findVaried([](const BridgeParameters& q) {
    return !q.continuous && q.girderType == GirderType::SteelPlateGirder && q.spans > 1 && !q.deformed();
  });
  EXPECT_GT(girderGapAtPier(continuous), 0u);
  EXPECT_EQ(girderGapAtPier(simple), 0u);
}

TEST(BridgeFamilies, SidewalksMedianBarriersAndFurnitureFollowTheLabellingRule)
{
  const BridgeParameters p = findVaried([](const BridgeParameters& q) {
    return q.sidewalkWidth > 0 && q.medianBarrier && !q.deformed() && q.girderType != GirderType::Slab;
  });
  const BridgeScene s = generateBridgeScene(p);
  const double halfW = 0.5 * p.width, zDt = p.deckTopZ();
  // The sidewalk is deck: superstructure above the deck top at the edges.
  const Extent walk = extentOf(s.mesh, kSuperstructure, [&](double, double y, double z) {
    return std::fabs(y) > halfW - p.sidewalkWidth + 0.05 && z > zDt + 0.1;
  });
  EXPECT_GT(walk.faces, 0u);
  // The median barrier is parapet on the deck, background past the ends.
  const double deckEnd = p.deckEndX();
  const Extent median = extentOf(s.mesh, kParapet, [&](double, double y, double) { return std::fabs(y) < 0.35; });
  EXPECT_GT(median.faces, 0u);
  EXPECT_LE(median.hi[0], deckEnd + 1e-3);
  const Extent medianPast = extentOf(s.mesh, kBackground, [&](double x, double y, double z) {
    return std::fabs(y) < 0.35 && std::fabs(x) > deckEnd + 1 && z > zDt - 0.5;
  });
  EXPECT_GT(medianPast.faces, 0u);
  // The parapets stand on the sidewalks.
  const Extent parapet = extentOf(s.mesh, kParapet, [&](double, double y, double) { return std::fabs(y) > 1; });
  EXPECT_NEAR(parapet.lo[2], p.parapetBaseZ(), 0.3);

  const BridgeParameters g = findVaried([](const BridgeParameters& q) { return q.signGantry && q.utilityPipes && !q.deformed(); });
  const BridgeScene gs = generateBridgeScene(g);
  // Gantry over the carriageway and pipes under the deck: background.
  const Extent gantry = extentOf(gs.mesh, kBackground, [&](double x, double y, double z) {
    return std::fabs(x) < 0.5 * g.length && std::fabs(y) < 0.3 * g.width && z > g.deckTopZ() + 5.0;
  });
  EXPECT_GT(gantry.faces, 0u);
  const Extent pipes = extentOf(gs.mesh, kBackground, [&](double x, double y, double z) {
    return std::fabs(x) < 0.4 * g.length && std::fabs(y) < 0.5 * g.width && z < g.girderTopZ() - 0.1 && z > g.girderTopZ() - 1.0;
  });
  EXPECT_GT(pipes.faces, 0u);
}

TEST(BridgeFamilies, SkewShearsTheSupportsAndACurveBendsTheDeck)
{
  BridgeParameters p = BridgeParameters::randomVaried(11, GirderType::IGirder);
  p.curveRadius = 0;
  p.skewDegrees = 30;
  const double t = std::tan(30 * 3.14159265358979323846 / 180);
  const Vec3 q = alignPoint(p, 2, 4, 5);
  EXPECT_NEAR(q.x, 2 + 4 * t, 1e-12);
  EXPECT_NEAR(q.y, 4, 1e-12);
  EXPECT_NEAR(q.z, 5, 1e-12);
  const BridgeScene skewed = generateBridgeScene(p);
  // Each abutment's top now runs across the bridge at 30 degrees: its x extent grows by
  // width · tan 30.
  const Extent abut = extentOf(skewed.mesh, kSubstructure, [&](double x, double, double z) {
    return x > 0.3 * p.length && z > p.clearance - 0.5;
  });
  EXPECT_GT(abut.hi[0] - abut.lo[0], 0.9 * p.width * t);
  for (const auto& [key, value] : skewed.mesh.comments)
    EXPECT_NE(key, kMovingVehiclesComment) << "vehicles cannot drive along a deformed road";

  p.skewDegrees = 0;
  p.curveRadius = 200;
  const BridgeScene curved = generateBridgeScene(p);
  // Every deck vertex lies at R ± half the width from the centre of curvature (0, R).
  double rlo = 1e300, rhi = -1e300;
  const Extent deck = extentOf(curved.mesh, kSuperstructure);
  ASSERT_GT(deck.faces, 0u);
  for (std::size_t f = 0; f < curved.mesh.faceCount(); ++f)
    if (curved.mesh.faceClass()[f] == kSuperstructure)
      for (int k = 0; k < 3; ++k)
      {
        const auto v = curved.mesh.vertex(curved.mesh.triangles()[3 * f + k]);
        const double r = std::hypot(double(v[0]), double(v[1]) - 200.0);
        rlo = std::min(rlo, r), rhi = std::max(rhi, r);
      }
  EXPECT_GT(rlo, 200 - 0.5 * p.width - 0.1);
  EXPECT_LT(rhi, 200 + 0.5 * p.width + 0.1);
  // ...and the deck's ends have turned: the middle of the centre line is off the ends' chord.
  EXPECT_GT(deck.hi[1] - deck.lo[1], p.width + 0.5 * p.length * p.length / (8 * 200.0));
  // The planner still finds the bridge and every support.
  EXPECT_EQ(estimateBridgeLayout(curved.mesh).substructure.size(), std::size_t(p.spans + 1));
  EXPECT_EQ(estimateBridgeLayout(skewed.mesh).substructure.size(), std::size_t(p.spans + 1));
}

TEST(BridgeFamilies, CrossingsAbutmentsAndSurroundings)
{
  // A railway: rails under the bridge, along y, in steel.
  const BridgeParameters rail = findVaried([](const BridgeParameters& q) { return q.crossing == Crossing::Railway && !q.deformed(); });
  const BridgeScene rs = generateBridgeScene(rail);
  const double xc = crossingCentreX(rail);
  const Extent rails = extentOf(rs.mesh, kBackground, [&](double x, double y, double z) {
    return std::fabs(x - xc) < 0.5 * rail.crossingWidth && std::fabs(y) < 0.5 * rail.width && z > 0.45 && z < 0.7;
  });
  EXPECT_GT(rails.faces, 0u);

  // A valley: the ground falls from the abutments to a stream, clearance up to 40 m.
  const BridgeParameters valley = findVaried([](const BridgeParameters& q) {
    return q.crossing == Crossing::Valley && q.clearance > 25 && q.girderType != GirderType::DeckArch;
  });
  EXPECT_LT(sceneGroundHeight(valley, crossingCentreX(valley), 0), 0.0);
  EXPECT_GT(sceneGroundHeight(valley, 0.5 * valley.length - 0.5, 0), 0.4 * valley.clearance);

  // Spill-through abutments: the embankment reaches just under the cap beam.
  const BridgeParameters spill = findVaried([](const BridgeParameters& q) { return q.abutmentType == AbutmentType::SpillThrough; });
  EXPECT_NEAR(sceneGroundHeight(spill, 0.5 * spill.length + 0.1, 0), spill.clearance - 1.6, 0.3);

  // Overhanging trees: foliage over the deck, above its top.
  const BridgeParameters trees = findVaried([](const BridgeParameters& q) { return q.overhangingTrees > 0 && !q.deformed(); });
  const BridgeScene ts = generateBridgeScene(trees);
  const Extent over = extentOf(ts.mesh, kBackground, [&](double x, double y, double z) {
    return std::fabs(x) < 0.5 * trees.length && std::fabs(y) < 0.5 * trees.width - 0.5 && z > trees.deckTopZ() + 1.5;
  });
  EXPECT_GT(over.faces, 0u);

  // A power line: wires crossing over the deck.
  const BridgeParameters power = findVaried([](const BridgeParameters& q) { return q.powerLine && !q.deformed() && !q.signGantry; });
  const BridgeScene ps = generateBridgeScene(power);
  const Extent wires = extentOf(ps.mesh, kBackground, [&](double x, double y, double z) {
    return std::fabs(x) < 0.5 * power.length && std::fabs(y) < 0.5 * power.width && z > power.deckTopZ() + 4.0;
  });
  EXPECT_GT(wires.faces, 0u);
}

TEST(BridgeFamilies, PaperDrawHasNoneOfTheVariedWorld)
{
  for (std::uint64_t seed = 0; seed < 50; ++seed)
  {
    const BridgeParameters p = BridgeParameters::random(seed);
    EXPECT_FALSE(p.deformed());
    EXPECT_EQ(p.sidewalkWidth, 0.0);
    EXPECT_FALSE(p.medianBarrier || p.signGantry || p.utilityPipes || p.powerLine || p.riprap);
    EXPECT_EQ(p.overhangingTrees + p.bushesUnder + p.buildingsNearAbutments, 0);
    EXPECT_EQ(p.abutmentType, AbutmentType::Cantilever);
  }
}
