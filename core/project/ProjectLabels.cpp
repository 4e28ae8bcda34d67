#include "core/project/ProjectLabels.h"

#include "core/io/CloudIO.h"
#include "core/labels/LabelEdit.h"
#include "core/project/ProjectBlobs.h"
#include "core/project/ProjectFile.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <cstring>

namespace trestle
{

PointCloud readProjectCloud(const std::filesystem::path& projectFile,
  const std::filesystem::path& cloudFile, Progress* progress)
{
  const ProjectFile project = ProjectFile::open(projectFile);
  const CloudReference& reference = project.cloud();
  const std::filesystem::path source = cloudFile.empty() ? reference.path : cloudFile;
  if (cloudFile.empty())
    switch (checkCloud(reference))
    {
      case CloudStatus::Unchanged:
        break;
      case CloudStatus::Missing:
        throw FileError(projectFile, "its cloud " + reference.path.string() +
            " is missing; give the cloud's new place");
      case CloudStatus::Changed:
        throw FileError(projectFile, "its cloud " + reference.path.string() +
            " changed since the project was made (size or checksum)");
    }
  ProgressSpan reading(progress, 0.0, 0.8);
  PointCloud cloud = readCloud(source, {}, &reading);
  if (cloud.size() != reference.pointCount)
    throw FileError(source, "has " + std::to_string(cloud.size()) + " points; the project " +
        projectFile.filename().string() + " was made for " + std::to_string(reference.pointCount));
  cloud.ensureLabels();
  if (auto base = project.loadBlob(blob::kBaseLabels))
  {
    if (base->size() != cloud.size())
      throw FileError(projectFile, "its labels are for another number of points");
    std::memcpy(cloud.labels(), base->data(), base->size());
  }
  auto [edits, applied] = project.loadHistory();
  for (std::size_t k = 0; k < applied; ++k)
    if (!edits[k].points.empty() && edits[k].points.back() >= cloud.size())
      throw FileError(projectFile, "edit " + std::to_string(edits[k].id) +
          " names points the cloud does not have");
  replayHistory(cloud.labels(), cloud.size(), edits, applied);
  reportProgress(progress, 1.0);
  return cloud;
}

} // namespace trestle
