// trestle-cli batch MANIFEST --out DIR: a bridge inventory in one command. Every bridge of the
// manifest is partitioned and predicted, gets a project ready to open and, with a truth, an IoU
// report; then the inventory report (OUT/inventory.html, .json, .csv) ranks the bridges by their
// share of low-confidence points. The bridges run as processes of this same command
// (`--run-one NAME`), on this machine (--engine local) or as a Slurm job array (--engine slurm).

#include "CliCommand.h"

#include "core/batch/BatchManifest.h"
#include "core/batch/BatchReport.h"
#include "core/batch/BatchRun.h"
#include "core/batch/BridgeJob.h"
#include "core/batch/Slurm.h"
#include "core/cloud/ClassSchema.h"
#include "core/model/SuperpointTransformer.h"
#include "core/util/DataPaths.h"
#include "core/util/Error.h"
#include "core/util/Hash.h"
#include "core/util/Progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <regex>
#include <thread>

namespace trestle::cli
{
namespace
{
namespace fs = std::filesystem;
using namespace trestle::batch;


/// A bridge process's progress for its parent: "progress F STAGE" lines on stdout.
class LineProgress final : public Progress
{
public:
  void setStage(const std::string& stage) override
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = stage;
    emit(last_, true);
  }
  void update(double fraction) override
  {
    std::lock_guard<std::mutex> lock(mutex_);
    emit(fraction, false);
  }

private:
  void emit(double fraction, bool force)
  {
    const int percent = static_cast<int>(fraction * 100.0);
    if (!force && percent == lastPercent_)
      return;
    lastPercent_ = percent;
    last_ = fraction;
    std::printf("%s\n", progressLine(fraction, stage_).c_str());
    std::fflush(stdout);
  }
  std::mutex mutex_;
  std::string stage_ = "Starting";
  double last_ = 0;
  int lastPercent_ = -1;
};

/// Minutes from "90" (minutes), "1:30:00" (H:MM:SS) or "2-00:00:00" (D-HH:MM:SS), rounded up.
/// Slurm reads "M:SS" as minutes and seconds, so two-field forms are refused. Throws Error.
int parseMinutes(const std::string& text)
{
  std::smatch m;
  static const std::regex minutes(R"(^\d+$)");
  static const std::regex hms(R"(^(?:(\d+)-)?(\d+):(\d\d):(\d\d)$)");
  if (std::regex_match(text, minutes))
    return std::stoi(text);
  if (std::regex_match(text, m, hms))
    return (m[1].matched ? std::stoi(m[1]) * 1440 : 0) + std::stoi(m[2]) * 60 + std::stoi(m[3]) +
      (std::stoi(m[4]) > 0 ? 1 : 0);
  throw Error("--time '" + text + "' is not minutes, H:MM:SS or D-HH:MM:SS");
}

/// Megabytes from "4096", "4096M" or "4G". Throws Error.
int parseMegabytes(const std::string& text)
{
  std::smatch m;
  static const std::regex mem(R"(^(\d+)([MmGg]?)$)");
  if (!std::regex_match(text, m, mem))
    throw Error("--mem '" + text + "' is not megabytes (4096, 4096M) or gigabytes (4G)");
  const int n = std::stoi(m[1]);
  return (m[2] == "G" || m[2] == "g") ? n * 1024 : n;
}

std::string describeResources(const SlurmResources& r)
{
  return "--time " + std::to_string(r.minutes) + " min, --mem " + std::to_string(r.memoryMb) +
    "M, --cpus-per-task " + std::to_string(r.cpusPerTask) +
    (r.partition.empty() ? std::string() : ", --partition " + r.partition);
}

/// The bridges' progress on a terminal: one bar per running bridge and the overall count,
/// redrawn in place on a tty; one line per started and finished bridge otherwise.
class BatchDisplay
{
public:
  BatchDisplay(const BatchPlan& plan, std::size_t toRun, bool quiet)
    : plan_(plan)
    , total_(toRun)
    , quiet_(quiet)
    , tty_(::isatty(STDERR_FILENO) != 0)
  {
  }

  BatchObserver observer()
  {
    BatchObserver o;
    o.started = [this](int i)
    {
      running_[i] = { 0.0, "Starting" };
      if (!tty_)
        line("started " + name(i));
      draw();
    };
    o.progress = [this](int i, double f, const std::string& stage)
    {
      if (running_.count(i))
        running_[i] = { f, stage };
      draw();
    };
    o.finished = [this](int i, const BridgeResult& r)
    {
      running_.erase(i);
      ++done_;
      if (!r.ok())
        ++failed_;
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%.1f s", r.stats.seconds);
      line("[" + std::to_string(done_) + "/" + std::to_string(total_) + "] " + name(i) + ": " +
        (r.ok() ? "ok, " + std::string(seconds) : "FAILED: " + r.error));
      draw();
    };
    o.message = [this](const std::string& m) { line(m); };
    return o;
  }

  void clear()
  {
    if (!tty_ || quiet_)
      return;
    for (int k = 0; k < drawn_; ++k)
      std::fprintf(stderr, "\033[1A\033[2K");
    drawn_ = 0;
  }

private:
  std::string name(int i) const { return plan_.manifest.bridges[i].name; }

  void line(const std::string& text)
  {
    if (quiet_)
      return;
    clear();
    std::fprintf(stderr, "%s\n", text.c_str());
  }

  static std::string bar(double f, int width)
  {
    const int full = static_cast<int>(std::lround(std::clamp(f, 0.0, 1.0) * width));
    return "[" + std::string(full, '#') + std::string(width - full, '.') + "]";
  }

  void draw()
  {
    if (!tty_ || quiet_)
      return;
    const auto now = std::chrono::steady_clock::now();
    if (drawn_ && now - lastDraw_ < std::chrono::milliseconds(150))
      return;
    lastDraw_ = now;
    clear();
    for (const auto& [i, state] : running_)
    {
      std::fprintf(stderr, "  %-24.24s %s %3d%% %s\n", name(i).c_str(), bar(state.first, 20).c_str(),
        static_cast<int>(state.first * 100), state.second.c_str());
      ++drawn_;
    }
    double overall = static_cast<double>(done_);
    for (const auto& [i, state] : running_)
      overall += state.first;
    std::fprintf(stderr, "  %-24s %s %zu/%zu bridges%s\n", "all", bar(total_ ? overall / total_ : 1, 20).c_str(),
      done_, total_, failed_ ? (", " + std::to_string(failed_) + " failed").c_str() : "");
    ++drawn_;
  }

  const BatchPlan& plan_;
  std::size_t total_, done_ = 0, failed_ = 0;
  bool quiet_, tty_;
  std::map<int, std::pair<double, std::string>> running_;
  int drawn_ = 0;
  std::chrono::steady_clock::time_point lastDraw_;
};

class BatchCommand final : public CliCommand
{
public:
  void setup(CLI::App& app) override
  {
    app.add_option("MANIFEST", manifest_,
         "The bridges: a text file of cloud paths (one per line), or a CSV/JSON with name, path "
         "and optional truth (a labelled cloud file, or a column of the bridge's own cloud)")
      ->required();
    app.add_option("--out,-o", out_,
         "Output folder: bridges/NAME/ (prediction, project, IoU report), logs/, slurm/, "
         "inventory.html/.json/.csv")
      ->required();
    app.add_option("--engine", engine_,
         "local: run the bridges on this machine; slurm: submit them as an sbatch job array")
      ->check(CLI::IsMember({ "local", "slurm" }))
      ->capture_default_str();
    app.add_option("--jobs,-j", jobs_, "local: bridges at a time")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
    app.add_option("--threads", threads_,
         "Threads per bridge (default: local, the cores divided by --jobs; slurm, "
         "--cpus-per-task)")
      ->check(CLI::Range(1, 1024));
    app.add_option("--model,-m", model_, "Model file (default: the shipped bridge model)");
    app.add_option("--low-confidence", lowConfidence_,
         "Points whose confidence is below this count as low-confidence (multiples of 0.01)")
      ->check(CLI::Range(0.01, 1.0))
      ->capture_default_str();
    app.add_flag("--retry-failed", retryFailed_,
      "Run again the bridges that failed with the same inputs (others that are complete are "
      "never recomputed)");
    app.add_flag("--dry-run", dryRun_, "slurm: write the sbatch script, do not submit it");
    app.add_option("--partition", partition_, "slurm: partition (default: the cluster's)");
    app.add_option("--time", time_,
      "slurm: time limit per bridge, minutes, H:MM:SS or D-HH:MM:SS (default from the largest cloud: "
      "4x the measured time per point, at least 10 minutes)");
    app.add_option("--mem", mem_,
      "slurm: memory per bridge, 4096M or 4G (default from the largest cloud: 2x the measured "
      "peak per point, at least 1 GB)");
    app.add_option("--cpus-per-task", cpus_, "slurm: CPUs per bridge")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
    app.add_option("--poll", poll_, "slurm: seconds between squeue checks")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
    app.add_option("--run-one", runOne_, "Run only this bridge, in this process (what each "
                                         "engine's task runs)")
      ->group(""); // internal
    app.add_flag("--quiet,-q", quiet_, "No progress output");
    app.footer(
      "Every bridge runs as its own process (trestle-cli batch --run-one NAME), here or as a Slurm "
      "array task, so both engines write the same bytes for the same threads per bridge. A rerun "
      "skips bridges whose outputs are complete for the same cloud, truth and model checksums; "
      "bridges that failed stay failed until --retry-failed. Exit code 1 when any bridge failed "
      "or could not run; the report and the summary say which and why. Open a bridge's project "
      "with trestle FILE.trestle or File > Open Project.");
  }

  int run() override
  {
    const fs::path modelFile = fs::absolute(requireModelFile(model_, "batch"));
    const fs::path outDir = fs::absolute(out_);
    if (std::fabs(lowConfidence_ * kConfidenceBins - std::round(lowConfidence_ * kConfidenceBins)) > 1e-6)
      throw Error("--low-confidence " + std::to_string(lowConfidence_) +
        " is not a multiple of 0.01");
    if (!runOne_.empty())
      return runOneBridge(modelFile, outDir);

    Manifest manifest = readManifest(manifest_);
    if (manifest.bridges.empty())
      throw FileError(manifest_, "lists no bridges");
    fs::create_directories(outDir);
    const std::string modelChecksum = fileChecksum(modelFile);
    BatchPlan plan = planBatch(std::move(manifest), outDir, modelChecksum, retryFailed_);
    const auto toRun = plan.indicesOf(PlanAction::Run);
    const auto complete = plan.indicesOf(PlanAction::Complete);
    const auto failedBefore = plan.indicesOf(PlanAction::FailedBefore);
    const auto rejected = plan.indicesOf(PlanAction::Rejected);
    std::printf("%zu bridges: %zu to run, %zu complete (skipped), %zu failed before%s, %zu "
                "cannot run\n",
      plan.manifest.bridges.size(), toRun.size(), complete.size(), failedBefore.size(),
      failedBefore.empty() ? "" : " (--retry-failed runs them again)", rejected.size());
    for (int i : rejected)
      std::printf("  %s: cannot run: %s\n", plan.manifest.bridges[i].name.c_str(),
        plan.results[i]->error.c_str());
    for (int i : failedBefore)
      std::printf("  %s: failed before: %s\n", plan.manifest.bridges[i].name.c_str(),
        plan.results[i]->error.c_str());
    std::fflush(stdout);

    EngineOptions options;
    options.outDir = outDir;
    options.executable = fs::read_symlink("/proc/self/exe");
    options.runOneArguments = { fs::absolute(manifest_).string(), "--out", outDir.string(),
      "--model", modelFile.string() };
    options.jobs = jobs_;
    const int cores = std::max(1u, std::thread::hardware_concurrency());
    options.threads = threads_ > 0 ? threads_ : std::max(1, cores / jobs_);
    options.dryRun = dryRun_;
    options.pollSeconds = poll_;
    BatchDisplay display(plan, toRun.size(), quiet_);
    bool ranOk = true;
    if (engine_ == "slurm")
    {
      std::uint64_t maxPoints = 0;
      for (int i : toRun)
      {
        const fs::path& cloud = plan.manifest.bridges[i].cloud;
        maxPoints = std::max(maxPoints, estimatePoints(cloud, fs::file_size(cloud)));
      }
      options.slurm = defaultSlurmResources(maxPoints);
      options.slurm.partition = partition_;
      options.slurm.cpusPerTask = cpus_;
      if (!time_.empty())
        options.slurm.minutes = parseMinutes(time_);
      if (!mem_.empty())
        options.slurm.memoryMb = parseMegabytes(mem_);
      if (options.slurm.minutes <= 0 || options.slurm.memoryMb <= 0)
        throw Error("--time and --mem must be positive");
      fs::path script;
      if (!toRun.empty())
        std::printf("Slurm resources per bridge: %s\n", describeResources(options.slurm).c_str());
      std::fflush(stdout);
      ranOk = runSlurmEngine(plan, options, display.observer(), &script);
      if (dryRun_)
      {
        if (script.empty())
          std::printf("nothing to submit\n");
        else
          std::printf("sbatch script (not submitted): %s\n", script.string().c_str());
        return 0;
      }
    }
    else
      ranOk = runLocalEngine(plan, options, display.observer());
    display.clear();

    const Inventory inventory = buildInventory(plan.manifest, outDir, plan.results,
      ClassSchema::bridge4(), lowConfidence_);
    writeInventory(inventory, outDir);
    std::printf("inventory: %s (also .json, .csv)\n", (outDir / "inventory.html").string().c_str());
    int shown = 0;
    for (const InventoryRow& r : inventory.rows)
    {
      if (r.ok && shown++ >= 5)
        continue;
      if (r.ok)
        std::printf("  %-24s %5.1f %% low-confidence, mean confidence %.3f\n", r.name.c_str(),
          100 * r.lowConfidenceShare, r.stats.meanConfidence);
      else
        std::printf("  %-24s FAILED: %s%s\n", r.name.c_str(), r.error.c_str(),
          r.log.empty() || r.error.find(r.log) != std::string::npos ? ""
                                                                   : (" (log: " + r.log + ")").c_str());
    }
    if (inventory.pooled && inventory.pooled->meanIou)
      std::printf("pooled mIoU over the bridges with a truth: %.2f %%\n",
        100 * *inventory.pooled->meanIou);
    if (inventory.failed)
      std::printf("%zu of %zu bridges failed\n", inventory.failed, inventory.rows.size());
    (void)ranOk;
    return inventory.failed ? 1 : 0;
  }

private:
  int runOneBridge(const fs::path& modelFile, const fs::path& outDir)
  {
    const Manifest manifest = readManifest(manifest_);
    const int i = manifest.find(runOne_);
    if (i < 0)
      throw Error("batch --run-one: the manifest has no bridge '" + runOne_ + "'");
    retainFreedMemory();
    const SuperpointTransformer model = SuperpointTransformer::load(modelFile, &ClassSchema::bridge4());
    BridgeRunOptions options;
    options.outDir = outDir;
    options.modelChecksum = fileChecksum(modelFile);
    options.threads = threads_ > 0 ? threads_ : 1;
    LineProgress progress;
    const BridgeResult r = runBridge(manifest.bridges[i], model, options, quiet_ ? nullptr : &progress);
    if (!r.ok())
    {
      std::fprintf(stderr, "trestle-cli batch: bridge %s failed: %s\n", r.name.c_str(), r.error.c_str());
      return 1;
    }
    std::fprintf(stderr, "bridge %s: %llu points, %u superpoints, %.2f s, peak %.0f MB, %d threads\n",
      r.name.c_str(), static_cast<unsigned long long>(r.stats.points), r.stats.superpoints,
      r.stats.seconds, r.stats.peakRssBytes / 1048576.0, r.stats.threads);
    return 0;
  }

  std::string manifest_, out_, engine_ = "local", model_, runOne_, partition_, time_, mem_;
  int jobs_ = 1, threads_ = 0, cpus_ = 2;
  double lowConfidence_ = 0.5, poll_ = 5;
  bool retryFailed_ = false, dryRun_ = false, quiet_ = false;
};

} // namespace

TRESTLE_REGISTER_COMMAND(BatchCommand, "batch");

} // namespace trestle::cli
