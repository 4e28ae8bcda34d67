#include "SyntheticScenes.h"

#include "core/partition/HierarchicalPartition.h"
#include "core/partition/PartitionFile.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <unistd.h>
#include <fstream>

using namespace trestle;
namespace fs = std::filesystem;

namespace
{

class PartitionFileTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() / ("trestle-partfile-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    PartitionParameters params;
    params.voxelSize = 0.1;
    partition_ = computePartition(scenes::piecesScene(60), params);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string expectReadError(const fs::path& file)
  {
    try
    {
      readPartition(file);
    }
    catch (const FileError& e)
    {
      return e.what();
    }
    ADD_FAILURE() << "no error reading " << file;
    return {};
  }

  fs::path dir_;
  Partition partition_;
};

class CancelNow final : public Progress
{
public:
  bool isCancelRequested() const override { return true; }
};

} // namespace

TEST_F(PartitionFileTest, RoundTripKeepsEverything)
{
  const fs::path file = dir_ / "a.tpart";
  writePartition(partition_, file);
  EXPECT_TRUE(isPartitionFile(file));
  const Partition back = readPartition(file);
  EXPECT_EQ(back.cloudChecksum, partition_.cloudChecksum);
  EXPECT_EQ(back.voxels.pointToVoxel, partition_.voxels.pointToVoxel);
  EXPECT_EQ(back.voxels.features, partition_.voxels.features);
  EXPECT_EQ(back.voxels.labelHistogram, partition_.voxels.labelHistogram);
  ASSERT_EQ(back.levels.size(), partition_.levels.size());
  for (std::size_t l = 0; l < back.levels.size(); ++l)
  {
    EXPECT_EQ(back.levels[l].parent, partition_.levels[l].parent);
    EXPECT_EQ(back.levels[l].graph.edgeFeatures, partition_.levels[l].graph.edgeFeatures);
    EXPECT_EQ(back.levels[l].energy, partition_.levels[l].energy);
  }
  EXPECT_EQ(back.parameters.lambdas, partition_.parameters.lambdas);
  EXPECT_EQ(back.parameters.minSizes, partition_.parameters.minSizes);
  // Nothing but the file itself is left in the folder.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(PartitionFileTest, RecordsGroundAndCreaseAndReadsVersionOne)
{
  Partition ransac = partition_;
  ransac.parameters.groundMethod = GroundMethod::Ransac;
  ransac.parameters.groundRansacThreshold = 0.25;
  const fs::path file = dir_ / "r.tpart";
  writePartition(ransac, file);
  const Partition back = readPartition(file);
  EXPECT_EQ(back.parameters.groundMethod, GroundMethod::Ransac);
  EXPECT_EQ(back.parameters.groundRansacThreshold, 0.25);

  // A version-1 file (written before the ground method existed) reads as terrain ground.
  ASSERT_EQ(partition_.parameters.groundMethod, GroundMethod::Terrain);
  Partition terrain = partition_;
  terrain.parameters.creaseK = 0; // plain distance weights: describable by version 1
  terrain.parameters.fineVerticalityWeight = 0;
  terrain.parameters.verticalSpatialFactor = 1; // isotropic: describable before version 4
  terrain.parameters.refineContacts = false; // whole voxels: describable before version 5
  terrain.parameters.inlierNoiseFactor = 0; // all-neighbour features: describable before 6
  terrain.parameters.groundRansacThreshold = 0.25; // not in version 1: back to the default
  const fs::path old = dir_ / "v1.tpart";
  writePartition(terrain, old, nullptr, 1);
  EXPECT_LT(fs::file_size(old), fs::file_size(file));
  EXPECT_EQ(partitionFileVersion(old), 1u);
  EXPECT_EQ(partitionFileVersion(file), kPartitionFileVersion);
  const Partition v1 = readPartition(old);
  EXPECT_EQ(v1.parameters.groundMethod, GroundMethod::Terrain);
  EXPECT_EQ(v1.parameters.groundRansacThreshold, PartitionParameters{}.groundRansacThreshold);
  EXPECT_EQ(v1.parameters.creaseK, 0);
  EXPECT_EQ(v1.parameters.fineVerticalityWeight, 0);
  EXPECT_EQ(v1.parameters.verticalSpatialFactor, 1.0);
  EXPECT_FALSE(v1.parameters.refineContacts);
  EXPECT_EQ(v1.parameters.inlierNoiseFactor, 0.0);
  EXPECT_EQ(v1.parameters.contactStrips, 0.0);
  EXPECT_EQ(v1.levels.back().parent, partition_.levels.back().parent);
  EXPECT_EQ(v1.voxels.features, partition_.voxels.features);

  EXPECT_EQ(readPartition(file).parameters.creaseK, partition_.parameters.creaseK);
  EXPECT_EQ(readPartition(file).parameters.verticalSpatialFactor,
    partition_.parameters.verticalSpatialFactor);
  EXPECT_EQ(readPartition(file).parameters.refineContacts, partition_.parameters.refineContacts);
  EXPECT_EQ(readPartition(file).parameters.contactMargin, partition_.parameters.contactMargin);
  EXPECT_EQ(readPartition(file).parameters.contactPasses, partition_.parameters.contactPasses);
  EXPECT_EQ(readPartition(file).parameters.inlierNoiseFactor,
    partition_.parameters.inlierNoiseFactor);
  EXPECT_EQ(readPartition(file).parameters.contactStrips, partition_.parameters.contactStrips);
  if (partition_.parameters.refineContacts && partition_.parameters.contactStrips > 0)
  {
    EXPECT_THROW(writePartition(partition_, dir_ / "bad.tpart", nullptr, 6), Error);
  }
  if (partition_.parameters.inlierNoiseFactor > 0)
  {
    EXPECT_THROW(writePartition(partition_, dir_ / "bad.tpart", nullptr, 5), Error);
  }
  if (partition_.parameters.verticalSpatialFactor != 1.0)
  {
    EXPECT_THROW(writePartition(partition_, dir_ / "bad.tpart", nullptr, 3), Error);
  }
  if (partition_.parameters.creaseK >= 2)
  {
    EXPECT_THROW(writePartition(partition_, dir_ / "bad.tpart", nullptr, 2), Error);
  }
  if (partition_.parameters.refineContacts)
  {
    EXPECT_THROW(writePartition(partition_, dir_ / "bad.tpart", nullptr, 4), Error);
  }
  // Version 1 cannot say "RANSAC": refused, nothing written.
  EXPECT_THROW(writePartition(ransac, dir_ / "bad.tpart", nullptr, 1), Error);
  EXPECT_FALSE(fs::exists(dir_ / "bad.tpart"));
  EXPECT_THROW(writePartition(ransac, dir_ / "bad.tpart", nullptr, kPartitionFileVersion + 1), Error);
}

TEST_F(PartitionFileTest, RefusesTruncatedCorruptedNewerAndForeignFiles)
{
  const fs::path file = dir_ / "a.tpart";
  writePartition(partition_, file);
  const auto size = fs::file_size(file);

  fs::copy_file(file, dir_ / "short.tpart");
  fs::resize_file(dir_ / "short.tpart", size - 100);
  EXPECT_NE(expectReadError(dir_ / "short.tpart").find("truncated"), std::string::npos);

  fs::copy_file(file, dir_ / "flip.tpart");
  {
    std::fstream f(dir_ / "flip.tpart", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(std::streamoff(size / 2));
    char c;
    f.seekg(std::streamoff(size / 2));
    f.get(c);
    f.seekp(std::streamoff(size / 2));
    f.put(char(c ^ 0x10));
  }
  EXPECT_NE(expectReadError(dir_ / "flip.tpart").find("corrupted"), std::string::npos);

  fs::copy_file(file, dir_ / "newer.tpart");
  {
    std::fstream f(dir_ / "newer.tpart", std::ios::in | std::ios::out | std::ios::binary);
    char header[64];
    f.read(header, 64);
    std::uint32_t version = 99;
    std::memcpy(header + 8, &version, 4);
    f.seekp(0);
    f.write(header, 64);
  }
  // The header checksum catches the edit first unless it is recomputed, so either message is a
  // refusal; a file really written by a newer version says so.
  const std::string newer = expectReadError(dir_ / "newer.tpart");
  EXPECT_TRUE(newer.find("newer") != std::string::npos || newer.find("corrupted") != std::string::npos) << newer;

  {
    std::ofstream f(dir_ / "foreign.tpart");
    f << "ply\nformat ascii 1.0\n";
  }
  EXPECT_FALSE(isPartitionFile(dir_ / "foreign.tpart"));
  EXPECT_NE(expectReadError(dir_ / "foreign.tpart").find("not a Trestle partition"), std::string::npos);
  EXPECT_NE(expectReadError(dir_ / "missing.tpart").find("missing.tpart"), std::string::npos);
}

TEST_F(PartitionFileTest, CancelledWriteLeavesNoFile)
{
  const fs::path file = dir_ / "c.tpart";
  CancelNow cancel;
  EXPECT_THROW(writePartition(partition_, file, &cancel), Cancelled);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 0);
}
