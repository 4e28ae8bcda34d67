#include "core/batch/BatchRun.h"

#include "core/batch/Subprocess.h"
#include "core/util/AtomicFile.h"
#include "core/util/Error.h"

#include <poll.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace trestle::batch
{
namespace fs = std::filesystem;

namespace
{

std::string firstLines(const std::string& text, std::size_t maxChars = 400)
{
  std::string s = text;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' '))
    s.pop_back();
  for (char& c : s)
    if (c == '\n')
      c = ' ';
  if (s.size() > maxChars)
    s = s.substr(0, maxChars) + "...";
  return s;
}

void say(const BatchObserver& o, const std::string& text)
{
  if (o.message)
    o.message(text);
}

std::vector<std::string> bridgeCommand(const EngineOptions& options, const std::string& name)
{
  std::vector<std::string> argv{ options.executable.string(), "batch" };
  argv.insert(argv.end(), options.runOneArguments.begin(), options.runOneArguments.end());
  argv.insert(argv.end(), { "--threads", std::to_string(options.threads), "--run-one", name });
  return argv;
}

/// The result a finished bridge left, or a failure naming how it ended and the logs there are
/// (the bridge process's, and `otherLog` such as Slurm's own for the task).
BridgeResult gather(const BatchPlan& plan, int i, const fs::path& outDir, const std::string& how,
  const fs::path& otherLog = {})
{
  const BridgeEntry& entry = plan.manifest.bridges[i];
  const BridgePaths paths = bridgePaths(outDir, entry.name);
  if (std::optional<BridgeResult> r = readResult(paths.result))
    return *r;
  std::string why = how + " without a result";
  // The bridge process's own last words say why when it could not write its result (a full
  // disk, say).
  std::ifstream log(paths.log);
  std::string line, last;
  while (std::getline(log, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      last = line;
  if (!last.empty())
    why += " (" + firstLines(last, 300) + ")";
  std::vector<std::string> logs;
  std::error_code ec;
  for (const fs::path& f : { paths.log, otherLog })
    if (!f.empty() && fs::exists(f, ec))
      logs.push_back(f.lexically_relative(outDir).generic_string());
  if (logs.size() == 1)
    why += "; its log: " + logs[0];
  else if (logs.size() == 2)
    why += "; its logs: " + logs[0] + ", " + logs[1];
  return recordFailure(entry, outDir, plan.keys[i], why);
}

} // namespace

std::vector<int> BatchPlan::indicesOf(PlanAction action) const
{
  std::vector<int> out;
  for (std::size_t i = 0; i < actions.size(); ++i)
    if (actions[i] == action)
      out.push_back(static_cast<int>(i));
  return out;
}

BatchPlan planBatch(Manifest manifest, const fs::path& outDir, const std::string& modelChecksum,
  bool retryFailed)
{
  BatchPlan plan;
  plan.manifest = std::move(manifest);
  const std::size_t n = plan.manifest.bridges.size();
  plan.actions.assign(n, PlanAction::Run);
  plan.keys.assign(n, std::string());
  plan.results.assign(n, std::nullopt);
  for (std::size_t i = 0; i < n; ++i)
  {
    const BridgeEntry& entry = plan.manifest.bridges[i];
    auto reject = [&](const std::string& why)
    {
      BridgeResult r;
      r.name = entry.name;
      r.status = "failed";
      r.error = why;
      r.cloud = entry.cloud.string();
      plan.actions[i] = PlanAction::Rejected;
      plan.results[i] = r;
    };
    if (!entry.problem.empty())
    {
      reject(entry.problem);
      continue;
    }
    std::error_code ec;
    if (!fs::is_regular_file(entry.cloud, ec))
    {
      reject("the cloud " + entry.cloud.string() +
        (fs::exists(entry.cloud, ec) ? " is not a file" : " does not exist"));
      continue;
    }
    if (!entry.truth.empty() && !entry.truthIsColumn && !fs::is_regular_file(entry.truth, ec))
    {
      reject("the truth " + entry.truth + " does not exist");
      continue;
    }
    try
    {
      plan.keys[i] = bridgeInputKey(entry, modelChecksum);
    }
    catch (const Error& e)
    {
      reject(e.what());
      continue;
    }
    const BridgePaths paths = bridgePaths(outDir, entry.name);
    std::optional<BridgeResult> previous = readResult(paths.result);
    if (isComplete(previous, plan.keys[i], paths))
    {
      plan.actions[i] = PlanAction::Complete;
      plan.results[i] = std::move(previous);
    }
    else if (previous && !previous->ok() && previous->key == plan.keys[i] && !retryFailed)
    {
      plan.actions[i] = PlanAction::FailedBefore;
      plan.results[i] = std::move(previous);
    }
  }
  return plan;
}

std::string progressLine(double fraction, const std::string& stage)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", fraction);
  return std::string("progress ") + buf + " " + stage;
}

bool parseProgressLine(const std::string& line, double& fraction, std::string& stage)
{
  if (line.rfind("progress ", 0) != 0)
    return false;
  std::istringstream in(line.substr(9));
  if (!(in >> fraction))
    return false;
  std::getline(in >> std::ws, stage);
  return true;
}

bool runLocalEngine(BatchPlan& plan, const EngineOptions& options, const BatchObserver& observer)
{
  struct Running
  {
    int index;
    ChildProcess child;
    std::string pending;
    std::ofstream log;
  };
  std::vector<int> queue = plan.indicesOf(PlanAction::Run);
  std::size_t next = 0;
  std::vector<Running> running;
  bool allOk = true;
  fs::create_directories(options.outDir / "logs");
  auto finish = [&](int i, BridgeResult r)
  {
    allOk = allOk && r.ok();
    if (observer.finished)
      observer.finished(i, r);
    plan.results[i] = std::move(r);
  };
  while (next < queue.size() || !running.empty())
  {
    while (next < queue.size() && running.size() < std::size_t(std::max(1, options.jobs)))
    {
      const int i = queue[next++];
      const BridgeEntry& entry = plan.manifest.bridges[i];
      const BridgePaths paths = bridgePaths(options.outDir, entry.name);
      try
      {
        Running r{ i, ChildProcess(bridgeCommand(options, entry.name), paths.log), {}, {} };
        r.log.open(paths.log, std::ios::app);
        running.push_back(std::move(r));
        if (observer.started)
          observer.started(i);
      }
      catch (const Error& e)
      {
        finish(i, recordFailure(entry, options.outDir, plan.keys[i], e.what()));
      }
    }
    if (running.empty())
      continue;
    std::vector<pollfd> fds;
    for (const Running& r : running)
      fds.push_back({ r.child.stdoutFd(), POLLIN, 0 });
    ::poll(fds.data(), fds.size(), 500);
    for (std::size_t k = 0; k < running.size();)
    {
      Running& r = running[k];
      bool open = true;
      if (fds[k].revents)
        open = r.child.readAvailable(r.pending);
      for (std::size_t eol; (eol = r.pending.find('\n')) != std::string::npos;)
      {
        const std::string line = r.pending.substr(0, eol);
        r.pending.erase(0, eol + 1);
        double fraction;
        std::string stage;
        if (parseProgressLine(line, fraction, stage))
        {
          if (observer.progress)
            observer.progress(r.index, fraction, stage);
        }
        else
          r.log << line << '\n' << std::flush;
      }
      if (open)
      {
        ++k;
        continue;
      }
      const CommandOutput status = r.child.wait();
      const int i = r.index;
      fds.erase(fds.begin() + static_cast<long>(k));
      running.erase(running.begin() + static_cast<long>(k));
      finish(i, gather(plan, i, options.outDir, "the bridge process ended (" + status.describe() + ")"));
    }
  }
  return allOk;
}

bool runSlurmEngine(BatchPlan& plan, const EngineOptions& options, const BatchObserver& observer,
  fs::path* scriptOut)
{
  const std::vector<int> indices = plan.indicesOf(PlanAction::Run);
  if (indices.empty())
    return true;
  const fs::path slurmDir = options.outDir / "slurm";
  fs::create_directories(slurmDir);
  fs::create_directories(options.outDir / "logs");
  SlurmJobScript job;
  job.executable = options.executable;
  job.runOneArguments = options.runOneArguments;
  for (const BridgeEntry& e : plan.manifest.bridges)
    job.names.push_back(e.name);
  job.indices = indices;
  job.logDir = options.outDir / "logs";
  job.resources = options.slurm;
  int number = 1;
  while (fs::exists(slurmDir / ("batch-" + std::to_string(number) + ".sbatch")))
    ++number;
  const fs::path script = slurmDir / ("batch-" + std::to_string(number) + ".sbatch");
  writeFileAtomically(script, sbatchScript(job));
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  if (scriptOut)
    *scriptOut = script;
  if (options.dryRun)
    return true;

  bool allOk = true;
  auto finish = [&](int i, BridgeResult r)
  {
    allOk = allOk && r.ok();
    if (observer.finished)
      observer.finished(i, r);
    plan.results[i] = std::move(r);
  };
  const CommandOutput submitted = runCommand({ options.sbatch, "--parsable", script.string() });
  const std::optional<std::uint64_t> jobId =
    submitted.succeeded() ? parseSbatchJobId(submitted.output) : std::nullopt;
  if (!jobId)
  {
    std::string why = options.sbatch + " " +
      (submitted.started ? "refused the job (" + submitted.describe() + ")" : submitted.describe());
    if (!firstLines(submitted.output).empty())
      why += ": " + firstLines(submitted.output);
    why += "; the script is " + script.lexically_relative(options.outDir).generic_string();
    for (int i : indices)
      finish(i, recordFailure(plan.manifest.bridges[i], options.outDir, plan.keys[i], why));
    return false;
  }
  say(observer, "submitted Slurm job " + std::to_string(*jobId) + " (array " +
    arraySpec(indices) + ", script " + script.string() + ")");

  // Follow: squeue lists the job until every task has ended.
  const std::string id = std::to_string(*jobId);
  std::map<int, bool> seenRunning, reported;
  int squeueFailures = 0;
  for (;;)
  {
    const CommandOutput q = runCommand({ options.squeue, "-h", "-o", "%i %T", "-j", id });
    if (!q.succeeded())
    {
      if (q.output.find("Invalid job id") != std::string::npos || ++squeueFailures >= 5)
        break; // the job has left the queue (or squeue cannot tell us any more)
    }
    else
    {
      squeueFailures = 0;
      if (!squeueListsJob(q.output, *jobId))
        break;
      std::istringstream lines(q.output);
      std::string task, state;
      while (lines >> task >> state)
      {
        const std::string prefix = id + "_";
        if (state != "RUNNING" || task.rfind(prefix, 0) != 0)
          continue;
        try
        {
          const int i = std::stoi(task.substr(prefix.size()));
          if (!seenRunning[i] && observer.started)
            observer.started(i);
          seenRunning[i] = true;
        }
        catch (const std::exception&)
        {
        }
      }
    }
    for (int i : indices)
      if (!reported[i] && fs::exists(bridgePaths(options.outDir, plan.manifest.bridges[i].name).result))
      {
        reported[i] = true;
        if (observer.progress)
          observer.progress(i, 1.0, "done");
      }
    std::this_thread::sleep_for(std::chrono::duration<double>(options.pollSeconds));
  }

  std::map<int, std::string> states;
  const CommandOutput accounting =
    runCommand({ options.sacct, "-X", "-n", "-P", "-o", "JobID,State,ExitCode", "-j", id });
  if (accounting.succeeded())
    states = parseSacctStates(accounting.output, *jobId);
  if (states.empty())
  {
    const CommandOutput control = runCommand({ options.scontrol, "-o", "show", "job", id });
    if (control.succeeded())
      states = parseScontrolStates(control.output, *jobId);
  }
  for (int i : indices)
  {
    const auto it = states.find(i);
    const std::string how = "Slurm task " + id + "_" + std::to_string(i) + " ended " +
      (it != states.end() ? it->second : std::string("(state unknown to sacct and scontrol)"));
    const fs::path slurmLog = options.outDir / "logs" / ("slurm-" + id + "_" + std::to_string(i) + ".log");
    finish(i, gather(plan, i, options.outDir, how, slurmLog));
  }
  return allOk;
}

} // namespace trestle::batch
