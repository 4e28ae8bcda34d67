#pragma once
// The l0 cut pursuit of Landrieu & Obozinski (2017) for Eq. 1 of the paper,
//   J(e) = sum_v w_v ||e_v - f_v||^2 + lambda * sum_(u,v) w_uv [e_u != e_v],
// where e is piecewise constant over connected components. Written here from the published
// algorithm. Each iteration
//   (a) splits every unsaturated component in two along its main variation: 2-means of the
//       values inside it give two candidate values, and a binary graph cut (Boykov-Kolmogorov,
//       BinaryGraphCut) labels the vertices; large components are cut in pieces of consecutive
//       (Morton-ordered, hence compact) vertices solved in parallel, and a split is kept only
//       when it lowers the component's energy;
//   (b) reduces: new components are the connected pieces of each label, values are their means;
//   (c) merges adjacent components while that lowers J (greedy rounds of disjoint pairs).
// So J never increases from one iteration to the next. The start partition is the connected
// components of the graph cut into blocks of consecutive vertices (see initialBlockSize). A component whose split was refused is
// saturated and skipped until a merge changes it.

#include "core/geometry/AdjacencyGraph.h"

#include <cstdint>
#include <vector>

namespace trestle
{

class Progress;

/// The graph and signal cut pursuit works on (a view: nothing is copied).
struct CutPursuitProblem
{
  std::uint32_t vertexCount = 0;
  int dimension = 0;
  const float* values = nullptr; ///< dimension floats per vertex
  const float* vertexWeights = nullptr; ///< null: every vertex weighs 1
  const AdjacencyGraph* graph = nullptr;
};

struct CutPursuitParameters
{
  double lambda = 0.1;
  int maxIterations = 15;
  double tolerance = 1e-4; ///< stop when J decreases by less than this fraction
  std::uint32_t pieceSize = 16384; ///< vertices per parallel graph cut
  int kmeansIterations = 3;
  int cutsPerSplit = 1; ///< graph cuts per split, re-centring the two values in between
  /// The start partition: connected pieces of blocks of this many consecutive vertices
  /// (0: the connected components of the whole graph, the textbook start).
  std::uint32_t initialBlockSize = 1024;
};

struct CutPursuitResult
{
  std::vector<std::uint32_t> component; ///< per vertex, ids 0..componentCount-1
  std::uint32_t componentCount = 0;
  double energy = 0; ///< Eq. 1 at the end
  int iterations = 0;
  bool converged = false; ///< stopped on the tolerance, not on maxIterations
  std::vector<double> energyHistory; ///< J of the start and after each iteration
};

CutPursuitResult solveCutPursuit(const CutPursuitProblem& problem,
  const CutPursuitParameters& parameters, Progress* progress = nullptr);

/// Eq. 1 of a given partition, computed from scratch (component means as the values).
double cutPursuitEnergy(const CutPursuitProblem& problem, const std::uint32_t* component,
  std::uint32_t componentCount, double lambda);

/// Merges every component lighter than minWeight into the adjacent component that raises J
/// least; components without neighbours stay. Renumbers, updates result.energy.
void mergeSmallComponents(const CutPursuitProblem& problem, double lambda, double minWeight,
  CutPursuitResult& result);

/// The graph between components: an edge where any edge joins two components, weights summed.
AdjacencyGraph reduceGraph(const AdjacencyGraph& graph, const std::uint32_t* component,
  std::uint32_t componentCount);

} // namespace trestle
