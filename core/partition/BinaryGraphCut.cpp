#include "core/partition/BinaryGraphCut.h"

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/property_map/property_map.hpp>

#include <utility>

namespace trestle
{

void BinaryGraphCut::reset(std::uint32_t nodes)
{
  nodes_ = nodes;
  unary_.assign(nodes, 0.0);
  pairA_.clear();
  pairB_.clear();
  pairCost_.clear();
}

void BinaryGraphCut::addPair(std::uint32_t a, std::uint32_t b, double cost)
{
  if (a == b || !(cost > 0))
    return;
  pairA_.push_back(a);
  pairB_.push_back(b);
  pairCost_.push_back(cost);
}

void BinaryGraphCut::solve(std::vector<std::uint8_t>& label)
{
  using Graph = boost::compressed_sparse_row_graph<boost::directedS>;
  using Edge = boost::graph_traits<Graph>::edge_descriptor;
  const std::uint32_t source = nodes_, sink = nodes_ + 1, vertices = nodes_ + 2;
  label.assign(nodes_, 0);

  // Arcs grouped by tail: count, then place each arc next to its reverse.
  std::vector<std::uint32_t> degree(vertices + 1, 0);
  for (std::size_t k = 0; k < pairA_.size(); ++k)
  {
    ++degree[pairA_[k] + 1];
    ++degree[pairB_[k] + 1];
  }
  bool anyTerminal = false;
  for (std::uint32_t i = 0; i < nodes_; ++i)
    if (unary_[i] != 0)
    {
      anyTerminal = true;
      ++degree[i + 1];
      ++degree[(unary_[i] > 0 ? source : sink) + 1];
    }
  if (!anyTerminal)
    return;
  for (std::uint32_t v = 0; v < vertices; ++v)
    degree[v + 1] += degree[v];
  const std::size_t arcs = degree[vertices];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> arcList(arcs);
  std::vector<double> capacity(arcs, 0.0), residual(arcs, 0.0);
  std::vector<std::size_t> reverse(arcs);
  std::vector<std::uint32_t> cursor(degree.begin(), degree.end() - 1);
  auto addArcPair = [&](std::uint32_t a, std::uint32_t b, double capAB, double capBA)
  {
    const std::size_t ab = cursor[a]++, ba = cursor[b]++;
    arcList[ab] = { a, b };
    arcList[ba] = { b, a };
    capacity[ab] = capAB;
    capacity[ba] = capBA;
    reverse[ab] = ba;
    reverse[ba] = ab;
  };
  for (std::size_t k = 0; k < pairA_.size(); ++k)
    addArcPair(pairA_[k], pairB_[k], pairCost_[k], pairCost_[k]);
  // Source side = label 0: a node on the sink side pays its source arc, so cost1 - cost0 > 0
  // goes on source -> i, and a negative one on i -> sink.
  for (std::uint32_t i = 0; i < nodes_; ++i)
  {
    if (unary_[i] > 0)
      addArcPair(source, i, unary_[i], 0.0);
    else if (unary_[i] < 0)
      addArcPair(i, sink, -unary_[i], 0.0);
  }

  Graph g(boost::edges_are_sorted, arcList.begin(), arcList.end(), vertices);
  auto edgeIndex = get(boost::edge_index, g);
  auto vertexIndex = get(boost::vertex_index, g);
  std::vector<Edge> edgeOf(arcs);
  for (std::uint32_t v = 0; v < vertices; ++v)
    for (auto [it, end] = boost::out_edges(Graph::vertex_descriptor(v), g); it != end; ++it)
      edgeOf[get(edgeIndex, *it)] = *it;
  std::vector<Edge> reverseEdge(arcs);
  for (std::size_t k = 0; k < arcs; ++k)
    reverseEdge[k] = edgeOf[reverse[k]];
  std::vector<Edge> predecessor(vertices);
  std::vector<boost::default_color_type> color(vertices);
  std::vector<long> distance(vertices, 0);

  boost::boykov_kolmogorov_max_flow(g,
    boost::make_iterator_property_map(capacity.data(), edgeIndex),
    boost::make_iterator_property_map(residual.data(), edgeIndex),
    boost::make_iterator_property_map(reverseEdge.data(), edgeIndex),
    boost::make_iterator_property_map(predecessor.data(), vertexIndex),
    boost::make_iterator_property_map(color.data(), vertexIndex),
    boost::make_iterator_property_map(distance.data(), vertexIndex), vertexIndex, source, sink);

  // Nodes still reachable from the source in the residual graph are coloured black.
  const auto sourceColor = color[source];
  for (std::uint32_t i = 0; i < nodes_; ++i)
    label[i] = color[i] == sourceColor ? 0 : 1;
}

} // namespace trestle
