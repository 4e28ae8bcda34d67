#include "core/sim/FlightPath.h"

#include "core/sim/RayCaster.h"
#include "core/util/Error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace trestle::sim
{

FlightPath::FlightPath(std::vector<Point3> waypoints, double speed)
  : waypoints_(std::move(waypoints))
  , speed_(speed)
{
  if (waypoints_.empty())
    throw Error("a flight path needs at least one waypoint");
  if (!(speed_ > 0))
    throw Error("the flight speed must be positive");
  rebuild();
}

void FlightPath::rebuild()
{
  cumulative_.assign(waypoints_.size(), 0.0);
  for (std::size_t i = 1; i < waypoints_.size(); ++i)
  {
    const auto& a = waypoints_[i - 1];
    const auto& b = waypoints_[i];
    cumulative_[i] = cumulative_[i - 1] +
      std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) + (b[2] - a[2]) * (b[2] - a[2]));
  }
}

Point3 FlightPath::position(double seconds) const noexcept
{
  if (waypoints_.empty())
    return { 0, 0, 0 };
  const double s = std::clamp(seconds * speed_, 0.0, length());
  auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  if (it == cumulative_.end())
    return waypoints_.back();
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());
  if (i == 0)
    return waypoints_.front();
  const double seg = cumulative_[i] - cumulative_[i - 1];
  const double t = seg > 0 ? (s - cumulative_[i - 1]) / seg : 0;
  const auto& a = waypoints_[i - 1];
  const auto& b = waypoints_[i];
  return { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
}

std::array<double, 2> FlightPath::heading(double seconds) const noexcept
{
  const Point3 a = position(seconds - 1.5), b = position(seconds + 1.5);
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::sqrt(dx * dx + dy * dy);
  if (len < 1e-6)
    return { 1, 0 };
  return { dx / len, dy / len };
}

double FlightPath::probeClearance(const RayCaster& caster, const Point3& p, double cap)
{
  double best = cap;
  const float o[3] = { float(p[0]), float(p[1]), float(p[2]) };
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k)
      {
        if (!i && !j && !k)
          continue;
        const float len = std::sqrt(float(i * i + j * j + k * k));
        const float d[3] = { i / len, j / len, k / len };
        const RayHit h = caster.cast(o, d, float(cap));
        if (h.hit)
          best = std::min(best, double(h.distance));
      }
  return best;
}

bool FlightPath::segmentFree(const RayCaster& caster, const Point3& a, const Point3& b, double clearance) const
{
  const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (len > 1e-6)
  {
    const float o[3] = { float(a[0]), float(a[1]), float(a[2]) };
    const float u[3] = { float(d[0] / len), float(d[1] / len), float(d[2] / len) };
    if (caster.cast(o, u, float(len)).hit)
      return false;
  }
  const int steps = std::max(1, static_cast<int>(std::ceil(len / 1.0)));
  for (int s = 0; s <= steps; ++s)
  {
    const double t = double(s) / steps;
    const Point3 p{ a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2] };
    if (probeClearance(caster, p, clearance) < clearance)
      return false;
  }
  return true;
}

std::vector<std::string> FlightPath::checkAndRepair(const RayCaster& caster, double clearance)
{
  std::vector<std::string> warnings;
  // Offsets tried in order of size: sideways, up, then down (never through the bridge).
  std::vector<Point3> offsets;
  for (double r : { 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0 })
    for (const Point3& dir : std::vector<Point3>{ { 0, 0, 1 }, { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 },
           { 0, -1, 0 }, { 0, 0, -1 } })
      offsets.push_back({ dir[0] * r, dir[1] * r, dir[2] * r });
  if (waypoints_.size() == 1)
    waypoints_.push_back(waypoints_.front());
  for (std::size_t i = 0; i + 1 < waypoints_.size(); ++i)
  {
    Point3& a = waypoints_[i];
    Point3& b = waypoints_[i + 1];
    if (segmentFree(caster, a, b, clearance))
      continue;
    bool fixed = false;
    for (const Point3& off : offsets)
    {
      const Point3 na{ a[0] + off[0], a[1] + off[1], a[2] + off[2] };
      const Point3 nb{ b[0] + off[0], b[1] + off[1], b[2] + off[2] };
      // The moved segment must be free and so must the link from the previous waypoint.
      if (!segmentFree(caster, na, nb, clearance))
        continue;
      if (i > 0 && !segmentFree(caster, waypoints_[i - 1], na, clearance))
        continue;
      char msg[256];
      std::snprintf(msg, sizeof msg,
        "flight path segment %zu (%.1f %.1f %.1f -> %.1f %.1f %.1f) would come within %.1f m of "
        "the scene; moved it by (%.1f %.1f %.1f) m",
        i, a[0], a[1], a[2], b[0], b[1], b[2], clearance, off[0], off[1], off[2]);
      warnings.emplace_back(msg);
      a = na;
      b = nb;
      fixed = true;
      break;
    }
    if (!fixed)
    {
      char msg[200];
      std::snprintf(msg, sizeof msg,
        "flight path segment %zu (%.1f %.1f %.1f -> %.1f %.1f %.1f) comes within %.1f m of the "
        "scene and no offset up to 8 m frees it; it is flown as it is",
        i, a[0], a[1], a[2], b[0], b[1], b[2], clearance);
      warnings.emplace_back(msg);
    }
  }
  rebuild();
  return warnings;
}

std::string FlightPath::toCsv() const
{
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(3);
  s << "x,y,z\n";
  for (const auto& p : waypoints_)
    s << p[0] << ',' << p[1] << ',' << p[2] << '\n';
  return s.str();
}

FlightPath planFlightPath(const BridgeLayout& L, const RayCaster& caster, const FlightPlanOptions& o)
{
  // Work in the bridge frame (along, across, z) and map back at the end.
  std::vector<Point3> w;
  const double left = L.acrossMin - o.superstructureDistance;
  const double right = L.acrossMax + o.superstructureDistance;
  // High enough that the lowest beams clear the parapets and reach the deck top.
  const double sideZ = L.topZ + 2.5;
  const double underZ = std::max(L.groundZ + o.minGroundHeight, L.bottomZ - 2.0);
  const double start = L.alongMin - o.runOut, end = L.alongMax + o.runOut;

  // 1. Along one side.
  w.push_back({ start, left, sideZ });
  w.push_back({ end, left, sideZ });
  // 2. Under the deck past every substructure unit, from the far end back.
  std::vector<double> lines;
  for (auto it = L.substructure.rbegin(); it != L.substructure.rend(); ++it)
  {
    const bool farEnd = it->alongMin > 0.5 * (L.alongMin + L.alongMax);
    if (!it->abutment || !farEnd)
      lines.push_back(it->alongMax + o.substructureDistance);
    if (!it->abutment || farEnd)
      lines.push_back(it->alongMin - o.substructureDistance);
  }
  std::sort(lines.begin(), lines.end(), std::greater<>());
  if (lines.empty())
    lines = { L.alongMax - 2.0, 0.5 * (L.alongMin + L.alongMax), L.alongMin + 2.0 };
  // Ground below a point, probed from just under the girders so that the deck itself is not
  // taken for ground.
  const double ceiling = L.bottomZ - 0.8;
  auto groundBelow = [&](double along, double across, double fromZ) {
    const float org[3] = { float(L.alongY ? across : along), float(L.alongY ? along : across), float(fromZ) };
    const float down[3] = { 0, 0, -1 };
    const RayHit h = caster.cast(org, down, 50.0f);
    return h.hit ? fromZ - h.distance : -1e9;
  };
  // A pass under the deck needs room between the ground and the girders. Where an embankment
  // or a valley wall fills that room (in front of a spill-through abutment, say), the pass moves
  // towards mid-span until it has room, and is left out when it finds none within 8 m.
  auto roomUnder = [&](double along) {
    double highest = -1e9;
    for (double c = left; c <= right; c += 1.0)
      highest = std::max(highest, groundBelow(along, c, ceiling));
    return highest + o.minGroundHeight + 0.8 <= ceiling;
  };
  const double middle = 0.5 * (L.alongMin + L.alongMax);
  std::vector<double> passes;
  for (const double x : lines)
  {
    const double towardMiddle = x < middle ? 1.0 : -1.0;
    for (int k = 0; k <= 8; ++k)
      if (roomUnder(x + towardMiddle * k))
      {
        passes.push_back(x + towardMiddle * k);
        break;
      }
  }
  if (!passes.empty())
    lines = std::move(passes);
  bool onLeft = true;
  w.push_back({ lines.front(), left, sideZ });
  for (double x : lines)
  {
    w.push_back({ x, onLeft ? left : right, underZ });
    w.push_back({ x, onLeft ? right : left, underZ });
    onLeft = !onLeft;
  }
  if (onLeft)
  {
    w.push_back({ lines.back(), left, underZ });
    w.push_back({ lines.back(), right, underZ });
  }
  // 3. Along the other side, back over the whole length.
  w.push_back({ lines.back(), right, sideZ });
  w.push_back({ start, right, sideZ });
  w.push_back({ end, right, sideZ });

  // Keep clear of the ground (embankment slopes in front of abutments, river banks): under the
  // deck, each segment is lifted to minGroundHeight above the highest ground found beneath it.
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
  {
    Point3& a = w[i];
    Point3& b = w[i + 1];
    if (a[2] >= L.bottomZ || b[2] >= L.bottomZ)
      continue;
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const int steps = std::max(1, static_cast<int>(std::ceil(len)));
    double highest = -1e9;
    for (int k = 0; k <= steps; ++k)
    {
      const double t = double(k) / steps;
      highest = std::max(highest, groundBelow(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), ceiling));
    }
    const double z = std::min(ceiling, highest + o.minGroundHeight);
    a[2] = std::max(a[2], z);
    b[2] = std::max(b[2], z);
  }
  if (L.alongY)
    for (Point3& p : w)
      std::swap(p[0], p[1]);
  // Drop consecutive duplicates.
  std::vector<Point3> unique;
  for (const Point3& p : w)
    if (unique.empty() || std::fabs(unique.back()[0] - p[0]) + std::fabs(unique.back()[1] - p[1]) +
          std::fabs(unique.back()[2] - p[2]) > 1e-6)
      unique.push_back(p);
  return FlightPath(std::move(unique), o.speed);
}

} // namespace trestle::sim
