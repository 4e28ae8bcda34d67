#include "core/labels/ClipRegion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace trestle
{

void ClipRegion::keepInside(const float* xyz, std::vector<std::uint32_t>& points) const
{
  if (!active())
    return;
  points.erase(std::remove_if(points.begin(),
                              points.end(),
                              [&](std::uint32_t p)
                              {
                                const float* q = xyz + 3 * std::size_t(p);
                                return !contains(q[0], q[1], q[2]);
                              }),
               points.end());
}

ClipRegion ClipRegion::boxIn(const double bounds[6], double fraction)
{
  ClipRegion r;
  r.shape = Shape::Box;
  for (int a = 0; a < 3; ++a)
  {
    const double mid = 0.5 * (bounds[2 * a] + bounds[2 * a + 1]);
    const double half = 0.5 * fraction * (bounds[2 * a + 1] - bounds[2 * a]);
    r.boxMin[a] = mid - half;
    r.boxMax[a] = mid + half;
  }
  return r;
}

ClipRegion ClipRegion::slabIn(const double bounds[6], double fraction)
{
  ClipRegion r;
  r.shape = Shape::Slab;
  r.normal = { 0, 0, 1 };
  r.slabMin = bounds[4];
  r.slabMax = bounds[4] + fraction * (bounds[5] - bounds[4]);
  return r;
}

void ClipRegion::moveFace(bool upper, double distance)
{
  double* lo = shape == Shape::Box ? &boxMin[2] : &slabMin;
  double* hi = shape == Shape::Box ? &boxMax[2] : &slabMax;
  if (!active())
    return;
  if (upper)
    *hi = std::max(*lo, *hi + distance);
  else
    *lo = std::min(*hi, *lo + distance);
}

void ClipRegion::translate(double dx, double dy, double dz)
{
  if (shape == Shape::Box)
  {
    const double d[3] = { dx, dy, dz };
    for (int a = 0; a < 3; ++a)
    {
      boxMin[a] += d[a];
      boxMax[a] += d[a];
    }
  }
  else if (shape == Shape::Slab)
  {
    const double along = normal[0] * dx + normal[1] * dy + normal[2] * dz;
    slabMin += along;
    slabMax += along;
  }
}

void ClipRegion::grow(double distance)
{
  if (shape == Shape::Box)
    for (int a = 0; a < 3; ++a)
    {
      const double mid = 0.5 * (boxMin[a] + boxMax[a]);
      boxMin[a] = std::min(mid, boxMin[a] - distance);
      boxMax[a] = std::max(mid, boxMax[a] + distance);
    }
  else if (shape == Shape::Slab)
  {
    const double mid = 0.5 * (slabMin + slabMax);
    slabMin = std::min(mid, slabMin - distance);
    slabMax = std::max(mid, slabMax + distance);
  }
}

std::string ClipRegion::toText(const std::array<double, 3>& origin) const
{
  char buffer[256];
  if (shape == Shape::Box)
    std::snprintf(buffer,
                  sizeof buffer,
                  "box %.17g %.17g %.17g %.17g %.17g %.17g",
                  boxMin[0] + origin[0],
                  boxMin[1] + origin[1],
                  boxMin[2] + origin[2],
                  boxMax[0] + origin[0],
                  boxMax[1] + origin[1],
                  boxMax[2] + origin[2]);
  else if (shape == Shape::Slab)
  {
    // A plane n.p = d in local coordinates is n.(p_world) = d + n.origin in world ones.
    const double shift = normal[0] * origin[0] + normal[1] * origin[1] + normal[2] * origin[2];
    std::snprintf(buffer,
                  sizeof buffer,
                  "slab %.17g %.17g %.17g %.17g %.17g",
                  normal[0],
                  normal[1],
                  normal[2],
                  slabMin + shift,
                  slabMax + shift);
  }
  else
    return "none";
  std::string text = buffer;
  if (invert)
    text += " invert";
  if (dimOutside)
    text += " dim";
  return text;
}

ClipRegion ClipRegion::fromText(const std::string& text, const std::array<double, 3>& origin)
{
  std::istringstream in(text);
  std::string word;
  ClipRegion r;
  if (!(in >> word) || word == "none")
    return r;
  auto number = [&](const char* what)
  {
    std::string token;
    if (!(in >> token))
      throw std::invalid_argument("clip region \"" + text + "\": missing " + what);
    std::size_t used = 0;
    double value = 0;
    try
    {
      value = std::stod(token, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(value))
      throw std::invalid_argument("clip region \"" + text + "\": " + what + " \"" + token +
                                  "\" is not a finite number");
    return value;
  };
  if (word == "box")
  {
    r.shape = Shape::Box;
    const char* names[6] = { "min x", "min y", "min z", "max x", "max y", "max z" };
    for (int a = 0; a < 3; ++a)
      r.boxMin[a] = number(names[a]) - origin[a];
    for (int a = 0; a < 3; ++a)
      r.boxMax[a] = number(names[3 + a]) - origin[a];
    for (int a = 0; a < 3; ++a)
      if (r.boxMin[a] > r.boxMax[a])
        throw std::invalid_argument("clip region \"" + text + "\": " + names[a] +
                                    " is above " + names[3 + a]);
  }
  else if (word == "slab")
  {
    r.shape = Shape::Slab;
    r.normal = { number("normal x"), number("normal y"), number("normal z") };
    const double length = std::sqrt(r.normal[0] * r.normal[0] + r.normal[1] * r.normal[1] +
                                    r.normal[2] * r.normal[2]);
    if (!(length > 0))
      throw std::invalid_argument("clip region \"" + text + "\": the slab normal is zero");
    for (double& c : r.normal)
      c /= length;
    const double shift =
      r.normal[0] * origin[0] + r.normal[1] * origin[1] + r.normal[2] * origin[2];
    r.slabMin = number("lower plane") / length - shift;
    r.slabMax = number("upper plane") / length - shift;
    if (r.slabMin > r.slabMax)
      throw std::invalid_argument("clip region \"" + text +
                                  "\": the lower plane is above the upper one");
  }
  else
    throw std::invalid_argument("clip region \"" + text + "\": unknown shape \"" + word +
                                "\" (box, slab or none)");
  while (in >> word)
  {
    if (word == "invert")
      r.invert = true;
    else if (word == "dim")
      r.dimOutside = true;
    else
      throw std::invalid_argument("clip region \"" + text + "\": unknown word \"" + word +
                                  "\" (invert or dim)");
  }
  return r;
}

bool ClipRegion::operator==(const ClipRegion& o) const
{
  if (shape != o.shape || invert != o.invert || dimOutside != o.dimOutside)
    return false;
  if (shape == Shape::Box)
    return boxMin == o.boxMin && boxMax == o.boxMax;
  if (shape == Shape::Slab)
    return normal == o.normal && slabMin == o.slabMin && slabMax == o.slabMax;
  return true;
}

} // namespace trestle
