#pragma once
// A minimum s-t cut of a small binary labelling problem: per-node costs of label 1 relative to
// label 0 and symmetric pairwise costs for giving two nodes different labels. Solved with
// Boost.Graph's Boykov-Kolmogorov max-flow on a compressed sparse row graph. Cut pursuit calls
// it once per piece of a component; one instance per thread reuses its buffers.

#include <cstdint>
#include <vector>

namespace trestle
{

class BinaryGraphCut
{
public:
  /// Starts a problem of `nodes` nodes with no costs.
  void reset(std::uint32_t nodes);
  /// Adds cost1 - cost0 for node i (positive: label 1 is dearer).
  void addUnary(std::uint32_t i, double cost1MinusCost0) { unary_[i] += cost1MinusCost0; }
  /// Adds the cost paid when a and b get different labels (>= 0).
  void addPair(std::uint32_t a, std::uint32_t b, double cost);
  /// Minimises the total cost; label[i] in {0, 1} (resized to the node count).
  void solve(std::vector<std::uint8_t>& label);

private:
  std::uint32_t nodes_ = 0;
  std::vector<double> unary_;
  std::vector<std::uint32_t> pairA_, pairB_;
  std::vector<double> pairCost_;
};

} // namespace trestle
