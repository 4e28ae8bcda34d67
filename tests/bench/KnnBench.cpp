// trestle-bench knn: the k-nearest-neighbour search the partition runs on voxel centroids
// (issue 3: "nanoflann or PCL, chosen by benchmark"), both ways on the same voxels of a
// generated bridge: nanoflann (what core/geometry uses) and PCL's KdTreeFLANN. Build time and
// the time of one k = 26 query per voxel on all cores, medians of --repeats runs.

#include "BenchCommand.h"
#include "BenchUtil.h"

#include "../core/partition/SyntheticScenes.h"
#include "core/geometry/VoxelGrid.h"
#include "core/geometry/VoxelTree.h"
#include "core/util/Parallel.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>
#include <tbb/enumerable_thread_specific.h>

#include <atomic>
#include <cstdio>
#include <memory>

namespace trestle::bench
{
namespace
{

class KnnBench final : public BenchCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("--points", points_, "Points of the generated bridge (default 5e6; quick 4e5)");
    app.add_option("--k", k_, "Neighbours per query, the voxel itself included");
  }

  int run(const BenchContext& context) override
  {
    const double points = points_ > 0 ? points_ : (context.quick ? 4e5 : 5e6);
    const PointCloud cloud = scenes::bridgeScene(std::size_t(points), context.quick ? 200 : 800);
    const VoxelSet voxels = voxelize(cloud, 0.05);
    const std::size_t n = voxels.count, k = std::size_t(k_);
    report("knn.voxels", double(n), "voxels");
    const int repeats = context.quick ? 1 : std::max(1, std::min(context.repeats, 3));

    // One query per voxel on all cores, median of `repeats`; `check` gets the neighbours found.
    // Scratch is the per-thread result storage, search(scratch, v) one query.
    auto timeQueries = [&](auto scratchType, auto search, std::uint64_t& check)
    {
      tbb::enumerable_thread_specific<decltype(scratchType)> scratch;
      std::atomic<std::uint64_t> found{ 0 };
      const double seconds = medianSeconds(repeats,
        [&]
        {
          found = 0;
          parallelForBlocks(n,
            [&](std::size_t b, std::size_t e)
            {
              auto& local = scratch.local();
              std::uint64_t sum = 0;
              for (std::size_t v = b; v < e; ++v)
                sum += search(local, v);
              found += sum;
            });
        });
      check = found;
      return seconds;
    };
    std::uint64_t checkA = 0, checkB = 0;

    // nanoflann: the adaptor reads the centroids in place.
    const VoxelCloudAdaptor adaptor{ voxels.xyz.data(), n };
    std::unique_ptr<VoxelTree> tree;
    const double nanoBuild = medianSeconds(repeats,
      [&] { tree = std::make_unique<VoxelTree>(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)); });
    using NanoScratch = std::pair<std::vector<std::uint32_t>, std::vector<float>>;
    const double nanoQuery = timeQueries(NanoScratch{},
      [&](NanoScratch& r, std::size_t v)
      {
        r.first.resize(k);
        r.second.resize(k);
        return std::uint64_t(tree->knnSearch(&voxels.xyz[3 * v], k, r.first.data(), r.second.data()));
      },
      checkA);

    // PCL: its own copy of the points (pcl::PointCloud<PointXYZ>), FLANN underneath.
    auto pclCloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pclCloud->resize(n);
    for (std::size_t v = 0; v < n; ++v)
      (*pclCloud)[v] = pcl::PointXYZ(voxels.xyz[3 * v], voxels.xyz[3 * v + 1], voxels.xyz[3 * v + 2]);
    pcl::KdTreeFLANN<pcl::PointXYZ> flann(false); // unsorted, as nanoflann's result set is sorted anyway
    const double pclBuild = medianSeconds(repeats, [&] { flann.setInputCloud(pclCloud); });
    using PclScratch = std::pair<pcl::Indices, std::vector<float>>;
    const double pclQuery = timeQueries(PclScratch{},
      [&](PclScratch& r, std::size_t v)
      { return std::uint64_t(flann.nearestKSearch((*pclCloud)[v], int(k), r.first, r.second)); },
      checkB);
    report("knn.nanoflann.build", nanoBuild, "s");
    report("knn.nanoflann.query_all", nanoQuery, "s");
    report("knn.pcl_flann.build", pclBuild, "s");
    report("knn.pcl_flann.query_all", pclQuery, "s");
    report("knn.pcl_over_nanoflann", (pclBuild + pclQuery) / (nanoBuild + nanoQuery), "");
    if (checkA != checkB)
    {
      std::printf("# error: the two searches returned %llu and %llu neighbours\n",
        static_cast<unsigned long long>(checkA), static_cast<unsigned long long>(checkB));
      return 1;
    }
    return 0;
  }

private:
  double points_ = 0;
  int k_ = 26;
};

} // namespace

TRESTLE_REGISTER_BENCH(KnnBench, "knn", 45,
  "k-NN on voxel centroids: nanoflann (used) against PCL's KdTreeFLANN, same voxels");

} // namespace trestle::bench
