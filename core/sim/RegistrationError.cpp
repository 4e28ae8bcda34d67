#include "core/sim/RegistrationError.h"

#include "core/sim/Random.h"

#include <cmath>

namespace trestle::sim
{
namespace
{
constexpr double kTwoPi = 6.283185307179586;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
} // namespace

RegistrationError::RegistrationError(const RegistrationErrorModel& model, std::uint64_t seed)
  : model_(model)
  , seed_(mixSeed(seed ^ 0x5eedull))
{
  SceneRandom r(seed_);
  for (auto& axis : phase_)
    for (double& p : axis)
      p = r.uniform(0, kTwoPi);
}

PoseError RegistrationError::at(double t, std::uint64_t scan) const noexcept
{
  PoseError e;
  if (!model_.enabled)
    return e;
  // Two incommensurate slow periods per axis: smooth, bounded, not periodic over a flight.
  auto drift = [&](int axis) {
    const double p1 = model_.driftPeriod, p2 = model_.driftPeriod * 0.381966;
    return 0.75 * std::sin(kTwoPi * t / p1 + phase_[axis][0]) +
      0.25 * std::sin(kTwoPi * t / p2 + phase_[axis][1]);
  };
  FastRandom r(streamSeed(seed_, scan));
  const double rs = model_.scanRotationSigmaDeg * kDeg;
  for (int k = 0; k < 3; ++k)
    e.rotation[k] = model_.driftRotationDeg * kDeg * drift(k) + rs * r.normal();
  e.translation[0] = model_.driftTranslation * drift(3) + model_.scanTranslationSigma * r.normal();
  e.translation[1] = model_.driftTranslation * drift(4) + model_.scanTranslationSigma * r.normal();
  e.translation[2] = model_.driftVertical * drift(5) + model_.scanTranslationSigma * r.normal();
  return e;
}

} // namespace trestle::sim
