#include "core/eval/OracleAnnotator.h"

#include "core/labels/BrushStroke.h"
#include "core/labels/LabelHistory.h"
#include "core/labels/SuperpointIndex.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <unordered_set>

namespace trestle
{
namespace
{

/// Per-superpoint confusion counts of one level: conf[(s * bins + truth) * bins + label], with
/// `bins - 1` standing for every label that is not a class (unlabelled).
struct LevelCounts
{
  int level = 0;
  std::uint32_t count = 0;
  std::vector<std::uint32_t> conf;
  std::vector<std::uint64_t> adjacencyOffset; ///< CSR of the superpoint graph, both directions
  std::vector<std::uint32_t> adjacency;
  const float* centroid = nullptr;
};

struct Candidate
{
  std::int64_t gain = 0;
  std::uint8_t truthClass = 0;
};

struct Stroke
{
  int level = -1;
  std::uint8_t classId = 0;
  std::uint8_t fromClass = kUnlabelled; ///< level 0: the label repainted
  std::int64_t gain = 0;
  std::vector<std::uint32_t> superpoints; ///< level >= 1; level 0: the one level-1 superpoint
};

class Oracle
{
public:
  Oracle(const Partition& partition,
         const std::uint8_t* truth,
         std::size_t count,
         std::vector<std::uint8_t>& labels,
         const OracleSettings& settings)
    : partition_(partition)
    , truth_(truth)
    , count_(count)
    , labels_(labels)
    , settings_(settings)
    , index_(partition)
  {
    int maxClass = 0;
    for (std::size_t i = 0; i < count; ++i)
    {
      if (truth[i] != kUnlabelled)
        maxClass = std::max(maxClass, int(truth[i]));
      if (labels[i] != kUnlabelled)
        maxClass = std::max(maxClass, int(labels[i]));
    }
    classes_ = maxClass + 1;
    bins_ = classes_ + 1;
    levels_.resize(partition.levelCount());
    for (std::size_t l = 0; l < levels_.size(); ++l)
    {
      LevelCounts& c = levels_[l];
      const PartitionLevel& pl = partition.levels[l];
      c.level = int(l + 1);
      c.count = pl.count;
      c.conf.assign(std::size_t(pl.count) * bins_ * bins_, 0);
      c.centroid = pl.centroid.data();
      c.adjacencyOffset.assign(std::size_t(pl.count) + 1, 0);
      for (std::size_t e = 0; e < pl.graph.edgeCount(); ++e)
      {
        ++c.adjacencyOffset[pl.graph.source[e] + 1];
        ++c.adjacencyOffset[pl.graph.target[e] + 1];
      }
      for (std::uint32_t s = 0; s < pl.count; ++s)
        c.adjacencyOffset[s + 1] += c.adjacencyOffset[s];
      c.adjacency.resize(c.adjacencyOffset.back());
      std::vector<std::uint64_t> cursor(c.adjacencyOffset.begin(), c.adjacencyOffset.end() - 1);
      for (std::size_t e = 0; e < pl.graph.edgeCount(); ++e)
      {
        c.adjacency[cursor[pl.graph.source[e]]++] = pl.graph.target[e];
        c.adjacency[cursor[pl.graph.target[e]]++] = pl.graph.source[e];
      }
    }
    for (std::size_t i = 0; i < count; ++i)
    {
      if (truth[i] == kUnlabelled)
        continue;
      ++labelled_;
      if (labels[i] == truth[i])
        ++correct_;
      for (LevelCounts& c : levels_)
        ++c.conf[cell(c, index_.superpointOf(std::uint32_t(i), c.level), truth[i], labels[i])];
    }
  }

  double accuracy() const { return labelled_ ? double(correct_) / double(labelled_) : 1.0; }
  std::uint64_t labelled() const { return labelled_; }

  /// The best stroke over all levels (level -1 when none gains anything).
  Stroke bestStroke() const
  {
    Stroke best;
    for (auto it = levels_.rbegin(); it != levels_.rend(); ++it)
    {
      Stroke s = bestAtLevel(*it);
      if (s.level >= 0 && s.gain > best.gain)
        best = std::move(s);
    }
    if (settings_.pointLevel)
    {
      Stroke s = bestPointStroke();
      if (s.level >= 0 && s.gain > best.gain)
        best = std::move(s);
    }
    return best;
  }

  /// Paints `stroke` as one BrushStroke commit; returns what it changed.
  OracleStrokeRecord apply(const Stroke& stroke, LabelHistory& history)
  {
    BrushSettings brush;
    brush.classId = stroke.classId;
    brush.level = stroke.level;
    brush.pick = SuperpointPick::AnyHit;
    std::vector<std::uint32_t> dab;
    if (stroke.level >= 1)
    {
      // One point of each superpoint under the brush: AnyHit grows them to whole superpoints.
      for (std::uint32_t s : stroke.superpoints)
        dab.push_back(*index_.pointsOf(stroke.level, s).begin());
    }
    else
    {
      brush.onlyFrom = stroke.fromClass;
      if (levels_.empty())
      {
        for (std::size_t i = 0; i < count_; ++i)
          if (truth_[i] == stroke.classId && labels_[i] == stroke.fromClass)
            dab.push_back(std::uint32_t(i));
      }
      else
        for (std::uint32_t p : index_.pointsOf(1, stroke.superpoints.front()))
          if (truth_[p] == stroke.classId && labels_[p] == stroke.fromClass)
            dab.push_back(p);
    }
    BrushStroke brushStroke(levels_.empty() ? nullptr : &index_, count_, brush);
    brushStroke.add(dab);
    const LabelEdit* edit = brushStroke.commit(history);
    OracleStrokeRecord record;
    record.level = stroke.level;
    record.classId = stroke.classId;
    record.superpoints = std::uint32_t(stroke.level >= 1 ? stroke.superpoints.size() : 0);
    if (!edit)
      return record;
    for (std::size_t k = 0; k < edit->points.size(); ++k)
    {
      const std::uint32_t p = edit->points[k];
      const std::uint8_t t = truth_[p];
      if (t == kUnlabelled)
        continue;
      const std::uint8_t before = edit->previous[k], after = edit->newClass;
      if (before == t)
      {
        ++record.broken;
        --correct_;
      }
      if (after == t)
      {
        ++record.fixed;
        ++correct_;
      }
      for (LevelCounts& c : levels_)
      {
        const std::uint32_t s = index_.superpointOf(p, c.level);
        --c.conf[cell(c, s, t, before)];
        ++c.conf[cell(c, s, t, after)];
      }
    }
    record.accuracyAfter = accuracy();
    return record;
  }

private:
  int labelBin(std::uint8_t label) const { return label < classes_ ? int(label) : classes_; }
  std::size_t cell(const LevelCounts& c, std::uint32_t s, std::uint8_t t, std::uint8_t label) const
  {
    (void)c;
    return (std::size_t(s) * bins_ + t) * bins_ + labelBin(label);
  }

  Candidate candidate(const LevelCounts& c, std::uint32_t s) const
  {
    const std::uint32_t* m = &c.conf[std::size_t(s) * bins_ * bins_];
    std::uint64_t size = 0, right = 0, bestTruth = 0;
    int major = 0;
    for (int t = 0; t < classes_; ++t)
    {
      std::uint64_t row = 0;
      for (int l = 0; l < bins_; ++l)
        row += m[t * bins_ + l];
      size += row;
      right += m[t * bins_ + t];
      if (row > bestTruth)
      {
        bestTruth = row;
        major = t;
      }
    }
    Candidate out;
    if (size == 0 || double(size - right) <= settings_.mostlyWrong * double(size) ||
        double(bestTruth) < settings_.minPurity * double(size))
      return out;
    const std::uint64_t fixes = bestTruth - m[major * bins_ + major];
    const std::uint64_t breaks = right - m[major * bins_ + major];
    out.gain = std::int64_t(fixes) - std::int64_t(breaks);
    out.truthClass = std::uint8_t(major);
    return out;
  }

  Stroke bestAtLevel(const LevelCounts& c) const
  {
    Stroke stroke;
    std::uint32_t seed = 0;
    Candidate seedCandidate;
    for (std::uint32_t s = 0; s < c.count; ++s)
    {
      const Candidate k = candidate(c, s);
      if (k.gain > seedCandidate.gain)
      {
        seedCandidate = k;
        seed = s;
      }
    }
    if (seedCandidate.gain <= 0)
      return stroke;
    // Grow over adjacent candidates of the same class within the brush footprint.
    stroke.level = c.level;
    stroke.classId = seedCandidate.truthClass;
    stroke.gain = seedCandidate.gain;
    stroke.superpoints.push_back(seed);
    std::unordered_set<std::uint32_t> visited{ seed };
    std::deque<std::uint32_t> queue{ seed };
    const float* o = c.centroid + 3 * std::size_t(seed);
    const double r2 = settings_.strokeRadius * settings_.strokeRadius;
    while (!queue.empty())
    {
      const std::uint32_t a = queue.front();
      queue.pop_front();
      for (std::uint64_t k = c.adjacencyOffset[a]; k < c.adjacencyOffset[a + 1]; ++k)
      {
        const std::uint32_t b = c.adjacency[k];
        if (!visited.insert(b).second)
          continue;
        const float* q = c.centroid + 3 * std::size_t(b);
        const double d2 = double(q[0] - o[0]) * (q[0] - o[0]) +
                          double(q[1] - o[1]) * (q[1] - o[1]) + double(q[2] - o[2]) * (q[2] - o[2]);
        if (d2 > r2)
          continue;
        const Candidate k2 = candidate(c, b);
        if (k2.gain <= 0 || k2.truthClass != stroke.classId)
          continue;
        stroke.gain += k2.gain;
        stroke.superpoints.push_back(b);
        queue.push_back(b);
      }
    }
    return stroke;
  }

  /// The largest (truth c, label w) error group inside one level-1 superpoint.
  Stroke bestPointStroke() const
  {
    Stroke stroke;
    if (levels_.empty())
    {
      // No superpoints: the whole cloud is one region.
      std::vector<std::uint64_t> pairs(std::size_t(bins_) * bins_, 0);
      for (std::size_t i = 0; i < count_; ++i)
        if (truth_[i] != kUnlabelled && labels_[i] != truth_[i])
          ++pairs[std::size_t(truth_[i]) * bins_ + labelBin(labels_[i])];
      const auto it = std::max_element(pairs.begin(), pairs.end());
      if (*it == 0)
        return stroke;
      stroke.level = 0;
      stroke.gain = std::int64_t(*it);
      stroke.classId = std::uint8_t((it - pairs.begin()) / bins_);
      const int w = int((it - pairs.begin()) % bins_);
      stroke.fromClass = w == classes_ ? kUnlabelled : std::uint8_t(w);
      return stroke;
    }
    const LevelCounts& c = levels_.front();
    std::uint64_t best = 0;
    for (std::uint32_t s = 0; s < c.count; ++s)
    {
      const std::uint32_t* m = &c.conf[std::size_t(s) * bins_ * bins_];
      for (int t = 0; t < classes_; ++t)
        for (int l = 0; l < bins_; ++l)
          if (l != t && m[t * bins_ + l] > best)
          {
            best = m[t * bins_ + l];
            stroke.level = 0;
            stroke.classId = std::uint8_t(t);
            stroke.fromClass = l == classes_ ? kUnlabelled : std::uint8_t(l);
            stroke.superpoints.assign(1, s);
          }
    }
    stroke.gain = std::int64_t(best);
    return stroke;
  }

  const Partition& partition_;
  const std::uint8_t* truth_;
  std::size_t count_;
  std::vector<std::uint8_t>& labels_;
  OracleSettings settings_;
  SuperpointIndex index_;
  int classes_ = 1, bins_ = 2;
  std::vector<LevelCounts> levels_;
  std::uint64_t labelled_ = 0, correct_ = 0;
};

} // namespace

OracleResult runOracleAnnotator(const Partition& partition,
                                const std::uint8_t* truth,
                                std::size_t count,
                                std::vector<std::uint8_t>& labels,
                                const OracleSettings& settings,
                                Progress* progress)
{
  if (labels.empty())
    labels.assign(count, kUnlabelled);
  if (labels.size() != count)
    throw Error("oracle: the starting labelling has " + std::to_string(labels.size()) +
                " points, the truth " + std::to_string(count));
  if (partition.cloudPointCount != count || partition.voxels.pointToVoxel.size() != count)
    throw Error("oracle: the partition covers " + std::to_string(partition.cloudPointCount) +
                " points, the truth " + std::to_string(count));
  if (count && !truth)
    throw Error("oracle: no truth labels");
  if (!(settings.targetAccuracy > 0 && settings.targetAccuracy <= 1))
    throw Error("oracle: the target accuracy must be in (0, 1]");

  Oracle oracle(partition, truth, count, labels, settings);
  LabelHistory history(labels.data(), labels.size());
  OracleResult result;
  result.strokesPerLevel.assign(partition.levelCount() + 1, 0);
  result.labelledPoints = oracle.labelled();
  result.startAccuracy = oracle.accuracy();
  const double start = result.startAccuracy;
  while (oracle.accuracy() < settings.targetAccuracy && result.strokes < settings.maxStrokes)
  {
    throwIfCancelled(progress);
    const Stroke stroke = oracle.bestStroke();
    if (stroke.level < 0)
      break;
    const OracleStrokeRecord record = oracle.apply(stroke, history);
    if (record.fixed == 0 && record.broken == 0)
      break; // nothing changed: stop rather than loop
    ++result.strokes;
    ++result.strokesPerLevel[std::size_t(stroke.level)];
    result.log.push_back(record);
    if (progress && settings.targetAccuracy > start)
      reportProgress(
        progress,
        std::clamp((oracle.accuracy() - start) / (settings.targetAccuracy - start), 0.0, 1.0));
  }
  result.finalAccuracy = oracle.accuracy();
  result.reachedTarget = result.finalAccuracy >= settings.targetAccuracy;
  return result;
}

} // namespace trestle
