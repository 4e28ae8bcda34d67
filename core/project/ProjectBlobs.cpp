#include "core/project/ProjectBlobs.h"

#include "core/partition/PartitionFile.h"
#include "core/project/ProjectFile.h"
#include "core/util/Error.h"

#include <atomic>
#include <cstring>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace trestle
{
namespace
{
/// A file in the temporary folder that is removed when this goes out of scope.
class ScratchFile
{
public:
  ScratchFile()
  {
    static std::atomic<int> counter{ 0 };
    path_ =
      std::filesystem::temp_directory_path() / ("trestle-project-" + std::to_string(::getpid()) +
                                                "-" + std::to_string(counter++) + ".tpart");
  }
  ~ScratchFile()
  {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};
} // namespace

void storePartition(ProjectFile& project, const Partition& partition)
{
  ScratchFile scratch;
  writePartition(partition, scratch.path());
  std::ifstream in(scratch.path(), std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  if (!in.eof() && in.fail())
    throw FileError(scratch.path(), "cannot be read back");
  project.storeBlob(blob::kPartition, bytes.data(), bytes.size());
}

std::optional<Partition> loadPartition(const ProjectFile& project)
{
  const auto bytes = project.loadBlob(blob::kPartition);
  if (!bytes)
    return std::nullopt;
  ScratchFile scratch;
  {
    std::ofstream out(scratch.path(), std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes->data()),
              static_cast<std::streamsize>(bytes->size()));
    if (!out)
      throw FileError(scratch.path(), "cannot be written (is the temporary folder full?)");
  }
  try
  {
    return readPartition(scratch.path());
  }
  catch (const Error& e)
  {
    throw FileError(project.path(), std::string("its partition is unreadable: ") + e.what());
  }
}

void storeFloats(ProjectFile& project, const char* name, const std::vector<float>& values)
{
  project.storeBlob(name, values.data(), values.size() * sizeof(float));
}

std::optional<std::vector<float>> loadFloats(const ProjectFile& project, const char* name)
{
  const auto bytes = project.loadBlob(name);
  if (!bytes)
    return std::nullopt;
  if (bytes->size() % sizeof(float) != 0)
    throw FileError(project.path(), std::string("blob ") + name + " has a partial value");
  std::vector<float> values(bytes->size() / sizeof(float));
  std::memcpy(values.data(), bytes->data(), bytes->size());
  return values;
}

} // namespace trestle
