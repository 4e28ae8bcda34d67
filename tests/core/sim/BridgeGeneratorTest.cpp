#include "core/sim/BridgeGenerator.h"
#include "core/sim/BridgeLayout.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>

using namespace trestle;
using namespace trestle::sim;

TEST(BridgeGenerator, ParametersStayInTheRangesOfTable1)
{
  int kinds[3] = {}, piers[4] = {}, parapets[2] = {};
  for (std::uint64_t seed = 0; seed < 200; ++seed)
  {
    const BridgeParameters p = BridgeParameters::random(seed);
    EXPECT_GE(p.length, 38.0);
    EXPECT_LE(p.length, 74.0);
    EXPECT_GE(p.width, 11.0);
    EXPECT_LE(p.width, 36.0);
    EXPECT_GE(p.clearance, 4.0);
    EXPECT_LE(p.clearance, 5.0);
    EXPECT_GE(p.spans, 1);
    EXPECT_LE(p.spans, 4);
    if (p.girderType != GirderType::BoxGirder)
    {
      EXPECT_GE(p.girderCount, 3);
      EXPECT_LE(p.girderCount, 8);
    }
    double sum = 0;
    for (double s : p.spanLengths)
      sum += s;
    EXPECT_NEAR(sum, p.length, 1e-9);
    ++kinds[int(p.girderType)];
    ++piers[int(p.pierType)];
    ++parapets[int(p.parapetType)];
  }
  for (int k : kinds)
    EXPECT_GT(k, 10);
  for (int k : piers)
    EXPECT_GT(k, 10);
  for (int k : parapets)
    EXPECT_GT(k, 10);
}

TEST(BridgeGenerator, SameSeedGivesTheSameMeshAndAnotherSeedAnother)
{
  const BridgeScene a = generateBridgeScene(42), b = generateBridgeScene(42), c = generateBridgeScene(43);
  ASSERT_EQ(a.mesh.positions().size(), b.mesh.positions().size());
  EXPECT_EQ(std::memcmp(a.mesh.positions().data(), b.mesh.positions().data(), a.mesh.positions().size() * 4), 0);
  EXPECT_EQ(a.mesh.triangles(), b.mesh.triangles());
  EXPECT_EQ(a.mesh.faceClass(), b.mesh.faceClass());
  EXPECT_NE(a.mesh.positions().size(), c.mesh.positions().size());
}

TEST(BridgeGenerator, SceneHasEveryClassAndThePapersTwoErrorSources)
{
  for (std::uint64_t seed = 1; seed <= 10; ++seed)
  {
    const BridgeScene s = generateBridgeScene(seed);
    const BridgeParameters& p = s.parameters;
    double area[4] = {};
    std::size_t lampFaces = 0, barrierPastEnds = 0;
    const double zDeck = p.deckTopZ();
    for (std::size_t f = 0; f < s.mesh.faceCount(); ++f)
    {
      const std::uint8_t cls = s.mesh.faceClass()[f];
      ASSERT_LT(cls, 4);
      area[cls] += s.mesh.faceArea(f);
      if (cls != kBackground)
        continue;
      float lo[3] = { 1e9f, 1e9f, 1e9f }, hi[3] = { -1e9f, -1e9f, -1e9f };
      for (int k = 0; k < 3; ++k)
      {
        const auto v = s.mesh.vertex(s.mesh.triangles()[3 * f + k]);
        for (int a = 0; a < 3; ++a)
        {
          lo[a] = std::min(lo[a], v[a]);
          hi[a] = std::max(hi[a], v[a]);
        }
      }
      // Streetlamps stand on the parapet tops, within the bridge.
      if (std::fabs(lo[0]) < p.deckEndX() && lo[2] >= zDeck + p.parapetHeight - 1e-3 &&
        std::fabs(std::fabs(lo[1]) - 0.5 * p.width) < 0.5)
        ++lampFaces;
      // Barriers continue past the bridge ends, along the deck edges.
      if (std::fabs(lo[0]) > p.deckEndX() && std::fabs(hi[0]) < p.deckEndX() + p.barrierExtension + 0.1 &&
        std::fabs(lo[1]) > 0.5 * p.width - 0.6 && std::fabs(hi[1]) <= 0.5 * p.width + 1e-3 &&
        hi[2] > zDeck + 0.3 && hi[2] < zDeck + p.parapetHeight + 0.1)
        ++barrierPastEnds;
    }
    for (int c = 0; c < 4; ++c)
      EXPECT_GT(area[c], 10.0) << "seed " << seed << " class " << c;
    EXPECT_GT(area[0], area[2]) << "background dominates";
    if (p.lampSpacing > 0)
    {
      EXPECT_GT(lampFaces, 0u) << "seed " << seed;
    }
    EXPECT_GT(barrierPastEnds, 0u) << "seed " << seed;
    const auto inspect = s.mesh.inspect();
    EXPECT_EQ(inspect.degenerateFaces, 0u) << "seed " << seed;
    EXPECT_EQ(inspect.outOfRangeFaces, 0u);
  }
}

TEST(BridgeGenerator, AbutmentsArePartlyBuried)
{
  const BridgeScene s = generateBridgeScene(6);
  const BridgeParameters& p = s.parameters;
  const double ground = sceneGroundHeight(p, 0.5 * p.length + 0.1, 0);
  EXPECT_GT(ground, 0.3 * p.clearance);
  EXPECT_LT(ground, p.clearance);
  // Behind the abutment the embankment carries the road at deck level.
  EXPECT_NEAR(sceneGroundHeight(p, 0.5 * p.length + 10, 0), p.deckTopZ(), 0.1);
}

TEST(BridgeGenerator, VariedDrawsCoverEveryFamilyParapetAndPierIn40Bridges)
{
  std::map<std::string, int> girders, parapets, piers;
  for (std::uint64_t seed = 1; seed <= 40; ++seed)
  {
    const BridgeParameters p = BridgeParameters::randomVaried(seed);
    ++girders[girderTypeName(p.girderType)];
    ++parapets[parapetTypeName(p.parapetType)];
    ++piers[pierTypeName(p.pierType)];
    EXPECT_GE(p.width, 4.0);
    EXPECT_LE(p.width, 35.0);
    EXPECT_GE(p.clearance, 2.0);
    EXPECT_LE(p.clearance, 40.0);
    for (const double s : p.spanLengths)
    {
      EXPECT_GE(s, 8.0);
      EXPECT_LE(s, 60.0);
    }
    // Every varied bridge is a scene the planner can read: all four classes, its piers found.
    const BridgeScene scene = generateBridgeScene(p);
    const BridgeLayout layout = estimateBridgeLayout(scene.mesh);
    EXPECT_EQ(layout.substructure.size(), std::size_t(p.spans + 1)) << p.describe();
    EXPECT_EQ(BridgeParameters::randomVaried(seed).describe(), p.describe()) << "same seed, same bridge";
  }
  EXPECT_EQ(girders.size(), 7u);
  EXPECT_EQ(parapets.size(), 6u);
  EXPECT_EQ(piers.size(), 5u);
  for (const auto* counts : { &girders, &parapets, &piers })
    for (const auto& [name, n] : *counts)
      EXPECT_GE(n, 3) << name;
  // A pinned family keeps the rest of the draw.
  GirderType slab;
  ASSERT_TRUE(parseGirderType("slab", slab));
  EXPECT_EQ(BridgeParameters::randomVaried(3, slab).girderType, GirderType::Slab);
  EXPECT_EQ(BridgeParameters::randomVaried(3, slab).parapetType, BridgeParameters::randomVaried(3).parapetType);
  EXPECT_FALSE(parseGirderType("truss", slab));
  // The paper's draw is untouched by the varied one.
  EXPECT_EQ(BridgeParameters::random(7).describe(), generateBridgeScene(7).parameters.describe());
}
