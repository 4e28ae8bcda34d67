// What a batch runs again and what it skips, and the engines driving stand-in bridge processes
// (shell scripts playing `trestle-cli batch --run-one`, Slurm commands that are missing or
// refuse), so the bookkeeping is tested without a model or a cluster.

#include "core/batch/BatchRun.h"
#include "core/batch/Subprocess.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

using namespace trestle;
using namespace trestle::batch;
namespace fs = std::filesystem;

namespace
{

class BatchRunTest : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = fs::temp_directory_path() /
      ("trestle-batch-" + std::to_string(::getpid()) + "-" +
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "clouds");
    out_ = dir_ / "out";
    for (const char* n : { "a", "b", "c" })
      std::ofstream(dir_ / "clouds" / (std::string(n) + ".xyz")) << n << " 0 0 0\n1 1 1\n";
    std::ofstream(dir_ / "list.txt") << "clouds/a.xyz\nclouds/b.xyz\nclouds/c.xyz\nclouds/missing.xyz\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Writes a complete "ok" result for bridge `name` as runBridge would.
  void complete(const BatchPlan& plan, int i)
  {
    const BridgeEntry& e = plan.manifest.bridges[i];
    const BridgePaths p = bridgePaths(out_, e.name);
    fs::create_directories(p.dir);
    std::ofstream(p.prediction) << "prediction bytes";
    BridgeResult r;
    r.name = e.name;
    r.status = "ok";
    r.key = plan.keys[i];
    r.outputs[p.prediction.filename().string()] = fs::file_size(p.prediction);
    r.stats.confidenceHistogram.assign(kConfidenceBins, 0);
    writeResult(r, p.result);
  }

  BatchPlan plan(bool retry = false)
  {
    return planBatch(readManifest(dir_ / "list.txt"), out_, "model-1", retry);
  }

  fs::path dir_, out_;
};

} // namespace

TEST_F(BatchRunTest, PlanSkipsCompleteBridgesAndRejectsMissingClouds)
{
  BatchPlan first = plan();
  ASSERT_EQ(first.actions.size(), 4u);
  EXPECT_EQ(first.indicesOf(PlanAction::Run), (std::vector<int>{ 0, 1, 2 }));
  ASSERT_EQ(first.actions[3], PlanAction::Rejected);
  EXPECT_NE(first.results[3]->error.find("missing.xyz does not exist"), std::string::npos);
  complete(first, 0);
  complete(first, 1);
  recordFailure(first.manifest.bridges[2], out_, first.keys[2], "killed");

  BatchPlan second = plan();
  EXPECT_EQ(second.actions[0], PlanAction::Complete);
  EXPECT_EQ(second.actions[1], PlanAction::Complete);
  EXPECT_EQ(second.actions[2], PlanAction::FailedBefore);
  EXPECT_EQ(plan(true).actions[2], PlanAction::Run);

  // A changed cloud, a truncated output and another model make a bridge run again.
  std::ofstream(dir_ / "clouds" / "a.xyz", std::ios::app) << "2 2 2\n";
  std::ofstream(bridgePaths(out_, "b").prediction) << "half";
  BatchPlan third = plan();
  EXPECT_EQ(third.actions[0], PlanAction::Run);
  EXPECT_EQ(third.actions[1], PlanAction::Run);
  EXPECT_EQ(planBatch(readManifest(dir_ / "list.txt"), out_, "model-2", false).actions[2],
    PlanAction::Run);
}

TEST_F(BatchRunTest, LocalEngineGathersResultsAndNamesProcessesThatDied)
{
  // A stand-in bridge process: prints progress, writes an ok result for "a" and "c" (copying
  // the key the plan computed from a file), kills itself for "b".
  BatchPlan p = plan();
  for (int i : { 0, 2 })
    std::ofstream(dir_ / ("key-" + p.manifest.bridges[i].name)) << p.keys[i];
  const fs::path fake = dir_ / "fake-cli.sh";
  std::ofstream(fake) << "#!/bin/sh\n"
                         "for last; do :; done\n" // the bridge name is the last argument
                         "echo progress 0.500 Partitioning\n"
                         "echo a log line\n"
                         "echo to stderr >&2\n"
                         "if [ \"$last\" = b ]; then kill -9 $$; fi\n"
                         "d=" << out_.string() << "/bridges/$last; mkdir -p $d\n"
                         "printf 'x' > $d/$last.pred.ply\n"
                         "printf '{\"version\":1,\"name\":\"%s\",\"status\":\"ok\",\"key\":\"%s\","
                         "\"outputs\":{\"%s.pred.ply\":1},\"stats\":{\"points\":1,\"superpoints\":1,"
                         "\"predicted_points\":{\"2\":1},\"mean_confidence\":0.9,"
                         "\"confidence_histogram\":[";
  {
    std::ofstream f(fake, std::ios::app);
    for (int b = 0; b < kConfidenceBins; ++b)
      f << (b ? "," : "") << (b == 90 ? 1 : 0);
    f << "],\"has_truth\":false,\"truth_pairs\":[]}}' \"$last\" \"$(cat " << dir_.string()
      << "/key-$last)\" \"$last\" > $d/result.json\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  EngineOptions o;
  o.outDir = out_;
  o.executable = fake;
  o.jobs = 2;
  std::vector<int> started, progressed;
  std::vector<std::string> finished;
  BatchObserver observer;
  observer.started = [&](int i) { started.push_back(i); };
  observer.progress = [&](int i, double f, const std::string& stage)
  {
    if (f == 0.5 && stage == "Partitioning")
      progressed.push_back(i);
  };
  observer.finished = [&](int i, const BridgeResult& r)
  { finished.push_back(p.manifest.bridges[i].name + (r.ok() ? ":ok" : ":failed")); };
  EXPECT_FALSE(runLocalEngine(p, o, observer));
  EXPECT_EQ(started.size(), 3u);
  EXPECT_EQ(progressed.size(), 3u);
  EXPECT_EQ(finished.size(), 3u);
  ASSERT_TRUE(p.results[0] && p.results[0]->ok());
  ASSERT_TRUE(p.results[2] && p.results[2]->ok());
  ASSERT_TRUE(p.results[1]);
  EXPECT_FALSE(p.results[1]->ok());
  EXPECT_NE(p.results[1]->error.find("killed by signal 9"), std::string::npos);
  EXPECT_NE(p.results[1]->error.find("logs/b.log"), std::string::npos);
  std::ifstream log(out_ / "logs" / "b.log");
  const std::string text((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(text.find("to stderr"), std::string::npos);
  EXPECT_NE(text.find("a log line"), std::string::npos);
  EXPECT_EQ(text.find("progress"), std::string::npos);
  // The recorded failure makes b wait for --retry-failed; a and c are complete.
  BatchPlan again = plan();
  EXPECT_EQ(again.indicesOf(PlanAction::Complete), (std::vector<int>{ 0, 2 }));
  EXPECT_EQ(again.indicesOf(PlanAction::FailedBefore), (std::vector<int>{ 1 }));
}

TEST_F(BatchRunTest, SlurmEngineReportsMissingOrRefusingSbatchForEveryBridge)
{
  BatchPlan p = plan();
  EngineOptions o;
  o.outDir = out_;
  o.executable = "/usr/bin/trestle-cli";
  o.slurm = defaultSlurmResources(1000);
  o.sbatch = (dir_ / "no-sbatch-here").string();
  fs::path script;
  EXPECT_FALSE(runSlurmEngine(p, o, {}, &script));
  EXPECT_TRUE(fs::exists(script));
  for (int i : { 0, 1, 2 })
  {
    ASSERT_TRUE(p.results[i]);
    EXPECT_NE(p.results[i]->error.find("not found"), std::string::npos) << p.results[i]->error;
  }
  const fs::path refusing = dir_ / "sbatch";
  std::ofstream(refusing) << "#!/bin/sh\necho 'sbatch: error: invalid partition specified: gpu' >&2\nexit 1\n";
  fs::permissions(refusing, fs::perms::owner_all);
  o.sbatch = refusing.string();
  BatchPlan retry = plan(true);
  EXPECT_FALSE(runSlurmEngine(retry, o, {}, nullptr));
  EXPECT_NE(retry.results[0]->error.find("refused the job (exit code 1): sbatch: error: invalid partition"),
    std::string::npos)
    << retry.results[0]->error;
}

TEST_F(BatchRunTest, SlurmDryRunWritesTheScriptOnly)
{
  BatchPlan p = plan();
  EngineOptions o;
  o.outDir = out_;
  o.executable = "/usr/bin/trestle-cli";
  o.slurm = defaultSlurmResources(1000);
  o.dryRun = true;
  o.sbatch = (dir_ / "no-sbatch-here").string();
  fs::path script;
  EXPECT_TRUE(runSlurmEngine(p, o, {}, &script));
  std::ifstream in(script);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("#SBATCH --array=0-2"), std::string::npos);
  EXPECT_FALSE(p.results[0]);
}

TEST(Subprocess, OutputExitCodesAndMissingPrograms)
{
  const CommandOutput ok = runCommand({ "sh", "-c", "echo out; echo err >&2; exit 3" });
  EXPECT_TRUE(ok.started);
  EXPECT_EQ(ok.exitCode, 3);
  EXPECT_NE(ok.output.find("out"), std::string::npos);
  EXPECT_NE(ok.output.find("err"), std::string::npos);
  EXPECT_EQ(ok.describe(), "exit code 3");
  const CommandOutput missing = runCommand({ "/nonexistent/sbatch" });
  EXPECT_FALSE(missing.started);
  EXPECT_EQ(missing.describe(), "not found");
}

TEST(BatchRun, ProgressLinesRoundTrip)
{
  double f = 0;
  std::string stage;
  ASSERT_TRUE(parseProgressLine(progressLine(0.25, "Partitioning"), f, stage));
  EXPECT_DOUBLE_EQ(f, 0.25);
  EXPECT_EQ(stage, "Partitioning");
  EXPECT_FALSE(parseProgressLine("bridge a: 10 points", f, stage));
}
