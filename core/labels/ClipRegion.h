#pragma once
// The part of a cloud the annotator works on: a box (axis-aligned in the cloud's local
// coordinates) or a slab (the points between two parallel planes), optionally inverted. Points
// outside it are either hidden (not drawn) or drawn dimmed as context; in both cases the brush
// never paints them.
//
// The view tests the region per vertex on the GPU; the brush tests only the points it selected
// (contains is a few multiply-adds, keepInside filters in place: no allocation per stroke).
// Text form (project files): "box X0 Y0 Z0 X1 Y1 Z1" or "slab NX NY NZ LO HI", then the words
// "invert" and / or "dim" when set, coordinates in world units (the origin is added on writing
// and subtracted on reading).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace trestle
{

struct ClipRegion
{
  enum class Shape
  {
    None,
    Box,
    Slab
  };

  Shape shape = Shape::None;
  std::array<double, 3> boxMin{ 0, 0, 0 }, boxMax{ 0, 0, 0 };
  /// Slab: the points with slabMin <= dot(normal, p) <= slabMax (normal of unit length).
  std::array<double, 3> normal{ 0, 0, 1 };
  double slabMin = 0, slabMax = 0;
  /// Keep what lies outside the box or slab instead.
  bool invert = false;
  /// Points outside are drawn dimmed (context) rather than hidden; still never painted.
  bool dimOutside = false;

  bool active() const noexcept { return shape != Shape::None; }

  /// Inside the region (after invert); every point is inside an inactive region.
  bool contains(float x, float y, float z) const noexcept
  {
    bool in = true;
    if (shape == Shape::Box)
      in = x >= boxMin[0] && x <= boxMax[0] && y >= boxMin[1] && y <= boxMax[1] &&
           z >= boxMin[2] && z <= boxMax[2];
    else if (shape == Shape::Slab)
    {
      const double d = normal[0] * x + normal[1] * y + normal[2] * z;
      in = d >= slabMin && d <= slabMax;
    }
    else
      return true;
    return in != invert;
  }

  /// Drops from `points` (indices into interleaved xyz) those outside the region, keeping order.
  void keepInside(const float* xyz, std::vector<std::uint32_t>& points) const;

  /// A box: the middle of `bounds` (local min x, max x, min y ... as VTK orders them) shrunk to
  /// `fraction` of each side around its centre.
  static ClipRegion boxIn(const double bounds[6], double fraction);
  /// A horizontal slab over the lower `fraction` of the bounds' height.
  static ClipRegion slabIn(const double bounds[6], double fraction);

  /// Moves the upper (or lower) face: the box's max z (min z) or the slab's upper (lower) plane.
  /// Keeps the region non-empty.
  void moveFace(bool upper, double distance);
  /// Moves the whole region by (dx, dy, dz) (a slab along its normal by the projection).
  void translate(double dx, double dy, double dz);
  /// Grows every side of a box (shrinks for negative `distance`), or the slab's thickness.
  void grow(double distance);

  /// Text form (see above) with local coordinates shifted by `origin`.
  std::string toText(const std::array<double, 3>& origin) const;
  /// Parses toText's form; throws std::invalid_argument naming the bad word. "" or "none" gives
  /// an inactive region.
  static ClipRegion fromText(const std::string& text, const std::array<double, 3>& origin);

  bool operator==(const ClipRegion& other) const;
  bool operator!=(const ClipRegion& other) const { return !(*this == other); }
};

} // namespace trestle
