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

    // nanoflann: the adaptor reads the centroids in place.
    std::atomic<std::uint64_t> checkA{ 0 }, checkB{ 0 };
    const VoxelCloudAdaptor adaptor{ voxels.xyz.data(), n };
    std::unique_ptr<VoxelTree> tree;
    const double nanoBuild = medianSeconds(repeats,
      [&] { tree = std::make_unique<VoxelTree>(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16)); });
    tbb::enumerable_thread_specific<std::pair<std::vector<std::uint32_t>, std::vector<float>>> nanoScratch;
    const double nanoQuery = medianSeconds(repeats,
      [&]
      {
        checkA = 0;
        parallelForBlocks(n,
          [&](std::size_t b, std::size_t e)
          {
            auto& [index, dist] = nanoScratch.local();
            index.resize(k);
            dist.resize(k);
            std::uint64_t sum = 0;
            for (std::size_t v = b; v < e; ++v)
              sum += tree->knnSearch(&voxels.xyz[3 * v], k, index.data(), dist.data());
            checkA += sum;
          });
      });

    // PCL: its own copy of the points (pcl::PointCloud<PointXYZ>), FLANN underneath.
    auto pclCloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pclCloud->resize(n);
    for (std::size_t v = 0; v < n; ++v)
      (*pclCloud)[v] = pcl::PointXYZ(voxels.xyz[3 * v], voxels.xyz[3 * v + 1], voxels.xyz[3 * v + 2]);
    pcl::KdTreeFLANN<pcl::PointXYZ> flann(false); // unsorted, as nanoflann's result set is sorted anyway
    const double pclBuild = medianSeconds(repeats, [&] { flann.setInputCloud(pclCloud); });
    tbb::enumerable_thread_specific<std::pair<pcl::Indices, std::vector<float>>> pclScratch;
    const double pclQuery = medianSeconds(repeats,
      [&]
      {
        checkB = 0;
        parallelForBlocks(n,
          [&](std::size_t b, std::size_t e)
          {
            auto& [index, dist] = pclScratch.local();
            std::uint64_t sum = 0;
            for (std::size_t v = b; v < e; ++v)
              sum += std::uint64_t(flann.nearestKSearch((*pclCloud)[v], int(k), index, dist));
            checkB += sum;
          });
      });
    report("knn.nanoflann.build", nanoBuild, "s");
    report("knn.nanoflann.query_all", nanoQuery, "s");
    report("knn.pcl_flann.build", pclBuild, "s");
    report("knn.pcl_flann.query_all", pclQuery, "s");
    report("knn.pcl_over_nanoflann", (pclBuild + pclQuery) / (nanoBuild + nanoQuery), "");
    if (checkA != checkB)
    {
      std::printf("# error: the two searches returned %llu and %llu neighbours\n",
        static_cast<unsigned long long>(checkA.load()), static_cast<unsigned long long>(checkB.load()));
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
