#include "core/eval/Reliability.h"

#include <algorithm>
#include <cmath>

namespace trestle
{

Reliability::Reliability(int bins)
  : weight_(static_cast<std::size_t>(std::max(1, bins)), 0.0)
  , correct_(weight_.size(), 0.0)
  , confidence_(weight_.size(), 0.0)
{
}

void Reliability::add(double confidence, double weight, double correct) noexcept
{
  if (!(weight > 0) || !std::isfinite(confidence))
    return;
  const int n = bins();
  const int b = std::clamp(static_cast<int>(confidence * n), 0, n - 1);
  weight_[b] += weight;
  correct_[b] += correct;
  confidence_[b] += confidence * weight;
}

double Reliability::totalWeight() const noexcept
{
  double total = 0;
  for (double w : weight_)
    total += w;
  return total;
}

double Reliability::binAccuracy(int b) const noexcept
{
  return weight_[b] > 0 ? correct_[b] / weight_[b] : 0.0;
}

double Reliability::binConfidence(int b) const noexcept
{
  return weight_[b] > 0 ? confidence_[b] / weight_[b] : 0.0;
}

double Reliability::expectedCalibrationError() const noexcept
{
  const double total = totalWeight();
  if (!(total > 0))
    return 0.0;
  double error = 0;
  for (int b = 0; b < bins(); ++b)
    if (weight_[b] > 0)
      error += std::abs(correct_[b] - confidence_[b]) / total;
  return error;
}

} // namespace trestle
