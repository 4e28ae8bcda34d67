#include "core/partition/CutPursuit.h"

#include "core/partition/BinaryGraphCut.h"
#include "core/partition/ComponentLists.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <numeric>

namespace trestle
{
namespace
{

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v)
{
  while (parent[v] != v)
  {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

/// Links the larger root under the smaller, so a root is the smallest index of its set.
void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b)
{
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a < b)
    parent[b] = a;
  else if (b < a)
    parent[a] = b;
}

class Solver
{
public:
  Solver(const CutPursuitProblem& p, const CutPursuitParameters& params, Progress* progress)
    : p_(p)
    , params_(params)
    , progress_(progress)
    , n_(p.vertexCount)
    , d_(p.dimension)
    , g_(*p.graph)
  {
  }

  double weight(std::uint32_t v) const { return p_.vertexWeights ? p_.vertexWeights[v] : 1.0; }
  const float* value(std::uint32_t v) const { return p_.values + std::size_t(v) * d_; }
  double squaredDistance(const float* f, const double* c) const
  {
    double s = 0;
    for (int k = 0; k < d_; ++k)
    {
      const double diff = f[k] - c[k];
      s += diff * diff;
    }
    return s;
  }

  /// Weight and weighted sum of values of each component.
  void componentStats(const std::vector<std::uint32_t>& comp, std::uint32_t count,
    std::vector<double>& w, std::vector<double>& mean) const
  {
    groupComponents(comp, count, lists_, cursor_);
    const ComponentLists& lists = lists_;
    w.assign(count, 0.0);
    mean.assign(std::size_t(count) * d_, 0.0);
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, count, 256),
      [&](const tbb::blocked_range<std::uint32_t>& r)
      {
        for (std::uint32_t c = r.begin(); c < r.end(); ++c)
        {
          double* m = &mean[std::size_t(c) * d_];
          for (const std::uint32_t* it = lists.begin(c); it != lists.begin(c) + lists.size(c); ++it)
          {
            const double wv = weight(*it);
            w[c] += wv;
            const float* f = value(*it);
            for (int k = 0; k < d_; ++k)
              m[k] += wv * f[k];
          }
          if (w[c] > 0)
            for (int k = 0; k < d_; ++k)
              m[k] /= w[c];
        }
      });
  }

  double energy(const std::vector<std::uint32_t>& comp, std::uint32_t count) const
  {
    std::vector<double> w, mean;
    componentStats(comp, count, w, mean);
    return tbb::parallel_reduce(
      tbb::blocked_range<std::uint32_t>(0, n_, 1 << 14), 0.0,
      [&](const tbb::blocked_range<std::uint32_t>& r, double sum)
      {
        for (std::uint32_t v = r.begin(); v < r.end(); ++v)
        {
          sum += weight(v) * squaredDistance(value(v), &mean[std::size_t(comp[v]) * d_]);
          for (std::uint64_t k = g_.offsets[v]; k < g_.offsets[v + 1]; ++k)
            if (comp[g_.targets[k]] != comp[v])
              sum += params_.lambda * g_.weights[k];
        }
        return sum;
      },
      std::plus<double>());
  }

  CutPursuitResult run()
  {
    CutPursuitResult result;
    comp_.resize(n_);
    // Start from the connected components of the graph (cut pursuit's components are
    // connected) within blocks of consecutive vertices: on Morton-ordered voxels these are
    // compact cells, so the first splits of one giant component, which would each be a graph cut
    // over the whole graph, are skipped; the merge step joins blocks again where that pays.
    {
      std::vector<std::uint32_t> parent(n_);
      std::iota(parent.begin(), parent.end(), 0u);
      std::uint64_t block = params_.initialBlockSize ? params_.initialBlockSize : n_;
      if (const char* env = std::getenv("TRESTLE_CP_BLOCK"))
        block = std::max<std::uint64_t>(1, std::strtoull(env, nullptr, 10));
      for (std::uint32_t v = 0; v < n_; ++v)
        for (std::uint64_t k = g_.offsets[v]; k < g_.offsets[v + 1]; ++k)
          if (v / block == g_.targets[k] / block)
            unite(parent, v, g_.targets[k]);
      count_ = 0;
      for (std::uint32_t v = 0; v < n_; ++v)
      {
        const std::uint32_t r = findRoot(parent, v);
        comp_[v] = r == v ? count_++ : comp_[r];
      }
    }
    saturated_.assign(count_, 0);
    label_.assign(n_, 0);
    double e = energy(comp_, count_);
    result.energyHistory.push_back(e);
    const auto started = std::chrono::steady_clock::now();
    for (int it = 1; it <= params_.maxIterations; ++it)
    {
      throwIfCancelled(progress_);
      const std::size_t splits = splitStep();
      result.iterations = it;
      if (splits == 0)
      {
        result.converged = true;
        break;
      }
      const std::uint32_t afterSplit = count_;
      mergeStep();
      const double next = energy(comp_, count_);
      if (std::getenv("TRESTLE_CP_DEBUG"))
        std::fprintf(stderr, "cp it %d: splits %zu, components %u after split, %u after merge, J %.6g, %.2f s\n",
          it, splits, afterSplit, count_, next,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
      result.energyHistory.push_back(next);
      reportProgress(progress_, double(it) / params_.maxIterations);
      const bool small = e - next <= params_.tolerance * std::abs(e);
      e = next;
      if (small)
      {
        result.converged = true;
        break;
      }
    }
    result.energy = e;
    result.componentCount = count_;
    result.component = std::move(comp_);
    return result;
  }

private:
  struct Piece
  {
    std::uint32_t component;
    std::uint64_t begin, end; // into lists.vertices
  };
  struct Scratch
  {
    BinaryGraphCut cut;
    std::vector<std::uint8_t> label;
  };

  /// 2-means of the values of a component, on a subsample for large ones.
  bool twoMeans(const std::uint32_t* verts, std::uint32_t m, double* c0, double* c1) const
  {
    const std::uint32_t stride = std::max<std::uint32_t>(1, m / 20000);
    std::vector<double> mean(d_, 0.0);
    double wsum = 0;
    for (std::uint32_t i = 0; i < m; i += stride)
    {
      const double w = weight(verts[i]);
      const float* f = value(verts[i]);
      for (int k = 0; k < d_; ++k)
        mean[k] += w * f[k];
      wsum += w;
    }
    for (int k = 0; k < d_; ++k)
      mean[k] /= wsum;
    auto farthestFrom = [&](const double* c)
    {
      double best = -1;
      std::uint32_t arg = verts[0];
      for (std::uint32_t i = 0; i < m; i += stride)
      {
        const double dist = squaredDistance(value(verts[i]), c);
        if (dist > best)
        {
          best = dist;
          arg = verts[i];
        }
      }
      return arg;
    };
    const std::uint32_t a = farthestFrom(mean.data());
    for (int k = 0; k < d_; ++k)
      c1[k] = value(a)[k];
    const std::uint32_t b = farthestFrom(c1);
    for (int k = 0; k < d_; ++k)
      c0[k] = value(b)[k];
    for (int iter = 0; iter < params_.kmeansIterations; ++iter)
    {
      std::vector<double> s0(d_, 0.0), s1(d_, 0.0);
      double w0 = 0, w1 = 0;
      for (std::uint32_t i = 0; i < m; i += stride)
      {
        const float* f = value(verts[i]);
        const double w = weight(verts[i]);
        const bool one = squaredDistance(f, c1) < squaredDistance(f, c0);
        double* s = one ? s1.data() : s0.data();
        (one ? w1 : w0) += w;
        for (int k = 0; k < d_; ++k)
          s[k] += w * f[k];
      }
      if (w0 <= 0 || w1 <= 0)
        break;
      for (int k = 0; k < d_; ++k)
      {
        c0[k] = s0[k] / w0;
        c1[k] = s1[k] / w1;
      }
    }
    double sep = 0;
    for (int k = 0; k < d_; ++k)
      sep += (c0[k] - c1[k]) * (c0[k] - c1[k]);
    return sep > 1e-12;
  }

  void cutPiece(const Piece& piece, const ComponentLists& lists, const double* c0,
    const double* c1, Scratch& s)
  {
    const std::uint32_t* verts = lists.vertices.data();
    const std::uint32_t m = std::uint32_t(piece.end - piece.begin);
    const std::uint32_t lo = verts[piece.begin], hi = verts[piece.end - 1];
    for (std::uint32_t i = 0; i < m; ++i)
      local_[verts[piece.begin + i]] = i;
    s.cut.reset(m);
    for (std::uint32_t i = 0; i < m; ++i)
    {
      const std::uint32_t v = verts[piece.begin + i];
      const float* f = value(v);
      s.cut.addUnary(i, weight(v) * (squaredDistance(f, c1) - squaredDistance(f, c0)));
      for (std::uint64_t k = g_.offsets[v]; k < g_.offsets[v + 1]; ++k)
      {
        const std::uint32_t t = g_.targets[k];
        // Vertices of this component between lo and hi are exactly this piece's.
        if (t <= hi && t >= lo && comp_[t] == piece.component)
          s.cut.addPair(i, local_[t], params_.lambda * g_.weights[k]);
      }
    }
    s.cut.solve(s.label);
    for (std::uint32_t i = 0; i < m; ++i)
      label_[verts[piece.begin + i]] = s.label[i];
  }

  /// Splits every unsaturated component; returns how many were split.
  std::size_t splitStep()
  {
    groupComponents(comp_, count_, lists_, cursor_);
    const ComponentLists& lists = lists_;
    local_.resize(n_);
    std::vector<double> centre0(std::size_t(count_) * d_), centre1(std::size_t(count_) * d_);
    std::vector<std::uint8_t> active(count_, 0);
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, count_, 64),
      [&](const tbb::blocked_range<std::uint32_t>& r)
      {
        for (std::uint32_t c = r.begin(); c < r.end(); ++c)
        {
          for (std::uint64_t k = lists.start[c]; k < lists.start[c + 1]; ++k)
            label_[lists.vertices[k]] = 0;
          if (saturated_[c] || lists.size(c) < 2)
            continue;
          active[c] = twoMeans(lists.begin(c), lists.size(c), &centre0[std::size_t(c) * d_],
            &centre1[std::size_t(c) * d_]);
          if (!active[c])
            saturated_[c] = 1;
        }
      });
    std::vector<Piece> pieces;
    for (std::uint32_t c = 0; c < count_; ++c)
      if (active[c])
      {
        const std::uint32_t m = lists.size(c);
        const std::uint32_t parts = (m + params_.pieceSize - 1) / params_.pieceSize;
        for (std::uint32_t q = 0; q < parts; ++q)
          pieces.push_back({ c, lists.start[c] + std::uint64_t(m) * q / parts,
            lists.start[c] + std::uint64_t(m) * (q + 1) / parts });
      }
    tbb::enumerable_thread_specific<Scratch> scratch;
    for (int round = 0; round < std::max(1, params_.cutsPerSplit); ++round)
    {
      if (round > 0)
        recentre(lists, active, centre0, centre1);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, pieces.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& r)
        {
          throwIfCancelled(progress_);
          for (std::size_t q = r.begin(); q < r.end(); ++q)
          {
            const std::size_t c = pieces[q].component;
            cutPiece(pieces[q], lists, &centre0[c * d_], &centre1[c * d_], scratch.local());
          }
        });
    }
    throwIfCancelled(progress_);

    // Keep a split only where it lowers the component's energy.
    std::vector<std::uint8_t> accepted(count_, 0);
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, count_, 16),
      [&](const tbb::blocked_range<std::uint32_t>& r)
      {
        std::vector<double> mean(d_);
        for (std::uint32_t c = r.begin(); c < r.end(); ++c)
        {
          if (!active[c])
            continue;
          const std::uint32_t* verts = lists.begin(c);
          const std::uint32_t m = lists.size(c);
          std::vector<double> s0(d_, 0.0), s1(d_, 0.0);
          double w0 = 0, w1 = 0, cut = 0;
          std::fill(mean.begin(), mean.end(), 0.0);
          for (std::uint32_t i = 0; i < m; ++i)
          {
            const std::uint32_t v = verts[i];
            const double w = weight(v);
            const float* f = value(v);
            double* s = label_[v] ? s1.data() : s0.data();
            (label_[v] ? w1 : w0) += w;
            for (int k = 0; k < d_; ++k)
              s[k] += w * f[k];
            for (std::uint64_t k = g_.offsets[v]; k < g_.offsets[v + 1]; ++k)
            {
              const std::uint32_t t = g_.targets[k];
              if (comp_[t] == c && label_[t] != label_[v])
                cut += g_.weights[k];
            }
          }
          if (w0 <= 0 || w1 <= 0)
          {
            saturated_[c] = 1;
            continue;
          }
          double before = 0, after = params_.lambda * cut;
          for (int k = 0; k < d_; ++k)
          {
            mean[k] = (s0[k] + s1[k]) / (w0 + w1);
            s0[k] /= w0;
            s1[k] /= w1;
          }
          for (std::uint32_t i = 0; i < m; ++i)
          {
            const std::uint32_t v = verts[i];
            const double w = weight(v);
            before += w * squaredDistance(value(v), mean.data());
            after += w * squaredDistance(value(v), label_[v] ? s1.data() : s0.data());
          }
          if (after < before * (1 - 1e-12))
            accepted[c] = 1;
          else
          {
            saturated_[c] = 1;
            for (std::uint32_t i = 0; i < m; ++i)
              label_[verts[i]] = 0;
          }
        }
      });
    const std::size_t splits = std::count(accepted.begin(), accepted.end(), 1);
    if (splits == 0)
      return 0;

    // Connected pieces of each label inside each split component.
    std::vector<std::uint32_t>& parent = local_;
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, count_, 16),
      [&](const tbb::blocked_range<std::uint32_t>& r)
      {
        for (std::uint32_t c = r.begin(); c < r.end(); ++c)
        {
          if (!accepted[c])
            continue;
          const std::uint32_t* verts = lists.begin(c);
          for (std::uint32_t i = 0; i < lists.size(c); ++i)
            parent[verts[i]] = verts[i];
          for (std::uint32_t i = 0; i < lists.size(c); ++i)
          {
            const std::uint32_t v = verts[i];
            for (std::uint64_t k = g_.offsets[v]; k < g_.offsets[v + 1]; ++k)
            {
              const std::uint32_t t = g_.targets[k];
              if (comp_[t] == c && label_[t] == label_[v])
                unite(parent, v, t);
            }
          }
        }
      });
    std::vector<std::uint32_t> newOfOld(count_, kNone);
    std::vector<std::uint8_t> newSaturated;
    newSaturated.reserve(count_ + splits);
    std::uint32_t next = 0;
    for (std::uint32_t v = 0; v < n_; ++v)
    {
      const std::uint32_t c = comp_[v];
      if (!accepted[c])
      {
        if (newOfOld[c] == kNone)
        {
          newOfOld[c] = next++;
          newSaturated.push_back(saturated_[c]);
        }
        comp_[v] = newOfOld[c];
      }
      else
      {
        // Roots are the smallest index of their set, so they are met first.
        const std::uint32_t root = findRoot(parent, v);
        if (root == v)
        {
          comp_[v] = next++;
          newSaturated.push_back(0);
        }
        else
          comp_[v] = comp_[root];
      }
    }
    count_ = next;
    saturated_.swap(newSaturated);
    return splits;
  }

  void recentre(const ComponentLists& lists, const std::vector<std::uint8_t>& active,
    std::vector<double>& centre0, std::vector<double>& centre1)
  {
    tbb::parallel_for(tbb::blocked_range<std::uint32_t>(0, count_, 16),
      [&](const tbb::blocked_range<std::uint32_t>& r)
      {
        for (std::uint32_t c = r.begin(); c < r.end(); ++c)
        {
          if (!active[c])
            continue;
          std::vector<double> s0(d_, 0.0), s1(d_, 0.0);
          double w0 = 0, w1 = 0;
          for (const std::uint32_t* it = lists.begin(c); it != lists.begin(c) + lists.size(c); ++it)
          {
            const double w = weight(*it);
            double* s = label_[*it] ? s1.data() : s0.data();
            (label_[*it] ? w1 : w0) += w;
            for (int k = 0; k < d_; ++k)
              s[k] += w * value(*it)[k];
          }
          if (w0 > 0 && w1 > 0)
            for (int k = 0; k < d_; ++k)
            {
              centre0[std::size_t(c) * d_ + k] = s0[k] / w0;
              centre1[std::size_t(c) * d_ + k] = s1[k] / w1;
            }
        }
      });
  }

public:
  /// Greedy merging of adjacent components while it lowers J; rounds of disjoint pairs.
  void mergeStep(double minWeight = -1)
  {
    std::vector<double> w, mean;
    componentStats(comp_, count_, w, mean);
    AdjacencyGraph reduced = reduceGraph(g_, comp_.data(), count_);
    std::vector<std::uint32_t> parent(count_);
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<std::uint8_t> changed(count_, 0);
    struct Pair
    {
      std::uint32_t a, b;
      double edgeWeight;
      double gain;
    };
    std::vector<Pair> pairs;
    pairs.reserve(reduced.edgeCount());
    for (std::uint32_t a = 0; a < count_; ++a)
      for (std::uint64_t k = reduced.offsets[a]; k < reduced.offsets[a + 1]; ++k)
        pairs.push_back({ a, reduced.targets[k], reduced.weights[k], 0 });
    reduced = AdjacencyGraph{};
    auto gainOf = [&](const Pair& pr)
    {
      const double wa = w[pr.a], wb = w[pr.b];
      double dist = 0;
      for (int k = 0; k < d_; ++k)
      {
        const double diff = mean[std::size_t(pr.a) * d_ + k] - mean[std::size_t(pr.b) * d_ + k];
        dist += diff * diff;
      }
      return params_.lambda * pr.edgeWeight - wa * wb / (wa + wb) * dist;
    };
    const bool smallOnly = minWeight >= 0;
    for (int round = 0; round < 64 && !pairs.empty(); ++round)
    {
      throwIfCancelled(progress_);
      for (Pair& pr : pairs)
        pr.gain = gainOf(pr);
      std::vector<std::uint32_t> order;
      for (std::uint32_t i = 0; i < pairs.size(); ++i)
      {
        const Pair& pr = pairs[i];
        if (smallOnly ? (w[pr.a] < minWeight || w[pr.b] < minWeight) : pr.gain > 0)
          order.push_back(i);
      }
      if (order.empty())
        break;
      std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y)
        { return pairs[x].gain > pairs[y].gain || (pairs[x].gain == pairs[y].gain && x < y); });
      std::vector<std::uint8_t> matched(count_, 0);
      std::size_t merges = 0;
      for (std::uint32_t i : order)
      {
        const Pair& pr = pairs[i];
        if (matched[pr.a] || matched[pr.b])
          continue;
        matched[pr.a] = matched[pr.b] = 1;
        // Merge b into a (a < b): pooled weight and mean.
        const double wa = w[pr.a], wb = w[pr.b];
        for (int k = 0; k < d_; ++k)
          mean[std::size_t(pr.a) * d_ + k] =
            (wa * mean[std::size_t(pr.a) * d_ + k] + wb * mean[std::size_t(pr.b) * d_ + k]) / (wa + wb);
        w[pr.a] = wa + wb;
        parent[pr.b] = pr.a;
        changed[pr.a] = 1;
        ++merges;
      }
      if (merges == 0)
        break;
      // Re-point pairs at the merged components and add up parallel edges.
      for (Pair& pr : pairs)
      {
        pr.a = findRoot(parent, pr.a);
        pr.b = findRoot(parent, pr.b);
        if (pr.a > pr.b)
          std::swap(pr.a, pr.b);
      }
      pairs.erase(std::remove_if(pairs.begin(), pairs.end(), [](const Pair& pr) { return pr.a == pr.b; }),
        pairs.end());
      std::sort(pairs.begin(), pairs.end(),
        [](const Pair& x, const Pair& y) { return x.a < y.a || (x.a == y.a && x.b < y.b); });
      std::size_t out = 0;
      for (std::size_t i = 0; i < pairs.size(); ++i)
      {
        if (out > 0 && pairs[out - 1].a == pairs[i].a && pairs[out - 1].b == pairs[i].b)
          pairs[out - 1].edgeWeight += pairs[i].edgeWeight;
        else
          pairs[out++] = pairs[i];
      }
      pairs.resize(out);
    }
    // Renumber in order of first vertex.
    std::vector<std::uint32_t> newId(count_, kNone);
    std::vector<std::uint8_t> newSaturated;
    std::uint32_t next = 0;
    for (std::uint32_t v = 0; v < n_; ++v)
    {
      const std::uint32_t r = findRoot(parent, comp_[v]);
      if (newId[r] == kNone)
      {
        newId[r] = next++;
        newSaturated.push_back(saturated_.empty() || changed[r] ? 0 : saturated_[r]);
      }
      comp_[v] = newId[r];
    }
    count_ = next;
    saturated_.swap(newSaturated);
  }

  std::vector<std::uint32_t> comp_;
  std::uint32_t count_ = 0;

private:
  const CutPursuitProblem& p_;
  CutPursuitParameters params_;
  Progress* progress_;
  std::uint32_t n_;
  int d_;
  const AdjacencyGraph& g_;
  std::vector<std::uint8_t> saturated_;
  std::vector<std::uint8_t> label_;
  std::vector<std::uint32_t> local_;
  // Scratch of groupComponents, kept between calls (splitStep and componentStats never nest).
  mutable ComponentLists lists_;
  mutable std::vector<std::uint64_t> cursor_;
};

void checkProblem(const CutPursuitProblem& p)
{
  if (!p.graph || p.graph->vertexCount != p.vertexCount || p.graph->offsets.size() != std::size_t(p.vertexCount) + 1)
    throw Error("cut pursuit: the graph does not match the vertex count");
  if (p.vertexCount > 0 && (!p.values || p.dimension < 1))
    throw Error("cut pursuit: no values on the vertices");
}

} // namespace

CutPursuitResult solveCutPursuit(const CutPursuitProblem& problem,
  const CutPursuitParameters& parameters, Progress* progress)
{
  checkProblem(problem);
  if (!(parameters.lambda >= 0) || parameters.pieceSize < 2)
    throw Error("cut pursuit: lambda must be >= 0 and the piece size >= 2");
  if (problem.vertexCount == 0)
    return {};
  Solver solver(problem, parameters, progress);
  return solver.run();
}

double cutPursuitEnergy(const CutPursuitProblem& problem, const std::uint32_t* component,
  std::uint32_t componentCount, double lambda)
{
  checkProblem(problem);
  CutPursuitParameters params;
  params.lambda = lambda;
  Solver solver(problem, params, nullptr);
  std::vector<std::uint32_t> comp(component, component + problem.vertexCount);
  return solver.energy(comp, componentCount);
}

void mergeSmallComponents(const CutPursuitProblem& problem, double lambda, double minWeight,
  CutPursuitResult& result)
{
  checkProblem(problem);
  if (problem.vertexCount == 0 || !(minWeight > 0))
    return;
  CutPursuitParameters params;
  params.lambda = lambda;
  Solver solver(problem, params, nullptr);
  solver.comp_ = std::move(result.component);
  solver.count_ = result.componentCount;
  // Each round merges disjoint pairs that involve a light component, the least costly first;
  // rounds repeat while light components with neighbours remain.
  for (int round = 0; round < 32; ++round)
  {
    const std::uint32_t before = solver.count_;
    solver.mergeStep(minWeight);
    if (solver.count_ == before)
      break;
  }
  result.componentCount = solver.count_;
  result.component = std::move(solver.comp_);
  result.energy = solver.energy(result.component, result.componentCount);
}

AdjacencyGraph reduceGraph(const AdjacencyGraph& graph, const std::uint32_t* component,
  std::uint32_t componentCount)
{
  struct Link
  {
    std::uint64_t key;
    float weight;
  };
  // Two passes over fixed blocks of vertices: count the links between components, then write
  // them in place, in block order (no growing per-thread lists to copy together).
  constexpr std::size_t kBlock = 1 << 14;
  const std::size_t n = graph.vertexCount;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::size_t> start(blocks + 1, 0);
  auto forEachLink = [&](std::size_t block, auto&& emit)
  {
    const std::size_t end = std::min(n, (block + 1) * kBlock);
    for (std::size_t v = block * kBlock; v < end; ++v)
      for (std::uint64_t k = graph.offsets[v]; k < graph.offsets[v + 1]; ++k)
      {
        std::uint64_t a = component[v], c = component[graph.targets[k]];
        if (a == c)
          continue;
        if (a > c)
          std::swap(a, c);
        emit(a << 32 | c, graph.weights[k]);
      }
  };
  tbb::parallel_for(std::size_t(0), blocks,
    [&](std::size_t block)
    {
      std::size_t count = 0;
      forEachLink(block, [&](std::uint64_t, float) { ++count; });
      start[block + 1] = count;
    });
  for (std::size_t b = 0; b < blocks; ++b)
    start[b + 1] += start[b];
  std::vector<Link> links(start[blocks]);
  tbb::parallel_for(std::size_t(0), blocks,
    [&](std::size_t block)
    {
      Link* out = links.data() + start[block];
      forEachLink(block, [&](std::uint64_t key, float weight) { *out++ = { key, weight }; });
    });
  tbb::parallel_sort(links.begin(), links.end(),
    [](const Link& x, const Link& y) { return x.key < y.key; });
  AdjacencyGraph reduced;
  reduced.vertexCount = componentCount;
  reduced.offsets.assign(std::size_t(componentCount) + 1, 0);
  std::size_t distinct = 0;
  for (std::size_t i = 0; i < links.size(); ++i)
    distinct += i == 0 || links[i].key != links[i - 1].key;
  reduced.targets.reserve(distinct);
  reduced.weights.reserve(distinct);
  for (std::size_t i = 0; i < links.size();)
  {
    std::size_t j = i;
    double sum = 0;
    while (j < links.size() && links[j].key == links[i].key)
      sum += links[j++].weight;
    reduced.targets.push_back(std::uint32_t(links[i].key & 0xffffffffu));
    reduced.weights.push_back(float(sum));
    ++reduced.offsets[(links[i].key >> 32) + 1];
    i = j;
  }
  for (std::uint32_t c = 0; c < componentCount; ++c)
    reduced.offsets[c + 1] += reduced.offsets[c];
  return reduced;
}

} // namespace trestle
