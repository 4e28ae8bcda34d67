#include "core/model/Calibration.h"

#include "core/model/SuperpointTransformer.h"
#include "core/partition/Partition.h"
#include "core/util/Error.h"

#include <algorithm>
#include <cmath>

namespace trestle
{
namespace
{

/// Softmax of log(p) / T for one row, into `out`.
void temper(const float* p, int n, double temperature, double* out)
{
  double top = -1e300;
  for (int k = 0; k < n; ++k)
  {
    out[k] = std::log(std::max(static_cast<double>(p[k]), 1e-30)) / temperature;
    top = std::max(top, out[k]);
  }
  double sum = 0;
  for (int k = 0; k < n; ++k)
    sum += out[k] = std::exp(out[k] - top);
  for (int k = 0; k < n; ++k)
    out[k] /= sum;
}

} // namespace

void addCalibrationData(const Partition& partition, const SuperpointPrediction& prediction,
  const ClassSchema& schema, CalibrationData& data)
{
  const VoxelSet& voxels = partition.voxels;
  if (voxels.labelHistogram.empty())
    throw Error("calibration needs labelled clouds; a partition has no labels");
  const int classCount = static_cast<int>(schema.size());
  if (partition.levels.empty() || prediction.classCount != classCount ||
    prediction.probabilities.size() != static_cast<std::size_t>(partition.levels[0].count) * classCount)
    throw Error("calibration: the prediction belongs to another partition or schema");
  if (data.classCount != 0 && data.classCount != classCount)
    throw Error("calibration: clouds of different class counts");
  data.classCount = classCount;
  const std::size_t first = data.labelled.size();
  data.probabilities.insert(
    data.probabilities.end(), prediction.probabilities.begin(), prediction.probabilities.end());
  data.labelled.resize(data.probabilities.size(), 0.0f);
  const std::size_t stride = static_cast<std::size_t>(voxels.classCount) + 1;
  const auto& parent = partition.levels[0].parent;
  for (int k = 0; k < classCount; ++k)
  {
    const std::size_t bin = schema.classes()[k].id;
    if (bin + 1 >= stride)
      continue;
    for (std::uint32_t v = 0; v < voxels.count; ++v)
      data.labelled[first + static_cast<std::size_t>(parent[v]) * classCount + k] +=
        static_cast<float>(voxels.labelHistogram[v * stride + bin]);
  }
}

Reliability reliabilityAt(const CalibrationData& data, double temperature, int bins)
{
  Reliability reliability(bins);
  const int n = data.classCount;
  std::vector<double> q(static_cast<std::size_t>(n));
  for (std::size_t s = 0; s < data.superpoints(); ++s)
  {
    const float* counts = &data.labelled[s * n];
    double total = 0;
    for (int k = 0; k < n; ++k)
      total += counts[k];
    if (!(total > 0))
      continue;
    temper(&data.probabilities[s * n], n, temperature, q.data());
    const int best = static_cast<int>(std::max_element(q.begin(), q.end()) - q.begin());
    reliability.add(q[best], total, counts[best]);
  }
  return reliability;
}

double negativeLogLikelihood(const CalibrationData& data, double temperature)
{
  const int n = data.classCount;
  std::vector<double> q(static_cast<std::size_t>(n));
  double nll = 0, points = 0;
  for (std::size_t s = 0; s < data.superpoints(); ++s)
  {
    const float* counts = &data.labelled[s * n];
    bool any = false;
    for (int k = 0; k < n; ++k)
      any = any || counts[k] > 0;
    if (!any)
      continue;
    temper(&data.probabilities[s * n], n, temperature, q.data());
    for (int k = 0; k < n; ++k)
      if (counts[k] > 0)
      {
        nll -= counts[k] * std::log(std::max(q[k], 1e-30));
        points += counts[k];
      }
  }
  return points > 0 ? nll / points : 0.0;
}

TemperatureFit fitTemperature(const CalibrationData& data)
{
  if (!(reliabilityAt(data, 1.0).totalWeight() > 0))
    throw Error("calibration needs labelled points in the held-out clouds");
  TemperatureFit fit;
  fit.nllBefore = negativeLogLikelihood(data, 1.0);
  fit.eceBefore = reliabilityAt(data, 1.0).expectedCalibrationError();
  // The likelihood is unimodal in log T for a fixed prediction: golden-section search.
  double lo = std::log(0.05), hi = std::log(20.0);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
  double fa = negativeLogLikelihood(data, std::exp(a)), fb = negativeLogLikelihood(data, std::exp(b));
  for (int i = 0; i < 60; ++i)
  {
    if (fa < fb)
    {
      hi = b;
      b = a;
      fb = fa;
      a = hi - ratio * (hi - lo);
      fa = negativeLogLikelihood(data, std::exp(a));
    }
    else
    {
      lo = a;
      a = b;
      fa = fb;
      b = lo + ratio * (hi - lo);
      fb = negativeLogLikelihood(data, std::exp(b));
    }
  }
  fit.temperature = std::exp(0.5 * (lo + hi));
  fit.nllAfter = negativeLogLikelihood(data, fit.temperature);
  fit.eceAfter = reliabilityAt(data, fit.temperature).expectedCalibrationError();
  return fit;
}

} // namespace trestle
