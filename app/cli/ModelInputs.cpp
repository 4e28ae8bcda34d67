#include "ModelInputs.h"

#include "TerminalProgress.h"

#include "core/io/CloudIO.h"
#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionFile.h"
#include "core/util/Error.h"

#include <filesystem>
#include <fstream>

namespace trestle::cli
{

std::vector<std::string> expandCloudList(const std::vector<std::string>& arguments)
{
  std::vector<std::string> out;
  for (const std::string& a : arguments)
  {
    const std::filesystem::path path(a);
    const std::string ext = path.extension().string();
    if (ext != ".txt" && ext != ".lst")
    {
      out.push_back(a);
      continue;
    }
    std::ifstream in(path);
    if (!in)
      throw FileError(path, "cannot be read (a list of clouds, one per line)");
    std::string line;
    while (std::getline(in, line))
    {
      const auto first = line.find_first_not_of(" \t\r");
      if (first == std::string::npos || line[first] == '#')
        continue;
      const auto last = line.find_last_not_of(" \t\r");
      std::filesystem::path entry = line.substr(first, last - first + 1);
      if (entry.is_relative())
        entry = path.parent_path() / entry;
      out.push_back(entry.string());
    }
  }
  return out;
}

Partition partitionFor(const std::string& file, const PartitionParameters& parameters,
  bool quiet, PointCloud* cloudOut)
{
  TerminalProgress progress(quiet);
  if (isPartitionFile(file))
  {
    progress.setStage("Reading " + file);
    Partition p = readPartition(file, &progress);
    progress.finish();
    return p;
  }
  progress.setStage("Reading " + file);
  ProgressSpan readPart(&progress, 0.0, 0.15), computePart(&progress, 0.15, 1.0);
  PointCloud cloud = readCloud(file, {}, &readPart);
  if (cloud.empty())
    throw FileError(file, "holds no points");
  progress.setStage("Partitioning " + file);
  Partition p = computePartition(cloud, parameters, &computePart);
  progress.finish();
  if (cloudOut)
    *cloudOut = std::move(cloud);
  return p;
}

} // namespace trestle::cli
