#pragma once
// The pose error a LiDAR-inertial SLAM such as LIO-SAM leaves in a registered cloud: a slow,
// bounded drift (loop closures keep it from growing without limit) plus a small independent
// misalignment of every scan. Applied as a rigid motion about the sensor position.

#include <array>
#include <cstdint>

namespace trestle::sim
{

struct RegistrationErrorModel
{
  bool enabled = true;
  double driftTranslation = 0.03; ///< m, amplitude of the slow drift per horizontal axis
  double driftVertical = 0.015; ///< m
  double driftRotationDeg = 0.03; ///< amplitude of the slow attitude drift
  double driftPeriod = 90; ///< s, the slowest drift period
  double scanTranslationSigma = 0.004; ///< m, per-scan misalignment
  double scanRotationSigmaDeg = 0.01;
};

/// A small rigid error: rotation vector (radians) and translation (m).
struct PoseError
{
  std::array<double, 3> rotation{ 0, 0, 0 };
  std::array<double, 3> translation{ 0, 0, 0 };
};

class RegistrationError
{
public:
  RegistrationError(const RegistrationErrorModel& model, std::uint64_t seed);
  /// The error at time `t` for scan (rotation) number `scan`; deterministic in (seed, t, scan).
  PoseError at(double t, std::uint64_t scan) const noexcept;

private:
  RegistrationErrorModel model_;
  std::uint64_t seed_;
  double phase_[6][2];
};

} // namespace trestle::sim
