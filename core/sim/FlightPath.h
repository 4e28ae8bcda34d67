#pragma once
// The UAV's flight: waypoints flown at constant speed. planFlightPath() lays out the paper's
// path (Fig. 3): along one side of the bridge, under the deck past every substructure unit, and
// along the other side, 3–4 m from the superstructure and 1–2 m from the substructure.
// checkAndRepair() moves any part of a path that would hit the scene and says so.

#include "core/sim/BridgeLayout.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace trestle::sim
{

class RayCaster;

using Point3 = std::array<double, 3>;

struct FlightPlanOptions
{
  double speed = 2.5; ///< m/s (the paper: 2–3)
  double superstructureDistance = 3.5; ///< m (the paper: 3–4)
  double substructureDistance = 1.5; ///< m (the paper: 1–2)
  double runOut = 12; ///< m flown past each bridge end on the side passes
  double minGroundHeight = 1.5; ///< m above whatever is below
};

class FlightPath
{
public:
  FlightPath() = default;
  FlightPath(std::vector<Point3> waypoints, double speed);

  const std::vector<Point3>& waypoints() const noexcept { return waypoints_; }
  double speed() const noexcept { return speed_; }
  double length() const noexcept { return cumulative_.empty() ? 0 : cumulative_.back(); }
  double duration() const noexcept { return speed_ > 0 ? length() / speed_ : 0; }
  /// Position after `seconds` of flight (clamped to the ends).
  Point3 position(double seconds) const noexcept;
  /// Unit horizontal direction of travel at `seconds`, smoothed over ±1.5 s so turns are gradual.
  std::array<double, 2> heading(double seconds) const noexcept;

  /// Moves waypoints so that no segment passes through geometry and every point of the path keeps
  /// `clearance` metres from it: each offending segment is shifted by the smallest of a fixed set
  /// of offsets that frees it. Returns one warning per repair (empty = the path was fine); when no
  /// offset frees a segment the warning says so and the segment is left as it was.
  std::vector<std::string> checkAndRepair(const RayCaster& caster, double clearance);

  /// Smallest distance from the point to geometry seen along 26 directions (capped at `cap`).
  static double probeClearance(const RayCaster& caster, const Point3& p, double cap);

  /// Waypoints as CSV text "x,y,z" (with a header line).
  std::string toCsv() const;

private:
  void rebuild();
  bool segmentFree(const RayCaster& caster, const Point3& a, const Point3& b, double clearance) const;

  std::vector<Point3> waypoints_;
  std::vector<double> cumulative_;
  double speed_ = 2.5;
};

/// The paper's path over `layout`; uses the caster to keep minGroundHeight above the ground.
FlightPath planFlightPath(const BridgeLayout& layout, const RayCaster& caster,
  const FlightPlanOptions& options);

} // namespace trestle::sim
