// The sbatch script and the parsers of Slurm's outputs (formats of Slurm 22.05's sbatch
// --parsable, sacct -P and scontrol -o).

#include "core/batch/Slurm.h"

#include <gtest/gtest.h>

using namespace trestle::batch;

TEST(Slurm, ArraySpecJoinsRanges)
{
  EXPECT_EQ(arraySpec({ 5, 0, 1, 2, 3, 7, 9, 8 }), "0-3,5,7-9");
  EXPECT_EQ(arraySpec({ 4 }), "4");
  EXPECT_EQ(arraySpec({ 2, 2 }), "2");
}

TEST(Slurm, ScriptHasTheResourcesTheArrayAndTheBridgeRun)
{
  SlurmJobScript job;
  job.executable = "/opt/trestle/bin/trestle-cli";
  job.runOneArguments = { "/w/list.txt", "--out", "/w/out dir" };
  job.names = { "a", "b", "it's" };
  job.indices = { 0, 2 };
  job.logDir = "/w/out dir/logs";
  job.resources = { "batch", 75, 3072, 4 };
  const std::string s = sbatchScript(job);
  EXPECT_NE(s.find("#SBATCH --array=0,2\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --partition=batch\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --time=1:15:00\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --mem=3072M\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --cpus-per-task=4\n"), std::string::npos);
  EXPECT_NE(s.find("names=( 'a' 'b' 'it'\\''s' )"), std::string::npos);
  EXPECT_NE(s.find("'/opt/trestle/bin/trestle-cli' batch '/w/list.txt' '--out' '/w/out dir'"),
    std::string::npos);
  EXPECT_NE(s.find("--quiet --run-one \"$name\" > '/w/out dir/logs'/\"$name.log\" 2>&1"),
    std::string::npos);
  job.resources.partition.clear();
  EXPECT_EQ(sbatchScript(job).find("--partition"), std::string::npos);
}

TEST(Slurm, DefaultsGrowWithTheCloud)
{
  const SlurmResources small = defaultSlurmResources(1000);
  const SlurmResources large = defaultSlurmResources(50'000'000);
  EXPECT_GE(small.memoryMb, 1024);
  EXPECT_GE(small.minutes, 10);
  EXPECT_GT(large.memoryMb, small.memoryMb);
  EXPECT_GT(large.minutes, small.minutes);
  EXPECT_EQ(large.memoryMb % 256, 0);
  EXPECT_GT(estimatePoints("a.laz", 1000), estimatePoints("a.las", 1000));
}

TEST(Slurm, SbatchJobId)
{
  EXPECT_EQ(parseSbatchJobId("Submitted batch job 1234\n"), 1234u);
  EXPECT_EQ(parseSbatchJobId("77\n"), 77u);
  EXPECT_EQ(parseSbatchJobId("77;cluster\n"), 77u);
  EXPECT_FALSE(parseSbatchJobId("sbatch: error: Batch job submission failed: Invalid partition"));
}

TEST(Slurm, SacctStatesPerTask)
{
  const auto s = parseSacctStates("12_0|COMPLETED|0:0\n12_1|CANCELLED by 0|0:15\n"
                                  "12_1.batch|CANCELLED|0:15\n12_[3-4,6]|PENDING|0:0\n"
                                  "13_2|FAILED|1:0\n",
    12);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_EQ(s.at(0), "COMPLETED");
  EXPECT_EQ(s.at(1), "CANCELLED");
  EXPECT_EQ(s.at(3), "PENDING");
  EXPECT_EQ(s.at(6), "PENDING");
  EXPECT_EQ(s.count(2), 0u);
}

TEST(Slurm, ScontrolStatesPerTask)
{
  const auto s = parseScontrolStates(
    "JobId=20 ArrayJobId=19 ArrayTaskId=1 JobName=x JobState=CANCELLED Reason=None\n"
    "JobId=19 ArrayJobId=19 ArrayTaskId=2-3 JobName=x JobState=PENDING Reason=Resources\n"
    "JobId=30 ArrayJobId=29 ArrayTaskId=0 JobState=COMPLETED\n",
    19);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.at(1), "CANCELLED");
  EXPECT_EQ(s.at(3), "PENDING");
}

TEST(Slurm, SqueueListing)
{
  EXPECT_TRUE(squeueListsJob("  19_1 RUNNING\n19_[2-3] PENDING\n", 19));
  EXPECT_FALSE(squeueListsJob("190_1 RUNNING\n", 19));
  EXPECT_FALSE(squeueListsJob("", 19));
}
