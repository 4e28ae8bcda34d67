#include "core/geometry/VoxelFeatures.h"

#include "core/geometry/VoxelTree.h"
#include "core/util/Error.h"
#include "core/util/Parallel.h"
#include "core/util/Progress.h"

#include <Eigen/Eigenvalues>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cmath>

namespace trestle
{
namespace
{

/// Sum of the outer products of the neighbours' offsets from their mean (the covariance times
/// `found`).
Eigen::Matrix3d scatterMatrix(const float* xyz, const std::uint32_t* nbr, std::size_t found)
{
  double mean[3] = { 0, 0, 0 };
  for (std::size_t j = 0; j < found; ++j)
    for (int a = 0; a < 3; ++a)
      mean[a] += xyz[3 * std::size_t(nbr[j]) + a];
  for (double& m : mean)
    m /= double(found);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t j = 0; j < found; ++j)
  {
    const float* p = xyz + 3 * std::size_t(nbr[j]);
    const Eigen::Vector3d d(p[0] - mean[0], p[1] - mean[1], p[2] - mean[2]);
    cov.noalias() += d * d.transpose();
  }
  return cov;
}

constexpr std::size_t kPlaneCandidates = 8;
constexpr double kMinInlierTolerance = 0.2; ///< voxel sizes
constexpr std::size_t kMinInliers = 6;

/// Inlier neighbourhoods (VoxelFeatures.h): of index[0, count) (index[0] the voxel itself),
/// the ones within `tolerance` of the plane through the voxel and two of its 8 nearest that the
/// most of them lie on. Returns false, leaving `inliers` alone, when the features of all of them
/// stand: every neighbour lies within the tolerance of the plane through the voxel normal to
/// `pcaNormal` (the all-neighbour PCA; the case of most voxels, away from contacts and edges),
/// or the best plane has fewer than kMinInliers or has them all. `offsets` is scratch.
bool ownSurfaceInliers(const float* xyz, const std::uint32_t* index, std::size_t count,
  const Eigen::Vector3f& pcaNormal, float tolerance, std::vector<Eigen::Vector3f>& offsets,
  std::vector<std::uint32_t>& inliers)
{
  if (count < kMinInliers)
    return false;
  offsets.resize(count);
  const Eigen::Map<const Eigen::Vector3f> p0(xyz + 3 * std::size_t(index[0]));
  for (std::size_t q = 0; q < count; ++q)
    offsets[q] = Eigen::Map<const Eigen::Vector3f>(xyz + 3 * std::size_t(index[q])) - p0;
  const auto within = [&](const Eigen::Vector3f& normal)
  {
    std::size_t n = 0;
    for (const Eigen::Vector3f& d : offsets)
      n += std::abs(d.dot(normal)) <= tolerance;
    return n;
  };
  if (within(pcaNormal) == count)
    return false;
  const std::size_t candidates = std::min(count, kPlaneCandidates + 1);
  std::size_t best = 0;
  Eigen::Vector3f bestNormal = pcaNormal;
  for (std::size_t a = 1; a < candidates; ++a)
    for (std::size_t c = a + 1; c < candidates; ++c)
    {
      Eigen::Vector3f normal = offsets[a].cross(offsets[c]);
      const float length = normal.norm();
      if (!(length > 1e-3f * offsets[a].norm() * offsets[c].norm()) || !(length > 1e-12f))
        continue; // nearly collinear
      normal /= length;
      const std::size_t n = within(normal);
      if (n > best)
      {
        best = n;
        bestNormal = normal;
      }
    }
  if (best < kMinInliers || best == count)
    return false;
  inliers.clear();
  for (std::size_t q = 0; q < count; ++q)
    if (std::abs(offsets[q].dot(bestNormal)) <= tolerance)
      inliers.push_back(index[q]);
  return true;
}

void shapeFeatures(const float* xyz, const std::uint32_t* nbr, std::size_t found, float* out)
{
  Eigen::Matrix3d cov = scatterMatrix(xyz, nbr, found);
  cov /= double(found);
  float* f = out;
  f[int(VoxelFeature::NormalX)] = 0;
  f[int(VoxelFeature::NormalY)] = 0;
  f[int(VoxelFeature::NormalZ)] = 1;
  f[int(VoxelFeature::Linearity)] = f[int(VoxelFeature::Planarity)] = 0;
  f[int(VoxelFeature::Scattering)] = f[int(VoxelFeature::Verticality)] = 0;
  const double scale = cov.trace();
  if (!(scale > 1e-14))
    return;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov / scale);
  const Eigen::Vector3d ev = solver.eigenvalues().cwiseMax(0.0); // ascending
  const double s1 = std::sqrt(ev[2]), s2 = std::sqrt(ev[1]), s3 = std::sqrt(ev[0]);
  if (!(s1 > 1e-9))
    return;
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  const Eigen::Vector3d principal = solver.eigenvectors().col(2);
  if (normal.z() < 0 || (normal.z() == 0 && normal.x() < 0))
    normal = -normal;
  const double linearity = (s1 - s2) / s1;
  f[int(VoxelFeature::Linearity)] = float(linearity);
  f[int(VoxelFeature::Planarity)] = float((s2 - s3) / s1);
  f[int(VoxelFeature::Scattering)] = float(s3 / s1);
  f[int(VoxelFeature::Verticality)] =
    float(linearity * std::abs(principal.z()) + (1 - linearity) * (1 - std::abs(normal.z())));
  f[int(VoxelFeature::NormalX)] = float(normal.x());
  f[int(VoxelFeature::NormalY)] = float(normal.y());
  f[int(VoxelFeature::NormalZ)] = float(normal.z());
}

/// The normal of a small neighbourhood, quantised to int8 (x127); (0, 0, 127) when undefined.
void quantisedNormal(const float* xyz, const std::uint32_t* nbr, std::size_t found, std::int8_t* out)
{
  out[0] = out[1] = 0;
  out[2] = 127;
  if (found < 3)
    return;
  Eigen::Matrix3d cov = scatterMatrix(xyz, nbr, found);
  const double scale = cov.trace();
  if (!(scale > 1e-14))
    return;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(cov / scale);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0);
  for (int a = 0; a < 3; ++a)
    out[a] = static_cast<std::int8_t>(std::lround(std::clamp(normal[a], -1.0, 1.0) * 127));
}

} // namespace

namespace
{

/// estimateSurfaceNoise on a k-d tree of the voxels already built.
double surfaceNoise(const VoxelSet& voxels, const VoxelTree& tree, int knn)
{
  const std::size_t n = voxels.count;
  if (n < kMinInliers)
    return 0;
  const std::size_t k = std::min<std::size_t>(std::size_t(std::max(knn, 2)), n - 1) + 1;
  constexpr std::size_t kSamples = 20000;
  const std::size_t step = std::max<std::size_t>(1, n / kSamples);
  const std::size_t samples = (n + step - 1) / step;
  std::vector<double> thickness(samples, -1);
  tbb::enumerable_thread_specific<VoxelNeighbours> scratch;
  parallelForBlocks(samples,
    [&](std::size_t b, std::size_t e)
    {
      VoxelNeighbours& s = scratch.local();
      s.size(k);
      for (std::size_t j = b; j < e; ++j)
      {
        const std::size_t found =
          tree.knnSearch(&voxels.xyz[3 * j * step], k, s.index.data(), s.dist.data());
        if (found < kMinInliers)
          continue;
        const Eigen::Matrix3d cov = scatterMatrix(voxels.xyz.data(), s.index.data(), found) /
          double(found);
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
        solver.computeDirect(cov, Eigen::EigenvaluesOnly);
        thickness[j] = std::sqrt(std::max(solver.eigenvalues()[0], 0.0));
      }
    },
    256);
  thickness.erase(std::remove(thickness.begin(), thickness.end(), -1.0), thickness.end());
  if (thickness.empty())
    return 0;
  std::nth_element(thickness.begin(), thickness.begin() + thickness.size() / 2, thickness.end());
  return thickness[thickness.size() / 2];
}

} // namespace

double estimateSurfaceNoise(const VoxelSet& voxels, int knn)
{
  if (voxels.count < kMinInliers)
    return 0;
  const VoxelCloudAdaptor adaptor{ voxels.xyz.data(), voxels.count };
  const VoxelTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  return surfaceNoise(voxels, tree, knn);
}

namespace
{

/// The voxel's shape features from its knn nearest (with inliersOnly, from the inliers of its
/// own plane within `tolerance`), its small-neighbourhood normal, and its first adjK
/// neighbours for the adjacency graph (itself excluded).
void neighbourhoodFeatures(VoxelSet& voxels, const VoxelTree& tree, std::size_t knn,
  std::size_t adjK, std::size_t fineK, bool inliersOnly, float tolerance,
  std::vector<std::uint32_t>& nearest, std::vector<std::int8_t>& fineNormal, Progress* progress)
{
  const std::size_t n = voxels.count;
  const float* xyz = voxels.xyz.data();
  const std::size_t query = std::max(knn, adjK) + 1; // the voxel itself comes back first
  struct Scratch : VoxelNeighbours
  {
    std::vector<std::uint32_t> inliers;
    std::vector<Eigen::Vector3f> offsets;
  };
  tbb::enumerable_thread_specific<Scratch> scratch;
  std::atomic<std::size_t> done{ 0 };
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      Scratch& s = scratch.local();
      s.size(query);
      for (std::size_t v = b; v < e; ++v)
      {
        std::size_t found = tree.knnSearch(xyz + 3 * v, query, s.index.data(), s.dist.data());
        // With many identical positions the voxel itself may be missing or not first.
        auto self = std::find(s.index.begin(), s.index.begin() + found, v);
        if (self == s.index.begin() + found)
        {
          if (found == query)
            --found;
          s.index[found++] = static_cast<std::uint32_t>(v);
          self = s.index.begin() + found - 1;
        }
        std::iter_swap(self, s.index.begin());
        const std::size_t used = std::max<std::size_t>(found, 1);
        const std::size_t count = std::min(used, knn + 1);
        float* features = &voxels.features[v * kVoxelFeatureCount];
        shapeFeatures(xyz, s.index.data(), count, features);
        if (inliersOnly)
        {
          const Eigen::Vector3f pcaNormal(features[int(VoxelFeature::NormalX)],
            features[int(VoxelFeature::NormalY)], features[int(VoxelFeature::NormalZ)]);
          if (ownSurfaceInliers(xyz, s.index.data(), count, pcaNormal, tolerance, s.offsets, s.inliers))
            shapeFeatures(xyz, s.inliers.data(), s.inliers.size(), features);
        }
        if (!fineNormal.empty())
          quantisedNormal(xyz, s.index.data(), std::min(used, fineK + 1), &fineNormal[3 * v]);
        if (!nearest.empty())
          for (std::size_t j = 0; j < adjK; ++j)
            nearest[v * adjK + j] = j + 1 < used ? s.index[j + 1] : s.index[used > 1 ? 1 : 0];
      }
      const std::size_t total = done.fetch_add(e - b) + (e - b);
      if (progress)
        reportProgress(progress, 0.15 + 0.6 * double(total) / double(n));
    },
    1 << 12);
}

/// The graph's edges from each voxel's adjK nearest. Symmetrised: edge {u, v} is stored under
/// min(u, v). u keeps its own neighbours v > u; a neighbour w < u is added to w's list unless u
/// is already among w's own neighbours. Duplicate neighbours (from identical positions) count
/// once.
void symmetricEdges(std::size_t n, std::size_t adjK, const std::vector<std::uint32_t>& nearest,
  AdjacencyGraph& graph)
{
  graph.vertexCount = static_cast<std::uint32_t>(n);
  graph.offsets.assign(n + 1, 0);
  auto ownsEdge = [&](std::size_t w, std::uint32_t u)
  {
    const std::uint32_t* list = &nearest[w * adjK];
    return std::find(list, list + adjK, u) != list + adjK;
  };
  auto repeated = [&](std::size_t u, std::size_t j)
  {
    const std::uint32_t* list = &nearest[u * adjK];
    return std::find(list, list + j, list[j]) != list + j;
  };
  std::vector<std::atomic<std::uint32_t>> extra(n);
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t u = b; u < e; ++u)
      {
        std::uint32_t own = 0;
        for (std::size_t j = 0; j < adjK; ++j)
        {
          const std::uint32_t v = nearest[u * adjK + j];
          if (repeated(u, j))
            continue;
          if (v > u)
            ++own;
          else if (v < u && !ownsEdge(v, static_cast<std::uint32_t>(u)))
            extra[v].fetch_add(1, std::memory_order_relaxed);
        }
        graph.offsets[u + 1] = own;
      }
    });
  for (std::size_t u = 0; u < n; ++u)
    graph.offsets[u + 1] += graph.offsets[u] + extra[u].load(std::memory_order_relaxed);
  decltype(extra)().swap(extra);
  const std::size_t edges = graph.offsets[n];
  graph.targets.resize(edges);
  graph.weights.resize(edges);
  std::vector<std::atomic<std::uint64_t>> cursor(n);
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t u = b; u < e; ++u)
        cursor[u].store(graph.offsets[u], std::memory_order_relaxed);
    });
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t u = b; u < e; ++u)
        for (std::size_t j = 0; j < adjK; ++j)
        {
          const std::uint32_t v = nearest[u * adjK + j];
          if (repeated(u, j))
            continue;
          if (v > u)
            graph.targets[cursor[u].fetch_add(1, std::memory_order_relaxed)] = v;
          else if (v < u && !ownsEdge(v, static_cast<std::uint32_t>(u)))
            graph.targets[cursor[v].fetch_add(1, std::memory_order_relaxed)] =
              static_cast<std::uint32_t>(u);
        }
    });
}

/// Sorted lists make the graph independent of thread timing; then the weights:
/// 1 / (1 + d / mean d), times the crease factor of the two voxels' small-neighbourhood normals.
void edgeWeights(const float* xyz, std::size_t n, const std::vector<std::int8_t>& fineNormal,
  double creaseFloor, AdjacencyGraph& graph)
{
  const double totalLength = tbb::parallel_reduce(
    tbb::blocked_range<std::size_t>(0, n, 1 << 14), 0.0,
    [&](const tbb::blocked_range<std::size_t>& r, double sum)
    {
      for (std::size_t u = r.begin(); u < r.end(); ++u)
      {
        std::sort(graph.targets.begin() + graph.offsets[u], graph.targets.begin() + graph.offsets[u + 1]);
        for (std::uint64_t k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k)
        {
          const std::size_t v = graph.targets[k];
          double d2 = 0;
          for (int a = 0; a < 3; ++a)
          {
            const double d = double(xyz[3 * u + a]) - xyz[3 * v + a];
            d2 += d * d;
          }
          graph.weights[k] = float(std::sqrt(d2));
          sum += graph.weights[k];
        }
      }
      return sum;
    },
    std::plus<double>());
  const std::size_t edges = graph.offsets[n];
  graph.meanDistance = edges ? totalLength / double(edges) : 0.0;
  const double inv = graph.meanDistance > 0 ? 1.0 / graph.meanDistance : 0.0;
  const double floor = std::clamp(creaseFloor, 0.0, 1.0);
  parallelForBlocks(n,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t u = b; u < e; ++u)
        for (std::uint64_t k = graph.offsets[u]; k < graph.offsets[u + 1]; ++k)
        {
          double w = 1.0 / (1.0 + graph.weights[k] * inv);
          if (!fineNormal.empty())
          {
            const std::int8_t* a = &fineNormal[3 * u];
            const std::int8_t* c = &fineNormal[3 * std::size_t(graph.targets[k])];
            const double dot =
              std::abs(double(a[0]) * c[0] + double(a[1]) * c[1] + double(a[2]) * c[2]) /
              (127.0 * 127.0);
            w *= floor + (1 - floor) * std::min(1.0, dot) * std::min(1.0, dot);
          }
          graph.weights[k] = float(w);
        }
    },
    1 << 12);
}

} // namespace

void computeVoxelFeatures(VoxelSet& voxels, const VoxelFeatureParameters& parameters,
  AdjacencyGraph* graph, Progress* progress, std::vector<float>* fineVerticality)
{
  const std::size_t n = voxels.count;
  if (n == 0)
    throw Error("no voxels to compute features on");
  if (parameters.knn < 1 || parameters.adjacencyK < 1)
    throw Error("the neighbour counts (knn, adjacency k) must be at least 1");
  voxels.features.reserve(VoxelSet::capacityFor(n) * kVoxelFeatureCount);
  voxels.features.resize(n * kVoxelFeatureCount); // every entry is written below
  const float* xyz = voxels.xyz.data();

  const std::size_t knn = std::min<std::size_t>(parameters.knn, n - 1);
  const std::size_t adjK = std::min<std::size_t>(parameters.adjacencyK, n - 1);

  VoxelCloudAdaptor adaptor{ xyz, n };
  VoxelTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  reportProgress(progress, 0.15);

  // The first adjK neighbours of each voxel (itself excluded), for the adjacency graph.
  std::vector<std::uint32_t> nearest(graph ? n * adjK : 0);
  // Normals of small neighbourhoods (the voxel and its creaseK nearest), for the crease factor
  // of the edge weights: near a contact they still belong to one surface, where the knn-PCA
  // normals blend both.
  const std::size_t fineK = std::min<std::size_t>(std::max(parameters.creaseK, 0), knn);
  std::vector<std::int8_t> fineNormal((graph || fineVerticality) && fineK >= 2 ? 3 * n : 0);
  if (!(parameters.inlierNoiseFactor >= 0) || !std::isfinite(parameters.inlierNoiseFactor))
    throw Error("the inlier noise factor must be a number >= 0");
  const bool inliersOnly = parameters.inlierNoiseFactor > 0;
  const float tolerance = inliersOnly
    ? float(std::max(kMinInlierTolerance * voxels.voxelSize,
        parameters.inlierNoiseFactor * surfaceNoise(voxels, tree, parameters.knn)))
    : 0.f;
  neighbourhoodFeatures(voxels, tree, knn, adjK, fineK, inliersOnly, tolerance, nearest,
    fineNormal, progress);

  // Elevation above the terrain model.
  {
    GroundModel ground(xyz, n, parameters.ground);
    parallelForBlocks(n,
      [&](std::size_t b, std::size_t e)
      {
        for (std::size_t v = b; v < e; ++v)
          voxels.features[v * kVoxelFeatureCount + int(VoxelFeature::Elevation)] =
            xyz[3 * v + 2] - ground.heightAt(xyz[3 * v], xyz[3 * v + 1]);
      });
  }
  if (fineVerticality)
  {
    fineVerticality->assign(n, 0.f);
    if (!fineNormal.empty())
      parallelForBlocks(n,
        [&](std::size_t b, std::size_t e)
        {
          for (std::size_t v = b; v < e; ++v)
            (*fineVerticality)[v] = 1.f - float(std::abs(fineNormal[3 * v + 2])) / 127.f;
        });
  }
  reportProgress(progress, 0.8);
  if (!graph)
    return;
  symmetricEdges(n, adjK, nearest, *graph);
  std::vector<std::uint32_t>().swap(nearest);
  throwIfCancelled(progress);
  edgeWeights(xyz, n, fineNormal, parameters.creaseFloor, *graph);
  reportProgress(progress, 1.0);
}

} // namespace trestle
