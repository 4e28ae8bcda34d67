#pragma once
// Builds the labelled mesh of a generated bridge scene: the bridge (classes 1–3) and its
// background (class 0): terrain with a road or river under the bridge, embankments, trees,
// buildings, vehicles, streetlamps standing on the parapets and barriers that continue past the
// bridge ends — the two error sources of the paper's Fig. 11.

#include "core/mesh/LabelledMesh.h"
#include "core/sim/BridgeParameters.h"
#include "core/sim/MeshBuilder.h"

namespace trestle::sim
{

/// Class ids of the bridge-4class schema, as the generator writes them.
enum SceneClass : std::uint8_t
{
  kBackground = 0,
  kSubstructure = 1,
  kSuperstructure = 2,
  kParapet = 3
};

struct BridgeScene
{
  BridgeParameters parameters;
  LabelledMesh mesh;
};

/// The scene for `parameters` (deterministic: equal parameters give an identical mesh).
BridgeScene generateBridgeScene(const BridgeParameters& parameters);
/// generateBridgeScene(BridgeParameters::random(seed)).
BridgeScene generateBridgeScene(std::uint64_t seed);

/// Ground height of a generated scene at (x, y), for placing objects and for tests.
double sceneGroundHeight(const BridgeParameters& p, double x, double y);

// The two halves of the generator (BridgeStructure.cpp, SceneBackground.cpp).
void addBridgeStructure(const BridgeParameters& p, LabelledMesh& mesh);
void addSceneBackground(const BridgeParameters& p, LabelledMesh& mesh);
/// A parapet (barrier or railing) along x on side -1 or +1 of the deck, base at z0, in the
/// builder's current class (the bridge's parapet, or a background barrier past the ends).
void addBarrier(MeshBuilder& builder, const BridgeParameters& p, double side, double x0, double x1,
  double z0);
/// x of the centre of the road or river under the bridge.
double crossingCentreX(const BridgeParameters& p);
/// Height at which the ground meets the front of each abutment.
double abutmentFrontGround(const BridgeParameters& p);

/// A deck arch's ribs: centre lines z(x) = springZ + rise · (1 - ((x - centreX) / halfSpan)²).
struct ArchGeometry
{
  double centreX = 0, halfSpan = 0, springZ = 0, rise = 0;
  double ribHalfWidth = 0.5, ribHalfDepth = 0.6;
  double ribZ(double x) const noexcept
  {
    const double u = (x - centreX) / halfSpan;
    return springZ + rise * (1.0 - u * u);
  }
};
/// Allocation-free: the ground height of a valley scene evaluates it at every terrain vertex.
ArchGeometry archGeometry(const BridgeParameters& p);
/// Where the arch's ribs run across the bridge (two, or three on a deck 14 m wide or more).
std::vector<double> archRibY(const BridgeParameters& p);

// The superstructure families beyond girders and slabs (BridgeFamilies.cpp), and what stands
// on a deck besides its parapets (DeckFurniture.cpp), and the background beyond the paper's
// (SceneExtras.cpp).
void addDeckArch(MeshBuilder& builder, const BridgeParameters& p);
/// The two trusses, their bracing and the floor beams; `ends` are the span ends along x.
void addThroughTruss(MeshBuilder& builder, const BridgeParameters& p, const std::vector<double>& ends);
/// Half the distance between the two trusses' centre lines.
double trussHalfSpacing(const BridgeParameters& p) noexcept;
void addDeckFurniture(MeshBuilder& builder, const BridgeParameters& p);
void addSceneExtras(MeshBuilder& builder, const BridgeParameters& p);

} // namespace trestle::sim
