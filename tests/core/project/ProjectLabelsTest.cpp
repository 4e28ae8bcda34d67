// readProjectCloud: a project's cloud with its base labels and its applied edits replayed (the
// undone ones not), the moved-cloud and changed-cloud cases.
#include "core/labels/LabelEdit.h"
#include "core/project/ProjectBlobs.h"
#include "core/project/ProjectFile.h"
#include "core/project/ProjectLabels.h"
#include "core/util/Error.h"

#include <fstream>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace trestle;
namespace fs = std::filesystem;

namespace
{
class ProjectLabelsTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() /
      ("trestle-project-labels-" + std::to_string(::getpid()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cloudFile_ = dir_ / "cloud.xyz";
    std::ofstream(cloudFile_) << "0 0 0\n1 1 1\n2 2 2\n3 3 3\n";
    auto project = ProjectFile::create(dir_ / "p.trestle", referenceCloud(cloudFile_, 4));
    const std::vector<std::uint8_t> base{ 0, 0, 1, 255 };
    project.storeBlob(blob::kBaseLabels, base.data(), base.size());
    LabelEdit paint{ 1, 3, 1, { 0, 3 }, { 0, 255 } };  // points 0 and 3 -> parapet
    LabelEdit second{ 2, 2, 1, { 1 }, { 0 } };         // point 1 -> superstructure, then undone
    project.recordApplied(paint);
    project.recordApplied(second);
    project.recordUndone(2);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_, cloudFile_;
};
} // namespace

TEST_F(ProjectLabelsTest, BaseLabelsWithTheAppliedEditsOnly)
{
  const PointCloud cloud = readProjectCloud(dir_ / "p.trestle");
  ASSERT_EQ(cloud.size(), 4u);
  ASSERT_TRUE(cloud.hasLabels());
  EXPECT_EQ(std::vector<std::uint8_t>(cloud.labels(), cloud.labels() + 4),
    (std::vector<std::uint8_t>{ 3, 0, 1, 3 }));
}

TEST_F(ProjectLabelsTest, AMovedCloudIsNamedAChangedOneRefused)
{
  fs::rename(cloudFile_, dir_ / "moved.xyz");
  EXPECT_THROW(readProjectCloud(dir_ / "p.trestle"), FileError);
  const PointCloud cloud = readProjectCloud(dir_ / "p.trestle", dir_ / "moved.xyz");
  EXPECT_EQ(cloud.labels()[0], 3);
  std::ofstream(cloudFile_) << "0 0 0\n1 1 1\n2 2 2\n3 3 4\n"; // back, but another cloud
  try
  {
    readProjectCloud(dir_ / "p.trestle");
    ADD_FAILURE() << "a changed cloud must be refused";
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("changed"), std::string::npos) << e.what();
  }
  std::ofstream(dir_ / "short.xyz") << "0 0 0\n1 1 1\n";
  EXPECT_THROW(readProjectCloud(dir_ / "p.trestle", dir_ / "short.xyz"), FileError);
}
