#pragma once
// The choices that define one generated prestressed-concrete girder bridge and its surroundings,
// drawn from a seed within the ranges of the paper's Table 1 (38–74 m long, 11–36 m wide, 4–5 m
// clearance). Every length is in metres; the bridge runs along x, centred on x = 0, with z up and
// the ground under the bridge at z = 0.

#include <cstdint>
#include <string>
#include <vector>

namespace trestle::sim
{

enum class GirderType
{
  IGirder,
  TGirder,
  BoxGirder,
  Slab,            ///< solid or voided concrete slab, no girders
  SteelPlateGirder ///< welded steel I girders with cross-frames between them
};
enum class ParapetType
{
  ConcreteBarrier,
  SteelRailing,
  SolidWall,  ///< vertical concrete parapet wall
  MeshFence,  ///< posts and a wire mesh, mostly see-through
  NoiseWall   ///< tall panels on posts
};
enum class PierType
{
  SingleColumn,
  MultiColumn,
  WallPier,
  Hammerhead,
  PileBent ///< a row of slender piles under a cap beam
};
enum class Crossing
{
  Road,
  River
};

const char* girderTypeName(GirderType t) noexcept;
/// The family of a `--family` name (i-girder, t-girder, box-girder, slab, steel-plate-girder);
/// false when there is none of that name.
bool parseGirderType(const std::string& name, GirderType& type) noexcept;
/// "i-girder, t-girder, ..." for messages.
std::string girderTypeNames();
const char* parapetTypeName(ParapetType t) noexcept;
const char* pierTypeName(PierType t) noexcept;
const char* crossingName(Crossing c) noexcept;

struct BridgeParameters
{
  std::uint64_t seed = 0;
  int spans = 2;
  std::vector<double> spanLengths; ///< sum = length
  double length = 50;
  double width = 15;
  double clearance = 4.5; ///< ground (z = 0) to girder bottom
  GirderType girderType = GirderType::IGirder;
  int girderCount = 5; ///< 1 or 2 boxes for a box girder
  double girderDepth = 1.8;
  double deckThickness = 0.25;
  double crossFall = 0.02; ///< slope from the crown to each edge
  ParapetType parapetType = ParapetType::ConcreteBarrier;
  double parapetHeight = 1.0;
  double parapetBaseWidth = 0.45;
  PierType pierType = PierType::MultiColumn;
  int columnsPerPier = 2;
  double columnDiameter = 1.2;
  double capHeight = 1.4;
  double capWidth = 1.8; ///< along the bridge
  double abutmentThickness = 1.5;
  double wingWallLength = 6;
  Crossing crossing = Crossing::Road;
  double crossingWidth = 8;
  int crossingSpan = 0; ///< which span the road or river passes under
  double barrierExtension = 15; ///< parapet continuing past each bridge end (background)
  double lampSpacing = 20; ///< streetlamps on the parapets; 0 = none
  bool lampsBothSides = true;
  int trees = 20;
  int buildings = 3;
  int vehicles = 6;

  double girderTopZ() const noexcept { return clearance + girderDepth; }
  double deckTopZ() const noexcept { return girderTopZ() + deckThickness; }
  /// Deck ends (x) including the part that rests in the abutment backwall.
  double deckEndX() const noexcept { return 0.5 * length + 0.9; }
  /// x of the boundaries between spans (pier centre lines), from -x to +x.
  std::vector<double> pierPositions() const;

  /// Draws every parameter from `seed`; the same seed gives the same bridge everywhere. These are
  /// the paper's PSC bridges (Table 1).
  static BridgeParameters random(std::uint64_t seed);
  /// The same draw widened to the bridges users bring: slab and steel plate girder
  /// superstructures besides the PSC ones, solid walls, mesh fences and noise walls besides the
  /// barriers and railings, pile bents besides the piers; 4-35 m wide, spans of 8-60 m, 2-15 m
  /// clearance.
  static BridgeParameters randomVaried(std::uint64_t seed);
  /// The varied draw with the superstructure family pinned (its spans and depth drawn to suit).
  static BridgeParameters randomVaried(std::uint64_t seed, GirderType family);
  /// One line per choice, for manifests and logs.
  std::string describe() const;
};

} // namespace trestle::sim
