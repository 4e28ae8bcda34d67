#pragma once
// How far a confidence is from the accuracy it promises: points binned by confidence (equal
// bins over [0, 1]); the expected calibration error is the point-weighted mean over the bins of
// |accuracy - mean confidence| (Guo et al., "On Calibration of Modern Neural Networks", 2017).

#include <cstddef>
#include <vector>

namespace trestle
{

class Reliability
{
public:
  explicit Reliability(int bins = 15);
  /// `weight` points of this confidence, of which `correct` were right.
  void add(double confidence, double weight, double correct) noexcept;
  /// Expected calibration error in [0, 1]; 0 when nothing was added.
  double expectedCalibrationError() const noexcept;
  double totalWeight() const noexcept;
  int bins() const noexcept { return static_cast<int>(weight_.size()); }
  /// Per bin: points, accuracy and mean confidence (0 for an empty bin).
  double binWeight(int b) const noexcept { return weight_[b]; }
  double binAccuracy(int b) const noexcept;
  double binConfidence(int b) const noexcept;

private:
  std::vector<double> weight_, correct_, confidence_;
};

} // namespace trestle
