#pragma once
// The choices that define one generated bridge and its surroundings, drawn from a seed: the
// paper's prestressed-concrete girder bridges (Table 1: 38–74 m long, 11–36 m wide, 4–5 m
// clearance), or the varied world of the bridges users bring. Every length is in metres; the
// bridge is built along x, centred on x = 0, with z up and the ground under the bridge at z = 0,
// then skewed or bent as its alignment says (BridgeAlignment.h).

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
  Slab,             ///< solid or voided concrete slab, no girders
  SteelPlateGirder, ///< welded steel I girders with cross-frames between them
  DeckArch,         ///< two arch ribs under the deck carrying it on spandrel columns
  ThroughTruss      ///< the deck between two trusses that rise above it, braced overhead
};
enum class ParapetType
{
  ConcreteBarrier,
  SteelRailing,
  SolidWall,  ///< vertical concrete parapet wall
  MeshFence,  ///< posts and a wire mesh, mostly see-through
  NoiseWall,  ///< tall panels on posts
  PedestrianRailing ///< balusters and a handrail on the outer edge of a raised sidewalk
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
  River,   ///< water gives no returns
  Railway, ///< ballast, tracks and catenary masts
  Valley   ///< the ground falls away from both abutments; a stream at the bottom
};
enum class AbutmentType
{
  Cantilever,  ///< a full-height stem wall retaining the embankment
  SpillThrough ///< a cap beam on columns, the embankment spilling through in front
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
const char* abutmentTypeName(AbutmentType a) noexcept;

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

  // The widened world of randomVaried; the paper's draw leaves every one of these off.
  bool continuous = false;   ///< girders run continuous over the piers (no joint gap)
  bool voidedSlab = false;   ///< a slab with internal voids (deeper for its span)
  double skewDegrees = 0;    ///< supports parallel to a crossing at this angle (signed)
  double curveRadius = 0;    ///< horizontal radius of the alignment (signed); 0 = straight
  double archRise = 0;       ///< deck arch: rise of the ribs from springing to crown
  double trussHeight = 0;    ///< through truss: chord centre lines apart
  AbutmentType abutmentType = AbutmentType::Cantilever;
  double sidewalkWidth = 0;  ///< raised sidewalk on each side (superstructure); 0 = none
  bool medianBarrier = false; ///< a concrete barrier along the deck's centre (parapet class)
  bool signGantry = false;   ///< an overhead sign gantry on the parapets (background)
  bool utilityPipes = false; ///< pipes hung under the deck overhang (background)
  int overhangingTrees = 0;  ///< tall trees beside the deck whose crowns reach over it
  int bushesUnder = 0;       ///< shrubs on the ground under the bridge
  int buildingsNearAbutments = 0;
  bool powerLine = false;    ///< wooden poles and wires crossing over the deck (background)
  bool riprap = false;       ///< rock armour on the banks and round the pier footings

  /// True when the alignment is skewed or curved (the straight frame is bent at the end).
  bool deformed() const noexcept { return skewDegrees != 0 || curveRadius != 0; }

  double girderTopZ() const noexcept { return clearance + girderDepth; }
  double deckTopZ() const noexcept { return girderTopZ() + deckThickness; }
  /// Where the parapets stand: on the deck, or on the raised sidewalks when there are some.
  double parapetBaseZ() const noexcept { return deckTopZ() + (sidewalkWidth > 0 ? 0.2 : 0.0); }
  /// Deck ends (x) including the part that rests in the abutment backwall.
  double deckEndX() const noexcept { return 0.5 * length + 0.9; }
  /// x of the boundaries between spans (pier centre lines), from -x to +x.
  std::vector<double> pierPositions() const;

  /// Draws every parameter from `seed`; the same seed gives the same bridge everywhere. These are
  /// the paper's PSC bridges (Table 1).
  static BridgeParameters random(std::uint64_t seed);
  /// The same draw widened to the bridges users bring: slab, steel plate girder, deck arch and
  /// through truss superstructures besides the PSC ones, continuous or simply supported;
  /// solid walls, mesh fences, noise walls and pedestrian railings on sidewalks besides the
  /// barriers and railings, median barriers; pile bents besides the piers, spill-through
  /// abutments; skewed and curved alignments; roads, rivers, railways and valleys; 4-35 m wide,
  /// spans of 8-60 m, 2-40 m clearance; sign gantries, pipes, overhanging forest, shrubs,
  /// buildings by the abutments, power lines and riprap.
  static BridgeParameters randomVaried(std::uint64_t seed);
  /// The varied draw with the superstructure family pinned (its spans and depth drawn to suit).
  static BridgeParameters randomVaried(std::uint64_t seed, GirderType family);
  /// The draw a command asks for: `family` non-empty pins the varied draw's family (throws
  /// Error naming the families when there is none of that name); else `varied` gives
  /// randomVaried(seed) and not random(seed).
  static BridgeParameters draw(std::uint64_t seed, bool varied, const std::string& family);
  /// One line per choice, for manifests and logs.
  std::string describe() const;
  /// Every choice as one JSON object (names as describe() gives them, lengths in metres).
  std::string toJson() const;
  /// "straight", "skewed" or "curved".
  const char* alignmentName() const noexcept;
};

} // namespace trestle::sim
