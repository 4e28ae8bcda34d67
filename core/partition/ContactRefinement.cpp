#include "core/partition/ContactRefinement.h"

#include "core/cloud/PointCloud.h"
#include "core/geometry/TangentBlend.h"
#include "core/geometry/VoxelTree.h"
#include "core/partition/ComponentLists.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <Eigen/Eigenvalues>
#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace trestle
{
namespace
{

constexpr std::uint32_t kNone = 0xffffffffu;
/// A point leaves its voxel's superpoint only for a surface closer by this many times the
/// RMS distance of the centroids from their surface, for the better defined of the two surfaces
/// (and by the margin): on a noisy surface split between two superpoints, points do not dither
/// across the border, and a strip that blends two surfaces (a large spread) gives its points
/// up to a clean neighbour. Against the own spread alone: 206 -> 184 stray points on the pieces
/// scene (worst superpoint 41 -> 32 % foreign), level-1 purity 99.884 -> 99.894 % on the
/// 5.45 M-point generated bridge.
constexpr double kSpreadMargin = 2.5;

/// A superpoint whose voxel centroids all lie within this many voxel sizes (RMS, after the
/// robust refit) of one plane is planar: that plane stands for it near every one of its voxels,
/// so the stray voxels cut pursuit gave it at a contact do not pull its surface towards the
/// neighbour they belong to, and its single-point voxels are examined too. Chosen on the pieces
/// scene and validation bridge seed 2001 (0.1 / 0.2 / 0.3 / 0.5 / 1 voxel: stray points 138 /
/// 132 / 129 / 127 / 157, oracle mIoU 97.19 / 97.21 / 97.22 / 97.25 / 97.26 %).
constexpr double kPlanarSpread = 0.5;
/// Superpoints with fewer voxels get no plane of their own.
constexpr std::uint32_t kPlanarMinVoxels = 5;
/// Near a border voxel, a superpoint's voxels whose mean linearity exceeds this (a railing, a
/// cable) get a fitted line rather than a blend of tangent planes (fit, below).
constexpr double kLinearVoxels = 0.6;

/// A strip superpoint (ContactRefinementParameters::stripVoxels) is dissolved only when each of
/// its points lies within this many voxel sizes of the surface of a neighbour that is not
/// dissolved,
constexpr double kStripReach = 0.5;
/// at least this share of its points within the spread margin of their nearest such surface
/// (kSpreadMargin times its spread, at least the margin),
constexpr double kStripExplainedShare = 0.7;
/// and its points' nearest surfaces belong to at least this many superpoints.
constexpr std::uint32_t kStripTargets = 2;
/// A point of a dissolved strip goes only to a superpoint whose voxels' bounding box, widened by
/// this many voxel sizes, holds it: a strip is not dissolved into a surface that it continues
/// past that surface's end (the demo bridge's deck edge face, in the plane of the barriers'
/// outer faces above it: level-1 oracle mIoU 95.23 -> 95.67 %, 10,582 -> 11,891 superpoints;
/// with 3 / 4 voxels 96.01 / 95.91 %, but 4 / 1 superpoints over 10 % another piece on the
/// pieces scene's twelve draws, against 0 with 5).
constexpr double kStripExtent = 5;
/// Nearest other surfaces kept per point of a strip candidate.
constexpr int kStripChoices = 4;

/// One of the nearest other superpoints' surfaces to a point of a strip candidate.
struct StripChoice
{
  std::uint32_t superpoint = kNone;
  float distance = 0;
  bool explained = false; ///< within the spread margin of that surface
};
using StripChoices = std::array<StripChoice, kStripChoices>; // nearest first

/// A plane or a line through a centre, fitted to one superpoint's centroids near a voxel, or a
/// blend of its voxels' tangent planes there.
struct LocalSurface
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< plane normal or line direction
  bool line = false;
  /// The centroids lay along a line (direction `along`); a plane's normal was then taken from
  /// the voxels' normals.
  bool narrow = false;
  Eigen::Vector3d along = Eigen::Vector3d::UnitX();
  /// RMS distance of the fitted centroids from the surface (of a blend: computed on demand,
  /// negative until then).
  double spread = 0;
  TangentBlend blend; ///< used when blend.count > 0

  double distance(const Eigen::Vector3d& p) const
  {
    if (blend.count)
      return blend.distance(p);
    const Eigen::Vector3d d = p - centre;
    return line ? (d - d.dot(axis) * axis).norm() : std::abs(d.dot(axis));
  }
  double spreadOnDemand()
  {
    if (spread < 0)
      spread = blend.spread();
    return spread;
  }
};

/// Centroids of one superpoint's voxels near a border voxel, with their voxels' normals and
/// linearity (the features, from wider neighbourhoods).
struct Sample
{
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3d> normals;
  std::vector<float> linearity;
  // Scratch of robustFit, kept with the sample so that no fit allocates.
  std::vector<char> keep;
  std::vector<double> distances, sorted;
  void clear()
  {
    positions.clear();
    normals.clear();
    linearity.clear();
  }
  void add(const VoxelSet& voxels, std::size_t u)
  {
    const float* c = &voxels.xyz[3 * u];
    const float* f = &voxels.features[u * kVoxelFeatureCount];
    positions.emplace_back(c[0], c[1], c[2]);
    normals.emplace_back(
      f[int(VoxelFeature::NormalX)], f[int(VoxelFeature::NormalY)], f[int(VoxelFeature::NormalZ)]);
    linearity.push_back(f[int(VoxelFeature::Linearity)]);
  }
};

/// PCA of the flagged positions: a plane. Where the positions lie along a line (the spread
/// across under 5 % of the spread along), a line if the voxels' own features say linear (a
/// railing, a cable), else the plane through that line whose normal is closest to the voxels'
/// mean normal (a narrow band of a wall).
LocalSurface fit(const Sample& sample, const std::vector<char>& keep)
{
  LocalSurface s;
  std::size_t n = 0;
  double linear = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < sample.positions.size(); ++i)
    if (keep[i])
    {
      s.centre += sample.positions[i];
      linear += sample.linearity[i];
      const Eigen::Vector3d& m = sample.normals[i];
      normal += normal.dot(m) < 0 ? -m : m;
      ++n;
    }
  s.centre /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < sample.positions.size(); ++i)
    if (keep[i])
    {
      const Eigen::Vector3d d = sample.positions[i] - s.centre;
      cov.noalias() += d * d.transpose();
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d l = eig.eigenvalues(); // ascending
  s.axis = eig.eigenvectors().col(0);
  if (l[1] < 0.05 * l[2])
  {
    const Eigen::Vector3d along = eig.eigenvectors().col(2);
    s.narrow = true;
    s.along = along;
    const Eigen::Vector3d across = normal - normal.dot(along) * along;
    if (linear / double(n) > kLinearVoxels || across.norm() < 1e-3 * std::max(normal.norm(), 1e-12))
    {
      s.line = true;
      s.axis = along;
    }
    else
      s.axis = across.normalized();
  }
  return s;
}

/// fit, then once more without the positions farther than three times the median distance
/// (centroids of voxels that blend two surfaces pull a plane off either).
LocalSurface robustFit(Sample& sample)
{
  const std::size_t n = sample.positions.size();
  std::vector<char>& keep = sample.keep;
  keep.assign(n, 1);
  LocalSurface s = fit(sample, keep);
  std::vector<double>& d = sample.distances;
  d.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    d[i] = s.distance(sample.positions[i]);
  std::vector<double>& sorted = sample.sorted;
  sorted.assign(d.begin(), d.end());
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const double limit = 3 * sorted[n / 2];
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i)
    kept += keep[i] = d[i] <= limit;
  if (kept >= 3 && kept < n)
    s = fit(sample, keep);
  else
  {
    std::fill(keep.begin(), keep.end(), 1);
    kept = n;
  }
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i])
      sum += std::pow(s.distance(sample.positions[i]), 2);
  s.spread = std::sqrt(sum / double(kept));
  return s;
}

/// The plane of each superpoint fitted to all its voxels, and whether it is planar
/// (kPlanarSpread).
struct SuperpointPlanes
{
  std::vector<LocalSurface> surface;
  std::vector<char> planar;
  std::vector<std::uint32_t> voxelCount; ///< voxels of each superpoint
};

/// A superpoint whose centroids lie along a line (a strip cut pursuit left along the foot of a
/// wall: its voxels' normals blend the two surfaces) takes, of the planes through that line
/// parallel to an adjacent planar superpoint's plane, the one that most of its centroids lie on
/// (at least kNarrowInlierShare of them within kNarrowInlierDistance voxel sizes), and is then
/// planar. Pieces scene: superpoints more than 10 % another piece 6 -> 3, the worst 23 -> 18 %;
/// UAV validation bridges within 0.01 % level-1 oracle mIoU.
constexpr double kNarrowInlierDistance = 0.1;
constexpr double kNarrowInlierShare = 0.6;

void orientNarrowPlanes(const VoxelSet& voxels, const AdjacencyGraph& graph,
  const std::vector<std::uint32_t>& component, const ComponentLists& members,
  SuperpointPlanes& planes)
{
  const double tolerance = kNarrowInlierDistance * voxels.voxelSize;
  const auto centroid = [&](std::uint32_t v)
  {
    const float* q = &voxels.xyz[3 * std::size_t(v)];
    return Eigen::Vector3d(q[0], q[1], q[2]);
  };
  const auto inliers = [&](std::uint32_t c, const LocalSurface& surface)
  {
    std::uint32_t count = 0;
    for (const std::uint32_t* v = members.begin(c); v != members.end(c); ++v)
      count += surface.distance(centroid(*v)) <= tolerance;
    return count;
  };
  const std::uint32_t componentCount = std::uint32_t(planes.surface.size());
  std::vector<std::uint32_t> neighbours;
  for (std::uint32_t c = 0; c < componentCount; ++c)
  {
    LocalSurface& surface = planes.surface[c];
    const std::uint32_t size = members.size(c);
    if (!surface.narrow || surface.line || size < kPlanarMinVoxels)
      continue;
    neighbours.clear();
    for (const std::uint32_t* v = members.begin(c); v != members.end(c); ++v)
    {
      if (*v >= graph.vertexCount) // split off by an earlier pass: not in the graph
        continue;
      for (std::uint64_t e = graph.offsets[*v]; e < graph.offsets[*v + 1]; ++e)
      {
        const std::uint32_t d = component[graph.targets[e]];
        if (d != c && planes.planar[d] && !planes.surface[d].narrow)
          neighbours.push_back(d);
      }
    }
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    std::uint32_t bestInliers = 0;
    LocalSurface best = surface;
    for (std::uint32_t d : neighbours)
    {
      const Eigen::Vector3d& m = planes.surface[d].axis;
      LocalSurface candidate = surface; // through the same line
      candidate.axis = m - m.dot(surface.along) * surface.along;
      if (candidate.axis.norm() < 0.3) // that plane nearly crosses the line
        continue;
      candidate.axis.normalize();
      const std::uint32_t count = inliers(c, candidate);
      if (count > bestInliers)
      {
        bestInliers = count;
        best = candidate;
      }
    }
    if (double(bestInliers) < kNarrowInlierShare * size)
      continue;
    double sum = 0;
    for (const std::uint32_t* v = members.begin(c); v != members.end(c); ++v)
    {
      const double d = best.distance(centroid(*v));
      if (d <= tolerance)
        sum += d * d;
    }
    best.spread = std::sqrt(sum / double(bestInliers));
    surface = best;
    planes.planar[c] = 1;
  }
}

SuperpointPlanes superpointPlanes(const VoxelSet& voxels, const AdjacencyGraph& graph,
  const std::vector<std::uint32_t>& component, std::uint32_t componentCount, Progress* progress)
{
  ComponentLists members;
  {
    std::vector<std::uint64_t> cursor;
    groupComponents(component, componentCount, members, cursor);
  }
  SuperpointPlanes planes;
  planes.surface.resize(componentCount);
  planes.planar.assign(componentCount, 0);
  planes.voxelCount.resize(componentCount);
  for (std::uint32_t c = 0; c < componentCount; ++c)
    planes.voxelCount[c] = members.size(c);
  const double limit = kPlanarSpread * voxels.voxelSize;
  tbb::enumerable_thread_specific<Sample> samples;
  parallelForBlocks(componentCount,
    [&](std::size_t b, std::size_t e)
    {
      throwIfCancelled(progress);
      Sample& sample = samples.local();
      for (std::size_t c = b; c < e; ++c)
      {
        if (members.size(std::uint32_t(c)) < kPlanarMinVoxels)
          continue;
        sample.clear();
        for (const std::uint32_t* v = members.begin(std::uint32_t(c)); v != members.end(std::uint32_t(c)); ++v)
          sample.add(voxels, *v);
        planes.surface[c] = robustFit(sample);
        planes.planar[c] = !planes.surface[c].line && planes.surface[c].spread <= limit;
      }
    },
    256);
  orientNarrowPlanes(voxels, graph, component, members, planes);
  return planes;
}

/// Decides which strip candidates dissolve and sends their points to the nearest surface of a
/// superpoint that does not (a point that was to join one stays where it was); returns how
/// many dissolved. `examined`, `first`: the examined voxels and their points' ranges in
/// `target`; the points of a candidate's voxel j have their choices from `stripFirst[j]`.
/// `within(k, s)`: whether point k lies within superpoint s's widened extent.
template <typename Within>
std::size_t dissolveStrips(const std::vector<std::uint32_t>& examined,
  const std::vector<std::uint64_t>& first, const std::vector<std::uint32_t>& component,
  std::uint32_t componentCount, const std::vector<std::uint32_t>& superpointVoxels,
  const std::vector<char>& candidate, const std::vector<StripChoices>& choices,
  const std::vector<std::uint64_t>& stripFirst, double reach, Within within,
  std::vector<std::uint32_t>& target)
{
  const auto choicesOf = [&](std::size_t j, std::uint64_t k) -> const StripChoices&
  { return choices[stripFirst[j] + (k - first[j])]; };
  // Per candidate: its examined voxels (all of them, or it is not a strip), points, points its
  // nearest other surface explains, and the distinct superpoints of those surfaces.
  std::vector<std::uint32_t> examinedVoxels(componentCount, 0), points(componentCount, 0),
    explained(componentCount, 0);
  std::vector<char> alone(componentCount, 0); // a point with no other surface near
  std::vector<std::pair<std::uint32_t, std::uint32_t>> goes; // (candidate, nearest superpoint)
  for (std::size_t j = 0; j < examined.size(); ++j)
  {
    const std::uint32_t c = component[examined[j]];
    if (!candidate[c])
      continue;
    ++examinedVoxels[c];
    for (std::uint64_t k = first[j]; k < first[j + 1]; ++k)
    {
      const StripChoice& nearest = choicesOf(j, k)[0];
      ++points[c];
      explained[c] += nearest.explained;
      if (nearest.superpoint == kNone)
        alone[c] = 1;
      else
        goes.emplace_back(c, nearest.superpoint);
    }
  }
  std::sort(goes.begin(), goes.end());
  goes.erase(std::unique(goes.begin(), goes.end()), goes.end());
  std::vector<std::uint32_t> targets(componentCount, 0);
  for (const auto& g : goes)
    ++targets[g.first];
  std::vector<char> dissolve(componentCount, 0);
  std::size_t dissolved = 0;
  for (std::uint32_t c = 0; c < componentCount; ++c)
    if (candidate[c] && !alone[c] && points[c] && examinedVoxels[c] == superpointVoxels[c] &&
        double(explained[c]) >= kStripExplainedShare * double(points[c]) &&
        targets[c] >= kStripTargets)
    {
      dissolve[c] = 1;
      ++dissolved;
    }
  // The nearest surface of a superpoint that is not dissolved, if within reach.
  const auto destination = [&](std::size_t j, std::uint64_t k)
  {
    for (const StripChoice& choice : choicesOf(j, k))
      if (choice.superpoint != kNone && !dissolve[choice.superpoint])
        return (choice.explained || choice.distance <= reach) && within(k, choice.superpoint)
          ? choice.superpoint
          : kNone;
    return kNone;
  };
  // A candidate with a point that has no destination stays; that may give others one. Each
  // round scans the voxels of the candidates still dissolving only.
  std::vector<std::size_t> dissolving;
  for (std::size_t j = 0; j < examined.size(); ++j)
    if (dissolve[component[examined[j]]])
      dissolving.push_back(j);
  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::size_t j : dissolving)
    {
      const std::uint32_t c = component[examined[j]];
      for (std::uint64_t k = first[j]; k < first[j + 1] && dissolve[c]; ++k)
        if (destination(j, k) == kNone)
        {
          dissolve[c] = 0;
          --dissolved;
          changed = true;
        }
    }
    dissolving.erase(std::remove_if(dissolving.begin(), dissolving.end(),
                       [&](std::size_t j) { return !dissolve[component[examined[j]]]; }),
      dissolving.end());
  }
  for (std::size_t j = 0; j < examined.size(); ++j)
  {
    const std::uint32_t c = component[examined[j]];
    for (std::uint64_t k = first[j]; k < first[j + 1]; ++k)
      if (dissolve[c])
        target[k] = destination(j, k);
      else if (dissolve[target[k]])
        target[k] = c;
  }
  return dissolved;
}

/// Voxels with a graph neighbour in another superpoint (the graph stores each edge once).
std::vector<char> borderVoxels(const AdjacencyGraph& graph, const std::vector<std::uint32_t>& component,
  std::uint32_t n)
{
  std::vector<char> border(n, 0);
  for (std::uint32_t u = 0; u < graph.vertexCount; ++u)
    for (std::uint64_t k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k)
    {
      const std::uint32_t t = graph.targets[k];
      if (component[u] != component[t])
        border[u] = border[t] = 1;
    }
  return border;
}

/// A later pass: the voxels among the nearest neighbours of those that changed (returned as
/// flags); border voxels among them are marked 2 (border and near).
std::vector<char> markNearChanges(const VoxelSet& voxels, const VoxelTree& tree, std::size_t query,
  const std::vector<std::uint32_t>& near, std::vector<char>& border, Progress* progress)
{
  std::vector<char> nearChange(voxels.count, 0);
  std::vector<std::uint32_t> found(near.size() * query, kNone);
  tbb::enumerable_thread_specific<std::vector<float>> distances;
  parallelForBlocks(near.size(),
    [&](std::size_t b, std::size_t e)
    {
      throwIfCancelled(progress);
      std::vector<float>& dist = distances.local();
      dist.resize(query);
      for (std::size_t j = b; j < e; ++j)
        tree.knnSearch(&voxels.xyz[3 * std::size_t(near[j])], query, &found[j * query], dist.data());
    },
    256);
  for (std::uint32_t u : found)
    if (u != kNone)
    {
      if (border[u])
        border[u] = 2;
      nearChange[u] = 1;
    }
  return nearChange;
}

/// The voxels one pass examines, and their raw points grouped by voxel.
struct ExaminedVoxels
{
  std::vector<char> candidate; ///< per superpoint: a strip candidate (every voxel examined)
  std::vector<std::uint32_t> examined;
  std::vector<std::uint64_t> first; ///< examined[j]'s points are points[first[j], first[j + 1])
  std::vector<std::uint32_t> points;
};

/// Strip candidates are small superpoints, all of whose voxels are examined; in a later pass
/// only those with a voxel near a change (elsewhere the decision would be the same). Border
/// voxels (`wanted`: 1, or 2 in a later pass) are examined when they hold two points or more or
/// belong to a planar superpoint.
ExaminedVoxels selectExamined(const VoxelSet& voxels, const std::vector<std::uint32_t>& component,
  std::uint32_t componentCount, const SuperpointPlanes& planes,
  const ContactRefinementParameters& parameters, std::vector<char> border, char wanted,
  std::vector<char> nearChange, bool later)
{
  const std::uint32_t n = voxels.count;
  ExaminedVoxels ex;
  std::vector<char> touched(componentCount, later ? 0 : 1);
  if (later)
    for (std::uint32_t v = 0; v < n; ++v)
      if (nearChange[v])
        touched[component[v]] = 1;
  std::vector<char>().swap(nearChange);
  ex.candidate.assign(componentCount, 0);
  for (std::uint32_t c = 0; c < componentCount; ++c)
    ex.candidate[c] = touched[c] && planes.voxelCount[c] <= parameters.stripVoxels;
  std::vector<char>().swap(touched);
  std::vector<std::uint32_t> slot(n, kNone);
  for (std::uint32_t v = 0; v < n; ++v)
    if ((border[v] == wanted && (voxels.pointCount[v] >= 2 || planes.planar[component[v]])) ||
        ex.candidate[component[v]])
    {
      slot[v] = std::uint32_t(ex.examined.size());
      ex.examined.push_back(v);
    }
  std::vector<char>().swap(border);
  if (ex.examined.empty())
    return ex;
  ex.first.assign(ex.examined.size() + 1, 0);
  for (std::size_t j = 0; j < ex.examined.size(); ++j)
    ex.first[j + 1] = ex.first[j] + voxels.pointCount[ex.examined[j]];
  ex.points.resize(ex.first.back());
  std::vector<std::uint64_t> at(ex.first.begin(), ex.first.end() - 1);
  for (std::size_t i = 0; i < voxels.pointToVoxel.size(); ++i)
  {
    const std::uint32_t s = slot[voxels.pointToVoxel[i]];
    if (s != kNone)
      ex.points[at[s]++] = std::uint32_t(i);
  }
  return ex;
}

/// What deciding a point's superpoint reads: the partition before the pass.
struct PassInputs
{
  const PointCloud& cloud;
  const VoxelSet& voxels;
  const std::vector<std::uint32_t>& component;
  const ContactRefinementParameters& parameters;
  const VoxelTree& tree;
  std::size_t query;
  const SuperpointPlanes& planes;
  const ExaminedVoxels& ex;
  /// The strip candidates' points' choices: those of examined voxel j from stripFirst[j].
  std::vector<std::uint64_t> stripFirst;
};

/// One thread's buffers for deciding the points of one examined voxel.
struct DecideScratch : VoxelNeighbours
{
  std::vector<std::pair<std::uint32_t, std::uint32_t>> byComponent; // (component, voxel)
  Sample sample;
  std::vector<std::pair<std::uint32_t, LocalSurface>> surfaces;
  std::vector<double> distances; // of one point from each of `surfaces`
  // The tangents of every blend of one examined voxel (at most `query`: the buffers never
  // grow while the blends point into them).
  std::vector<Eigen::Vector3d> tangentPositions, tangentNormals;
};

/// The end of the run of neighbours byComponent[a, ...) in the same superpoint.
std::size_t groupEnd(const DecideScratch& s, std::size_t a)
{
  std::size_t z = a;
  while (z < s.byComponent.size() && s.byComponent[z].first == s.byComponent[a].first)
    ++z;
  return z;
}

/// The surface of one superpoint near the voxel, from its neighbours byComponent[a, z): its
/// plane when it is planar; a line fitted to three or more linear voxels (a railing); else the
/// blend of their tangent planes.
LocalSurface surfaceOf(const PassInputs& in, DecideScratch& s, std::size_t a, std::size_t z)
{
  const VoxelSet& voxels = in.voxels;
  const std::uint32_t c = s.byComponent[a].first;
  if (in.planes.planar[c])
    return in.planes.surface[c];
  if (z - a >= 3)
  {
    double linearity = 0;
    for (std::size_t i = a; i < z; ++i)
      linearity += voxels.features[std::size_t(s.byComponent[i].second) * kVoxelFeatureCount +
        int(VoxelFeature::Linearity)];
    if (linearity / double(z - a) > kLinearVoxels)
    {
      s.sample.clear();
      for (std::size_t i = a; i < z; ++i)
        s.sample.add(voxels, s.byComponent[i].second);
      return robustFit(s.sample);
    }
  }
  LocalSurface surface;
  surface.blend.positions = s.tangentPositions.data() + s.tangentPositions.size();
  surface.blend.normals = s.tangentNormals.data() + s.tangentNormals.size();
  surface.blend.count = std::uint32_t(z - a);
  surface.blend.bandwidth = voxels.voxelSize;
  surface.spread = -1;
  for (std::size_t i = a; i < z; ++i)
  {
    const std::size_t u = s.byComponent[i].second;
    const float* q = &voxels.xyz[3 * u];
    const float* f = &voxels.features[u * kVoxelFeatureCount];
    s.tangentPositions.emplace_back(q[0], q[1], q[2]);
    s.tangentNormals.emplace_back(f[int(VoxelFeature::NormalX)], f[int(VoxelFeature::NormalY)],
      f[int(VoxelFeature::NormalZ)]);
  }
  return surface;
}

/// Each point of examined voxel j against the other superpoints' surfaces in `s.surfaces`: it
/// moves to the nearest when that is nearer than its own by the margin (widened by the
/// surfaces' spreads); a strip candidate's point also keeps its kStripChoices nearest.
void choosePointTargets(const PassInputs& in, DecideScratch& s, std::size_t j, bool ownFitted,
  LocalSurface& ownSurface, std::vector<std::uint32_t>& target,
  std::vector<StripChoices>& choices)
{
  const ExaminedVoxels& ex = in.ex;
  const std::uint32_t own = in.component[ex.examined[j]];
  const bool strip = ex.candidate[own];
  const double marginFloor = in.parameters.margin;
  for (std::uint64_t k = ex.first[j]; k < ex.first[j + 1]; ++k)
  {
    const float* q = in.cloud.xyz() + 3 * std::size_t(ex.points[k]);
    const Eigen::Vector3d p(q[0], q[1], q[2]);
    const double ownDistance =
      ownFitted ? ownSurface.distance(p) : std::numeric_limits<double>::infinity();
    double best = std::numeric_limits<double>::infinity();
    std::size_t bestSurface = 0;
    s.distances.resize(s.surfaces.size());
    for (std::size_t i = 0; i < s.surfaces.size(); ++i)
    {
      const double d = s.distances[i] = s.surfaces[i].second.distance(p);
      if (d < best)
      {
        best = d;
        bestSurface = i;
      }
    }
    target[k] = own;
    if (strip)
    {
      StripChoices& choice = choices[in.stripFirst[j] + (k - ex.first[j])];
      for (std::size_t i = 0; i < s.surfaces.size(); ++i)
      {
        const float d = float(s.distances[i]);
        int at = kStripChoices;
        while (at > 0 && (choice[at - 1].superpoint == kNone || choice[at - 1].distance > d))
          --at;
        if (at == kStripChoices)
          continue;
        std::copy_backward(choice.begin() + at, choice.end() - 1, choice.end());
        choice[at].superpoint = s.surfaces[i].first;
        choice[at].distance = d;
        choice[at].explained =
          d <= std::max(marginFloor, kSpreadMargin * s.surfaces[i].second.spreadOnDemand());
      }
    }
    if (!(best + marginFloor < ownDistance))
      continue; // the spreads only widen the margin
    const double ownSpread =
      ownFitted ? ownSurface.spreadOnDemand() : std::numeric_limits<double>::infinity();
    const double margin = std::max(marginFloor,
      kSpreadMargin * std::min(ownSpread, s.surfaces[bestSurface].second.spreadOnDemand()));
    if (best + margin < ownDistance)
      target[k] = s.surfaces[bestSurface].first;
  }
}

/// The points of examined voxel j: each keeps its superpoint or goes to the nearest other
/// surface among the voxel's neighbours.
void decideVoxel(const PassInputs& in, DecideScratch& s, std::size_t j,
  std::vector<std::uint32_t>& target, std::vector<StripChoices>& choices)
{
  const ExaminedVoxels& ex = in.ex;
  const std::uint32_t v = ex.examined[j];
  const std::uint32_t own = in.component[v];
  // The voxel's own superpoint first: when every point lies within the margin of its surface,
  // no other surface can be closer by more than the margin.
  const auto settledOn = [&](const LocalSurface& surface)
  {
    for (std::uint64_t k = ex.first[j]; k < ex.first[j + 1]; ++k)
    {
      const float* q = in.cloud.xyz() + 3 * std::size_t(ex.points[k]);
      if (surface.distance(Eigen::Vector3d(q[0], q[1], q[2])) > in.parameters.margin)
        return false;
    }
    std::fill(target.begin() + ex.first[j], target.begin() + ex.first[j + 1], own);
    return true;
  };
  const bool strip = ex.candidate[own]; // every point needs the other surfaces
  if (!strip && in.planes.planar[own] && settledOn(in.planes.surface[own]))
    return;
  const std::size_t found =
    in.tree.knnSearch(&in.voxels.xyz[3 * std::size_t(v)], in.query, s.index.data(), s.dist.data());
  s.byComponent.clear();
  for (std::size_t q = 0; q < found; ++q)
    if (s.index[q] != v)
      s.byComponent.emplace_back(in.component[s.index[q]], s.index[q]);
  std::sort(s.byComponent.begin(), s.byComponent.end());
  s.tangentPositions.clear();
  s.tangentNormals.clear();
  bool ownFitted = in.planes.planar[own];
  LocalSurface ownSurface = in.planes.surface[own];
  if (!ownFitted)
  {
    for (std::size_t a = 0; a < s.byComponent.size();)
    {
      const std::size_t z = groupEnd(s, a);
      if (s.byComponent[a].first == own)
      {
        ownSurface = surfaceOf(in, s, a, z);
        ownFitted = true;
      }
      a = z;
    }
    if (!strip && ownFitted && settledOn(ownSurface))
      return;
  }
  s.surfaces.clear();
  for (std::size_t a = 0; a < s.byComponent.size();)
  {
    const std::size_t z = groupEnd(s, a);
    if (s.byComponent[a].first != own)
      s.surfaces.emplace_back(s.byComponent[a].first, surfaceOf(in, s, a, z));
    a = z;
  }
  choosePointTargets(in, s, j, ownFitted, ownSurface, target, choices);
}

/// Small superpoints that are strips along a contact are dissolved into the surfaces their
/// points lie on (dissolveStrips), within kStripExtent voxels of those superpoints' boxes.
std::size_t dissolveSmallStrips(const PassInputs& in, std::uint32_t componentCount,
  const std::vector<StripChoices>& choices, std::vector<std::uint32_t>& target)
{
  const VoxelSet& voxels = in.voxels;
  const std::uint32_t n = voxels.count;
  // Each superpoint's voxel bounding box (min xyz, max xyz), widened by kStripExtent voxels.
  std::vector<float> box(std::size_t(componentCount) * 6);
  for (std::uint32_t c = 0; c < componentCount; ++c)
    for (int a = 0; a < 3; ++a)
    {
      box[6 * std::size_t(c) + a] = std::numeric_limits<float>::max();
      box[6 * std::size_t(c) + 3 + a] = std::numeric_limits<float>::lowest();
    }
  for (std::uint32_t v = 0; v < n; ++v)
  {
    float* b = &box[6 * std::size_t(in.component[v])];
    for (int a = 0; a < 3; ++a)
    {
      b[a] = std::min(b[a], voxels.xyz[3 * std::size_t(v) + a]);
      b[3 + a] = std::max(b[3 + a], voxels.xyz[3 * std::size_t(v) + a]);
    }
  }
  const float widen = float(kStripExtent * voxels.voxelSize);
  const float* xyz = in.cloud.xyz();
  const auto within = [&](std::uint64_t k, std::uint32_t c)
  {
    const float* q = xyz + 3 * std::size_t(in.ex.points[k]);
    const float* b = &box[6 * std::size_t(c)];
    for (int a = 0; a < 3; ++a)
      if (q[a] < b[a] - widen || q[a] > b[3 + a] + widen)
        return false;
    return true;
  };
  return dissolveStrips(in.ex.examined, in.ex.first, in.component, componentCount,
    in.planes.voxelCount, in.ex.candidate, choices, in.stripFirst, kStripReach * voxels.voxelSize,
    within, target);
}

/// The voxels the moves will append, counted first so that each array grows once (exactly):
/// the arrays are as large as the cloud's voxels, and doubling them would raise the peak
/// memory. Within the capacity the voxel grid reserved (VoxelSet::capacityFor) nothing moves;
/// past it the arrays grow with that headroom again, for the next pass.
void reserveForSplits(const ExaminedVoxels& ex, const std::vector<std::uint32_t>& target,
  VoxelSet& voxels, std::vector<std::uint32_t>& component, bool histograms,
  ContactRefinementResult& result)
{
  std::size_t added = 0;
  std::vector<std::uint32_t> distinct;
  for (std::size_t j = 0; j < ex.examined.size(); ++j)
  {
    const auto begin = target.begin() + ex.first[j], end = target.begin() + ex.first[j + 1];
    if (std::all_of(begin, end, [&](std::uint32_t t) { return t == component[ex.examined[j]]; }))
      continue;
    distinct.assign(begin, end);
    std::sort(distinct.begin(), distinct.end());
    added += std::size_t(std::unique(distinct.begin(), distinct.end()) - distinct.begin()) - 1;
  }
  const std::size_t total = std::size_t(voxels.count) + added;
  const std::size_t capacity = VoxelSet::capacityFor(total);
  const auto grow = [&](auto& array, std::size_t perVoxel)
  {
    if (array.capacity() < total * perVoxel)
      array.reserve(capacity * perVoxel);
  };
  grow(voxels.pointCount, 1);
  grow(voxels.xyz, 3);
  grow(voxels.intensity, 1);
  grow(voxels.features, kVoxelFeatureCount);
  if (histograms)
    grow(voxels.labelHistogram, std::size_t(voxels.classCount + 1));
  grow(component, 1);
  result.splitFrom.reserve(result.splitFrom.size() + added);
}

/// Voxel v now holds exactly `pts`: its centroid, point count, label histogram and the points'
/// voxel follow.
void recountVoxel(const PointCloud& cloud, VoxelSet& voxels, std::uint32_t v,
  const std::uint32_t* pts, std::size_t count)
{
  const float* xyz = cloud.xyz();
  double sum[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < count; ++i)
    for (int a = 0; a < 3; ++a)
      sum[a] += xyz[3 * std::size_t(pts[i]) + a];
  for (int a = 0; a < 3; ++a)
    voxels.xyz[3 * std::size_t(v) + a] = float(sum[a] / double(count));
  voxels.pointCount[v] = std::uint32_t(count);
  if (cloud.hasLabels() && !voxels.labelHistogram.empty())
  {
    const int bins = voxels.classCount + 1;
    std::uint32_t* h = &voxels.labelHistogram[std::size_t(v) * bins];
    std::fill(h, h + bins, 0u);
    for (std::size_t i = 0; i < count; ++i)
      ++h[voxels.histogramBin(cloud.labels()[pts[i]])];
  }
  for (std::size_t i = 0; i < count; ++i)
    voxels.pointToVoxel[pts[i]] = v;
}

/// Examined voxel j's points grouped by the superpoint they go to: the voxel keeps the points
/// that stay (when none does, the largest group), each other group becomes a new voxel.
void splitVoxel(const PointCloud& cloud, VoxelSet& voxels, std::vector<std::uint32_t>& component,
  std::uint32_t v, std::vector<std::pair<std::uint32_t, std::uint32_t>>& groups,
  std::vector<std::uint32_t>& pts, std::vector<std::uint32_t>& changed,
  ContactRefinementResult& result)
{
  const std::uint32_t own = component[v];
  const bool histograms = cloud.hasLabels() && !voxels.labelHistogram.empty();
  const int bins = voxels.classCount + 1;
  std::sort(groups.begin(), groups.end());
  std::uint32_t keep = own;
  if (std::none_of(groups.begin(), groups.end(), [&](const auto& g) { return g.first == own; }))
  {
    std::size_t bestSize = 0;
    for (std::size_t a = 0; a < groups.size();)
    {
      std::size_t z = a;
      while (z < groups.size() && groups[z].first == groups[a].first)
        ++z;
      if (z - a > bestSize)
      {
        bestSize = z - a;
        keep = groups[a].first;
      }
      a = z;
    }
  }
  std::size_t pieces = 0;
  for (std::size_t a = 0; a < groups.size();)
  {
    std::size_t z = a;
    pts.clear();
    for (; z < groups.size() && groups[z].first == groups[a].first; ++z)
      pts.push_back(groups[z].second);
    const std::uint32_t c = groups[a].first;
    a = z;
    ++pieces;
    if (c == keep)
    {
      recountVoxel(cloud, voxels, v, pts.data(), pts.size());
      component[v] = c;
      continue;
    }
    const std::uint32_t nv = voxels.count++;
    voxels.pointCount.push_back(0);
    voxels.xyz.insert(voxels.xyz.end(), 3, 0.f);
    voxels.intensity.push_back(voxels.intensity[v]);
    for (int f = 0; f < kVoxelFeatureCount; ++f)
      voxels.features.push_back(voxels.features[std::size_t(v) * kVoxelFeatureCount + f]);
    if (histograms)
      voxels.labelHistogram.insert(voxels.labelHistogram.end(), bins, 0u);
    recountVoxel(cloud, voxels, nv, pts.data(), pts.size());
    component.push_back(c);
    result.splitFrom.push_back(v);
    changed.push_back(nv);
  }
  if (pieces > 1)
    ++result.stats.splitVoxels;
  else
    ++result.stats.movedVoxels;
}

/// Apply: the points that leave become new voxels, one per superpoint they go to.
void applyTargets(const PointCloud& cloud, VoxelSet& voxels, std::vector<std::uint32_t>& component,
  const ExaminedVoxels& ex, const std::vector<std::uint32_t>& target,
  std::vector<std::uint32_t>& changed, ContactRefinementResult& result)
{
  reserveForSplits(ex, target, voxels, component, cloud.hasLabels() && !voxels.labelHistogram.empty(),
    result);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> groups; // (superpoint, point)
  std::vector<std::uint32_t> pts;
  for (std::size_t j = 0; j < ex.examined.size(); ++j)
  {
    const std::uint32_t v = ex.examined[j];
    const std::uint32_t own = component[v];
    bool moved = false;
    for (std::uint64_t k = ex.first[j]; k < ex.first[j + 1]; ++k)
      moved = moved || target[k] != own;
    if (!moved)
      continue;
    changed.push_back(v);
    groups.clear();
    for (std::uint64_t k = ex.first[j]; k < ex.first[j + 1]; ++k)
    {
      groups.emplace_back(target[k], ex.points[k]);
      result.stats.movedPoints += target[k] != own;
    }
    splitVoxel(cloud, voxels, component, v, groups, pts, changed, result);
  }
}

/// Superpoints left without voxels are dropped.
void dropEmptySuperpoints(std::vector<std::uint32_t>& component, std::uint32_t& componentCount,
  ContactRefinementResult& result)
{
  std::vector<std::uint32_t> size(componentCount, 0);
  for (std::uint32_t c : component)
    ++size[c];
  std::vector<std::uint32_t> renumber(componentCount, kNone);
  std::uint32_t next = 0;
  for (std::uint32_t c = 0; c < componentCount; ++c)
    if (size[c])
      renumber[c] = next++;
  result.droppedSuperpoints += componentCount - next;
  if (next != componentCount)
  {
    for (std::uint32_t& c : component)
      c = renumber[c];
    componentCount = next;
  }
}

/// One pass over the border voxels of the graph's vertices (voxels split by an earlier pass
/// are not examined again), adding to `result`. With `near`, only voxels among the nearest
/// neighbours of those voxels are examined (a later pass: elsewhere nothing changed). The
/// voxels whose points changed superpoint, and the voxels split off, go to `changed`.
void refineOnce(const PointCloud& cloud, VoxelSet& voxels, const AdjacencyGraph& graph,
  std::vector<std::uint32_t>& component, std::uint32_t& componentCount,
  const ContactRefinementParameters& parameters, const std::vector<std::uint32_t>* near,
  std::vector<std::uint32_t>& changed, ContactRefinementResult& result, Progress* progress)
{
  const std::uint32_t n = voxels.count;
  const VoxelCloudAdaptor adaptor{ voxels.xyz.data(), n };
  const VoxelTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  const std::size_t query = std::min<std::size_t>(std::size_t(parameters.neighbours) + 1, n);

  std::vector<char> border = borderVoxels(graph, component, n);
  std::vector<char> nearChange =
    near ? markNearChanges(voxels, tree, query, *near, border, progress) : std::vector<char>();
  const SuperpointPlanes planes = superpointPlanes(voxels, graph, component, componentCount, progress);
  const ExaminedVoxels ex = selectExamined(voxels, component, componentCount, planes, parameters,
    std::move(border), near ? 2 : 1, std::move(nearChange), near != nullptr);
  result.stats.examinedVoxels = std::max(result.stats.examinedVoxels, ex.examined.size());
  if (ex.examined.empty())
    return;

  // Each examined point's superpoint (decided on the partition before the pass).
  PassInputs in{ cloud, voxels, component, parameters, tree, query, planes, ex, {} };
  in.stripFirst.assign(ex.examined.size() + 1, 0);
  for (std::size_t j = 0; j < ex.examined.size(); ++j)
    in.stripFirst[j + 1] =
      in.stripFirst[j] + (ex.candidate[component[ex.examined[j]]] ? ex.first[j + 1] - ex.first[j] : 0);
  std::vector<std::uint32_t> target(ex.points.size());
  std::vector<StripChoices> choices(in.stripFirst.back());
  tbb::enumerable_thread_specific<DecideScratch> scratch;
  parallelForBlocks(ex.examined.size(),
    [&](std::size_t b, std::size_t e)
    {
      throwIfCancelled(progress);
      DecideScratch& s = scratch.local();
      s.size(query);
      s.tangentPositions.reserve(query);
      s.tangentNormals.reserve(query);
      for (std::size_t j = b; j < e; ++j)
        decideVoxel(in, s, j, target, choices);
    },
    256);
  throwIfCancelled(progress);
  if (parameters.stripVoxels > 0)
    result.stats.dissolvedStrips += dissolveSmallStrips(in, componentCount, choices, target);
  applyTargets(cloud, voxels, component, ex, target, changed, result);
  dropEmptySuperpoints(component, componentCount, result);
}

} // namespace

ContactRefinementResult refineContacts(const PointCloud& cloud, VoxelSet& voxels,
  const AdjacencyGraph& graph, std::vector<std::uint32_t>& component,
  std::uint32_t& componentCount, const ContactRefinementParameters& parameters,
  Progress* progress)
{
  ContactRefinementResult result;
  if (voxels.count < 4 || componentCount < 2)
    return result;
  std::vector<std::uint32_t> changed, before;
  for (int pass = 0; pass < parameters.passes; ++pass)
  {
    before.swap(changed);
    changed.clear();
    refineOnce(cloud, voxels, graph, component, componentCount, parameters,
      pass == 0 ? nullptr : &before, changed, result, progress);
    if (changed.empty())
      break;
  }
  return result;
}

} // namespace trestle
