#pragma once
// Running a batch: deciding what to run (complete bridges are skipped, bridges that failed with
// the same inputs wait for --retry-failed), running it with one of two engines, and gathering
// the results. Both engines run every bridge as the same process, `trestle-cli batch MANIFEST
// --out DIR --run-one NAME`, so they write the same bytes:
//   local  starts up to `jobs` of those processes on this machine;
//   slurm  writes an sbatch job array (task index = manifest index), submits it, follows it with
//          squeue, asks sacct (or scontrol) how each task ended.

#include "core/batch/BatchManifest.h"
#include "core/batch/BridgeJob.h"
#include "core/batch/Slurm.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace trestle::batch
{

enum class PlanAction
{
  Run,
  Complete, ///< outputs complete for the current inputs: skipped
  FailedBefore, ///< failed with the same inputs: kept failed unless --retry-failed
  Rejected ///< cannot run (manifest problem, cloud missing or unreadable)
};

struct BatchPlan
{
  Manifest manifest;
  std::vector<PlanAction> actions; ///< per bridge
  std::vector<std::string> keys; ///< per bridge; empty when rejected
  std::vector<std::optional<BridgeResult>> results; ///< what is known now, per bridge
  std::vector<int> indicesOf(PlanAction action) const;
};

/// Checks every bridge's inputs and outputs. Unreadable clouds become Rejected with the reason in
/// results[i] (status "failed"); nothing is written.
BatchPlan planBatch(Manifest manifest, const std::filesystem::path& outDir,
  const std::string& modelChecksum, bool retryFailed);

/// What the engines tell the user as they go (called from the thread that runs the batch).
struct BatchObserver
{
  std::function<void(int bridge)> started;
  std::function<void(int bridge, double fraction, const std::string& stage)> progress;
  std::function<void(int bridge, const BridgeResult& result)> finished;
  std::function<void(const std::string& message)> message;
};

struct EngineOptions
{
  std::filesystem::path outDir; ///< absolute
  std::filesystem::path executable; ///< trestle-cli
  /// Arguments of every bridge process after `batch` (manifest, --out, --model ...), before
  /// `--threads T --run-one NAME`.
  std::vector<std::string> runOneArguments;
  int jobs = 1; ///< local: bridges at a time
  int threads = 1; ///< local: threads of each bridge process
  SlurmResources slurm; ///< slurm: resources per task
  bool dryRun = false; ///< slurm: write the script only
  double pollSeconds = 5; ///< slurm: squeue interval
  std::string sbatch = "sbatch", squeue = "squeue", sacct = "sacct", scontrol = "scontrol";
};

/// Runs plan's Run bridges with local processes; fills plan.results. Returns whether every
/// bridge it ran succeeded.
bool runLocalEngine(BatchPlan& plan, const EngineOptions& options, const BatchObserver& observer);

/// Writes OUT/slurm/batch-N.sbatch for plan's Run bridges, submits and follows it (unless
/// dryRun); fills plan.results. `scriptOut` receives the script's path. Returns whether every
/// submitted bridge succeeded (a dry run: true).
bool runSlurmEngine(BatchPlan& plan, const EngineOptions& options, const BatchObserver& observer,
  std::filesystem::path* scriptOut = nullptr);

/// Parses a bridge process's progress line ("progress 0.42 Partitioning"); false for other lines.
bool parseProgressLine(const std::string& line, double& fraction, std::string& stage);
/// The line parseProgressLine reads.
std::string progressLine(double fraction, const std::string& stage);

} // namespace trestle::batch
