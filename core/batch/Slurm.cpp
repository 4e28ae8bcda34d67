#include "core/batch/Slurm.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <regex>
#include <sstream>

namespace trestle::batch
{
namespace
{

/// Measured for `trestle-cli batch` bridge processes on generated bridges (docs/benchmarks.md,
/// "Batch"): peak resident bytes = base + per point (0.2 M and 3.5 M points), and seconds per
/// point of a bridge with 2 threads on a shared 2-core machine.
constexpr double kBaseBytes = 260e6;
constexpr double kBytesPerPoint = 182.0;
constexpr double kSecondsPerPoint = 11e-6;

std::string quoteShell(const std::string& s)
{
  std::string out = "'";
  for (char c : s)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void expandTaskField(const std::string& field, std::uint64_t jobId, const std::string& state,
  std::map<int, std::string>& out)
{
  const std::string prefix = std::to_string(jobId) + "_";
  if (field.rfind(prefix, 0) != 0)
    return;
  std::string rest = field.substr(prefix.size());
  if (!rest.empty() && rest.front() == '[')
  {
    rest = rest.substr(1, rest.find(']') - 1);
    const auto percent = rest.find('%');
    if (percent != std::string::npos)
      rest = rest.substr(0, percent);
    std::stringstream ranges(rest);
    std::string range;
    while (std::getline(ranges, range, ','))
    {
      const auto dash = range.find('-');
      try
      {
        const int a = std::stoi(range.substr(0, dash));
        const int b = dash == std::string::npos ? a : std::stoi(range.substr(dash + 1));
        for (int i = a; i <= b; ++i)
          out[i] = state;
      }
      catch (const std::exception&)
      {
      }
    }
    return;
  }
  if (rest.empty() || !std::all_of(rest.begin(), rest.end(), [](unsigned char c) { return std::isdigit(c); }))
    return; // a job step (42_3.batch) or something else
  out[std::stoi(rest)] = state;
}

} // namespace

SlurmResources defaultSlurmResources(std::uint64_t maxPoints)
{
  SlurmResources r;
  const double bytes = 2.0 * (kBaseBytes + kBytesPerPoint * double(maxPoints));
  r.memoryMb = std::max(1024, static_cast<int>(std::ceil(bytes / (1024.0 * 1024.0) / 256.0)) * 256);
  r.minutes = std::max(10, static_cast<int>(std::ceil(4.0 * kSecondsPerPoint * double(maxPoints) / 60.0)));
  r.cpusPerTask = 2;
  return r;
}

std::uint64_t estimatePoints(const std::filesystem::path& file, std::uint64_t bytes)
{
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  const double perPoint = ext == ".laz" ? 2.0 : ext == ".las" ? 20.0 : ext == ".ply" || ext == ".pcd" ? 12.0 : 15.0;
  return static_cast<std::uint64_t>(std::ceil(double(bytes) / perPoint));
}

std::string arraySpec(std::vector<int> indices)
{
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::string out;
  for (std::size_t i = 0; i < indices.size();)
  {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1)
      ++j;
    if (!out.empty())
      out += ',';
    out += std::to_string(indices[i]);
    if (j > i)
      out += "-" + std::to_string(indices[j]);
    i = j + 1;
  }
  return out;
}

std::string sbatchScript(const SlurmJobScript& job)
{
  const SlurmResources& r = job.resources;
  std::string s = "#!/bin/bash\n";
  s += "# Written by trestle-cli batch: one array task per bridge (index = manifest index).\n";
  s += "#SBATCH --job-name=" + job.jobName + "\n";
  s += "#SBATCH --array=" + arraySpec(job.indices) + "\n";
  if (!r.partition.empty())
    s += "#SBATCH --partition=" + r.partition + "\n";
  s += "#SBATCH --time=" + std::to_string(r.minutes / 60) + ":" +
    (r.minutes % 60 < 10 ? "0" : "") + std::to_string(r.minutes % 60) + ":00\n";
  s += "#SBATCH --mem=" + std::to_string(r.memoryMb) + "M\n";
  s += "#SBATCH --cpus-per-task=" + std::to_string(r.cpusPerTask) + "\n";
  s += "#SBATCH --ntasks=1\n";
  s += "#SBATCH --output=" + (job.logDir / "slurm-%A_%a.log").string() + "\n";
  s += "set -euo pipefail\n";
  s += "names=(";
  for (const std::string& n : job.names)
    s += " " + quoteShell(n);
  s += " )\n";
  s += "name=${names[$SLURM_ARRAY_TASK_ID]}\n";
  s += "exec " + quoteShell(job.executable.string()) + " batch";
  for (const std::string& a : job.runOneArguments)
    s += " " + quoteShell(a);
  s += " --threads \"${SLURM_CPUS_PER_TASK:-" + std::to_string(r.cpusPerTask) + "}\"";
  s += " --quiet --run-one \"$name\" > " + quoteShell(job.logDir.string()) + "/\"$name.log\" 2>&1\n";
  return s;
}

std::optional<std::uint64_t> parseSbatchJobId(const std::string& output)
{
  static const std::regex submitted(R"(Submitted batch job (\d+))");
  static const std::regex parsable(R"(^\s*(\d+)(;\S*)?\s*$)");
  std::smatch m;
  if (std::regex_search(output, m, submitted) || std::regex_match(output, m, parsable))
    return std::stoull(m[1].str());
  return std::nullopt;
}

std::map<int, std::string> parseSacctStates(const std::string& output, std::uint64_t jobId)
{
  std::map<int, std::string> out;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line))
  {
    const auto bar = line.find('|');
    if (bar == std::string::npos)
      continue;
    std::string state = line.substr(bar + 1);
    state = state.substr(0, state.find('|'));
    state = state.substr(0, state.find(' ')); // "CANCELLED by 0"
    expandTaskField(line.substr(0, bar), jobId, state, out);
  }
  return out;
}

std::map<int, std::string> parseScontrolStates(const std::string& output, std::uint64_t jobId)
{
  std::map<int, std::string> out;
  static const std::regex arrayJob(R"(\bArrayJobId=(\d+))");
  static const std::regex taskId(R"(\bArrayTaskId=(\S+))");
  static const std::regex jobState(R"(\bJobState=(\S+))");
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line))
  {
    std::smatch a, t, s;
    if (!std::regex_search(line, a, arrayJob) || std::stoull(a[1].str()) != jobId ||
      !std::regex_search(line, t, taskId) || !std::regex_search(line, s, jobState))
      continue;
    std::string field = std::to_string(jobId) + "_" + t[1].str();
    if (t[1].str().find_first_not_of("0123456789") != std::string::npos)
      field = std::to_string(jobId) + "_[" + t[1].str() + "]";
    expandTaskField(field, jobId, s[1].str(), out);
  }
  return out;
}

bool squeueListsJob(const std::string& output, std::uint64_t jobId)
{
  const std::string id = std::to_string(jobId);
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line))
  {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos)
      continue;
    line = line.substr(first);
    line = line.substr(0, line.find_first_of(" \t")); // the job id column
    if (line == id || line.rfind(id + "_", 0) == 0)
      return true;
  }
  return false;
}

} // namespace trestle::batch
