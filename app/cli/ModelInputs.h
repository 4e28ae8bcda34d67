#pragma once
// What trestle-cli train and infer share: expanding cloud lists and getting the partition of a
// cloud (read from a .tpart file, or computed from the cloud).

#include "core/partition/Partition.h"

#include <string>
#include <vector>

namespace trestle
{
class PointCloud;
}

namespace trestle::cli
{

/// Each argument is a cloud or partition file, or a .txt/.lst list of them (one per line, '#'
/// comments, paths relative to the list's folder). Throws FileError for an unreadable list.
std::vector<std::string> expandCloudList(const std::vector<std::string>& arguments);

/// The partition of `file`: read when it is a partition file, else computed from the cloud
/// (which is returned in `cloud` when not null). Throws Error / FileError.
Partition partitionFor(const std::string& file, const PartitionParameters& parameters,
  bool quiet, PointCloud* cloud = nullptr);

} // namespace trestle::cli
