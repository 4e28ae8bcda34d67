#pragma once
// What Trestle needs to hand a batch to Slurm and read back what happened: the sbatch job-array
// script (one array task per bridge, its index the bridge's manifest index), resource defaults
// from the cloud sizes, and parsers of what sbatch, squeue, sacct and scontrol print.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace trestle::batch
{

struct SlurmResources
{
  std::string partition; ///< empty = the cluster's default
  int minutes = 0; ///< --time
  int memoryMb = 0; ///< --mem
  int cpusPerTask = 0; ///< --cpus-per-task
};

/// Per-bridge resources for the largest cloud (`maxPoints`, estimated from its file size):
/// memory from the peak resident size per point measured for `trestle-cli batch` (see
/// docs/benchmarks.md), with a safety factor of 2 and a floor of 1 GB; time from the measured
/// seconds per point with a factor of 4 (a slower node) and a floor of 10 minutes; 2 CPUs.
SlurmResources defaultSlurmResources(std::uint64_t maxPoints);

/// Points a cloud file of `bytes` holds at most, from its format's smallest record (the
/// extension decides: LAZ compresses to about 2 bytes per point, LAS has 20, PLY/PCD 12).
std::uint64_t estimatePoints(const std::filesystem::path& file, std::uint64_t bytes);

/// The --array value for these task indices: sorted ranges, "0-3,5,7-9".
std::string arraySpec(std::vector<int> indices);

struct SlurmJobScript
{
  std::string jobName = "trestle-batch";
  std::filesystem::path executable; ///< absolute trestle-cli
  std::vector<std::string> runOneArguments; ///< after `batch`, before `--run-one NAME`
  std::vector<std::string> names; ///< every bridge, manifest order (array index -> name)
  std::vector<int> indices; ///< the tasks to run
  std::filesystem::path logDir; ///< NAME.log (the bridge process), slurm-%A_%a.log (Slurm's)
  SlurmResources resources;
};

/// The sbatch script: #SBATCH lines, then the array task's bridge run.
std::string sbatchScript(const SlurmJobScript& job);

/// The job id in sbatch's output ("Submitted batch job 42" or --parsable "42;cluster").
std::optional<std::uint64_t> parseSbatchJobId(const std::string& output);

/// Per array task of job `jobId`: its state ("COMPLETED", "CANCELLED", "FAILED", "TIMEOUT",
/// "OUT_OF_MEMORY", ...) from `sacct -X -n -P -o JobID,State,ExitCode -j JOB` lines
/// ("42_3|CANCELLED by 0|0:15"); ranges of pending tasks ("42_[4-6]") expand.
std::map<int, std::string> parseSacctStates(const std::string& output, std::uint64_t jobId);
/// The same from `scontrol -o show job JOB` (one line per task: ArrayTaskId=3 ... JobState=X).
std::map<int, std::string> parseScontrolStates(const std::string& output, std::uint64_t jobId);
/// Whether `squeue -h -o "%i %T" -j JOB` output (job id first) still lists a task of the job.
bool squeueListsJob(const std::string& output, std::uint64_t jobId);

} // namespace trestle::batch
