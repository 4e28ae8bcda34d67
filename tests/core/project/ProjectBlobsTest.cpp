// A whole history written at once (Save As) reads back like one journaled edit by edit, and the
// partition and float blobs survive a round trip, corrupted ones are refused.

#include "core/project/ProjectBlobs.h"

#include "core/labels/LabelHistory.h"
#include "core/partition/Partition.h"
#include "core/project/ProjectFile.h"
#include "core/util/Error.h"

#include <fstream>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

using namespace trestle;
namespace fs = std::filesystem;

namespace
{
class ProjectBlobsTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ =
      fs::temp_directory_path() / ("trestle-blobs-" + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cloudFile_ = dir_ / "cloud.xyz";
    std::ofstream(cloudFile_) << "0 0 0\n1 1 1\n2 2 2\n3 3 3\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  fs::path cloudFile_;
};

/// Four points, two voxels, one level of one superpoint: the smallest consistent partition.
Partition tinyPartition()
{
  Partition p;
  p.cloudPointCount = 4;
  p.voxels.count = 2;
  p.voxels.pointToVoxel = { 0, 0, 1, 1 };
  p.voxels.pointCount = { 2, 2 };
  p.voxels.xyz = { 0.5f, 0.5f, 0.5f, 2.5f, 2.5f, 2.5f };
  p.voxels.intensity = { 0, 0 };
  p.voxels.features.assign(2 * kVoxelFeatureCount, 0.25f);
  PartitionLevel level;
  level.count = 1;
  level.parent = { 0, 0 };
  level.pointCount = { 4 };
  level.centroid = { 1.5f, 1.5f, 1.5f };
  level.features.assign(kVoxelFeatureCount, 0.25f);
  level.voxelCount = { 2 };
  p.levels.push_back(level);
  return p;
}
} // namespace

TEST_F(ProjectBlobsTest, WriteHistoryEqualsTheJournalOfTheSameEdits)
{
  std::vector<std::uint8_t> labels{ 0, 0, 0, 0 };
  LabelHistory history(labels.data(), labels.size());
  history.paint({ 0, 1 }, 1, 1);
  history.paint({ 2 }, 2, 0);
  history.paint({ 1, 3 }, 3, 0);
  history.undo();
  {
    auto p = ProjectFile::create(dir_ / "w.trestle", referenceCloud(cloudFile_, 4));
    p.writeHistory(history.edits(), history.appliedCount());
  }
  auto p = ProjectFile::open(dir_ / "w.trestle");
  auto [edits, applied] = p.loadHistory();
  ASSERT_EQ(edits.size(), 3u);
  EXPECT_EQ(applied, 2u);
  for (std::size_t i = 0; i < edits.size(); ++i)
  {
    EXPECT_EQ(edits[i].id, history.edits()[i].id);
    EXPECT_EQ(edits[i].points, history.edits()[i].points);
    EXPECT_EQ(edits[i].previous, history.edits()[i].previous);
    EXPECT_EQ(edits[i].newClass, history.edits()[i].newClass);
    EXPECT_EQ(edits[i].level, history.edits()[i].level);
  }
  // Writing again replaces, it does not append.
  p.writeHistory({ history.edits().front() }, 1);
  EXPECT_EQ(p.loadHistory().first.size(), 1u);
}

TEST_F(ProjectBlobsTest, PartitionAndFloatsRoundTrip)
{
  const Partition partition = tinyPartition();
  {
    auto p = ProjectFile::create(dir_ / "b.trestle", referenceCloud(cloudFile_, 4));
    EXPECT_FALSE(loadPartition(p).has_value());
    storePartition(p, partition);
    storeFloats(p, blob::kSuperpointConfidence, { 0.25f, 0.75f });
  }
  auto p = ProjectFile::open(dir_ / "b.trestle");
  const auto back = loadPartition(p);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->cloudPointCount, 4u);
  EXPECT_EQ(back->voxels.pointToVoxel, partition.voxels.pointToVoxel);
  ASSERT_EQ(back->levels.size(), 1u);
  EXPECT_EQ(back->levels[0].parent, partition.levels[0].parent);
  EXPECT_EQ(loadFloats(p, blob::kSuperpointConfidence), (std::vector<float>{ 0.25f, 0.75f }));
  EXPECT_FALSE(loadFloats(p, "no-such-blob").has_value());
  p.storeBlob(blob::kSuperpointConfidence, "abc", 3);
  EXPECT_THROW(loadFloats(p, blob::kSuperpointConfidence), FileError) << "a partial float";
  p.storeBlob(blob::kPartition, "not a partition", 15);
  EXPECT_THROW(loadPartition(p), FileError);
}
