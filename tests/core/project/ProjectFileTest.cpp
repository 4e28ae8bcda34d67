#include "core/labels/LabelHistory.h"
#include "core/project/ProjectFile.h"
#include "core/util/Error.h"

#include <csignal>
#include <fstream>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace trestle;
namespace fs = std::filesystem;

namespace
{
class ProjectFileTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() /
      ("trestle-project-" + std::to_string(::getpid()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    cloudFile_ = dir_ / "cloud.xyz";
    std::ofstream(cloudFile_) << "0 0 0\n1 1 1\n2 2 2\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  fs::path cloudFile_;
};
} // namespace

TEST_F(ProjectFileTest, CreateThenOpenKeepsCloudReferenceMetadataAndBlobs)
{
  const auto ref = referenceCloud(cloudFile_, 3);
  {
    auto p = ProjectFile::create(dir_ / "a.trestle", ref);
    p.setMetadata("schema", "bridge-4class");
    const std::vector<std::uint8_t> base{ 0, 1, 255 };
    p.storeBlob("labels.base", base.data(), base.size());
  }
  auto p = ProjectFile::open(dir_ / "a.trestle");
  EXPECT_EQ(p.cloud().checksum, ref.checksum);
  EXPECT_EQ(p.cloud().pointCount, 3u);
  EXPECT_EQ(p.cloud().path, fs::absolute(cloudFile_));
  EXPECT_EQ(p.metadata("schema").value_or(""), "bridge-4class");
  EXPECT_EQ(p.loadBlob("labels.base").value(), (std::vector<std::uint8_t>{ 0, 1, 255 }));
  EXPECT_FALSE(p.loadBlob("missing").has_value());
  EXPECT_THROW(ProjectFile::create(dir_ / "a.trestle", ref), FileError);
}

TEST_F(ProjectFileTest, ChangedOrMissingCloudIsDetected)
{
  const auto ref = referenceCloud(cloudFile_, 3);
  EXPECT_EQ(checkCloud(ref), CloudStatus::Unchanged);
  std::ofstream(cloudFile_) << "0 0 0\n1 1 1\n2 2 3\n"; // same size, other bytes
  EXPECT_EQ(checkCloud(ref), CloudStatus::Changed);
  fs::remove(cloudFile_);
  EXPECT_EQ(checkCloud(ref), CloudStatus::Missing);
}

TEST_F(ProjectFileTest, HistoryWithUndoneEditsSurvivesReopen)
{
  std::vector<std::uint8_t> labels{ 0, 0, 0, 0, 0, 0 };
  {
    auto p = ProjectFile::create(dir_ / "h.trestle", referenceCloud(cloudFile_, 6));
    p.storeBlob("labels.base", labels.data(), labels.size());
    LabelHistory h(labels.data(), labels.size());
    p.attach(h);
    h.paint({ 0, 1 }, 1, 1);
    h.paint({ 2, 3 }, 2, 1);
    h.paint({ 4 }, 3, 0);
    h.undo(); // edit 3 undone, on the redo stack
  }
  auto p = ProjectFile::open(dir_ / "h.trestle");
  auto [edits, applied] = p.loadHistory();
  ASSERT_EQ(edits.size(), 3u);
  EXPECT_EQ(applied, 2u);
  auto base = p.loadBlob("labels.base").value();
  replayHistory(base.data(), base.size(), edits, applied);
  EXPECT_EQ(base, labels);
  LabelHistory h(base.data(), base.size());
  h.restore(edits, applied);
  ASSERT_TRUE(h.redo());
  EXPECT_EQ(base[4], 3);
}

TEST_F(ProjectFileTest, NewPaintAfterUndoDropsTheRedoStackOnDiskToo)
{
  std::vector<std::uint8_t> labels(4, 0);
  auto p = ProjectFile::create(dir_ / "r.trestle", referenceCloud(cloudFile_, 4));
  LabelHistory h(labels.data(), labels.size());
  p.attach(h);
  h.paint({ 0 }, 1, 0);
  h.paint({ 1 }, 1, 0);
  h.undo();
  h.paint({ 2 }, 2, 0);
  auto [edits, applied] = p.loadHistory();
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_EQ(applied, 2u);
  EXPECT_EQ(edits[1].points, (std::vector<std::uint32_t>{ 2 }));
}

TEST_F(ProjectFileTest, EveryStrokeCommittedBeforeKill9IsThereAfterReopen)
{
  const fs::path file = dir_ / "k.trestle";
  constexpr std::size_t kPoints = 100000;
  {
    auto p = ProjectFile::create(file, referenceCloud(cloudFile_, kPoints));
    std::vector<std::uint8_t> base(kPoints, 255);
    p.storeBlob("labels.base", base.data(), base.size());
  }
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    ::close(fds[0]);
    auto p = ProjectFile::open(file);
    std::vector<std::uint8_t> labels(kPoints, 255);
    LabelHistory h(labels.data(), labels.size());
    p.attach(h);
    for (std::uint32_t stroke = 0;; ++stroke)
    {
      std::vector<std::uint32_t> pts;
      for (std::uint32_t i = 0; i < 500; ++i)
        pts.push_back((stroke * 977 + i * 131) % kPoints);
      const LabelEdit* e = h.paint(pts, static_cast<std::uint8_t>(stroke % 4), 1);
      if (stroke % 7 == 6)
        h.undo();
      if (e)
      {
        const std::uint64_t id = e->id;
        if (::write(fds[1], &id, sizeof id) != sizeof id)
          ::_exit(3);
      }
    }
  }
  ::close(fds[1]);
  std::vector<std::uint64_t> committed;
  std::uint64_t id = 0;
  while (committed.size() < 40 && ::read(fds[0], &id, sizeof id) == sizeof id)
    committed.push_back(id);
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  while (::read(fds[0], &id, sizeof id) == sizeof id) // ids written just before the kill
    committed.push_back(id);
  ::close(fds[0]);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_GE(committed.size(), 40u);

  auto p = ProjectFile::open(file);
  auto [edits, applied] = p.loadHistory();
  std::vector<std::uint64_t> onDisk;
  for (const auto& e : edits)
    onDisk.push_back(e.id);
  for (std::uint64_t c : committed)
  {
    const bool dropped = c % 7 == 0; // undone and then superseded by the next stroke
    if (!dropped)
    {
      EXPECT_NE(std::find(onDisk.begin(), onDisk.end(), c), onDisk.end()) << "stroke " << c;
    }
  }
  auto labels = p.loadBlob("labels.base").value();
  replayHistory(labels.data(), labels.size(), edits, applied);
  EXPECT_LE(applied, edits.size());
}

TEST_F(ProjectFileTest, NewerFormatAndForeignFilesAreRefusedClearly)
{
  {
    auto p = ProjectFile::create(dir_ / "new.trestle", referenceCloud(cloudFile_, 3));
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir_ / "new.trestle").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA user_version=99", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  try
  {
    ProjectFile::open(dir_ / "new.trestle");
    FAIL() << "a newer project opened";
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("newer Trestle"), std::string::npos) << e.what();
  }
  std::ofstream(dir_ / "junk.trestle") << "this is not a database at all, just some text....";
  EXPECT_THROW(ProjectFile::open(dir_ / "junk.trestle"), FileError);
  EXPECT_THROW(ProjectFile::open(dir_ / "absent.trestle"), FileError);
}

TEST_F(ProjectFileTest, SaveCopyAsIntoImpossiblePlaceLeavesTargetAndSourceIntact)
{
  auto p = ProjectFile::create(dir_ / "s.trestle", referenceCloud(cloudFile_, 3));
  p.setMetadata("k", "v");
  std::ofstream(dir_ / "afile") << "x";
  EXPECT_THROW(p.saveCopyAs(dir_ / "afile" / "copy.trestle"), FileError); // parent is a file
  p.saveCopyAs(dir_ / "copy.trestle");
  auto copy = ProjectFile::open(dir_ / "copy.trestle");
  EXPECT_EQ(copy.metadata("k").value_or(""), "v");
  EXPECT_EQ(p.metadata("k").value_or(""), "v");
}

TEST_F(ProjectFileTest, FullDiskDuringSaveKeepsThePreviousCopy)
{
  auto p = ProjectFile::create(dir_ / "f.trestle", referenceCloud(cloudFile_, 3));
  std::vector<std::uint8_t> big(4 << 20, 7);
  p.storeBlob("big", big.data(), big.size());
  p.saveCopyAs(dir_ / "copy.trestle");
  const auto before = fs::file_size(dir_ / "copy.trestle");
  std::vector<std::uint8_t> bigger(8 << 20, 9);
  p.storeBlob("bigger", bigger.data(), bigger.size());

  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    // A file-size limit makes writes fail the way a full disk does.
    std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim{ 1 << 20, 1 << 20 };
    ::setrlimit(RLIMIT_FSIZE, &lim);
    try
    {
      p.saveCopyAs(dir_ / "copy.trestle");
    }
    catch (const FileError&)
    {
      ::_exit(0); // refused, as it should be
    }
    ::_exit(1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "save under a full disk did not report failure";
  EXPECT_EQ(fs::file_size(dir_ / "copy.trestle"), before);
  auto copy = ProjectFile::open(dir_ / "copy.trestle");
  EXPECT_EQ(copy.loadBlob("big").value().size(), big.size());
}
