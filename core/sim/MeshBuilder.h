#pragma once
// Appends solid primitives (boxes, extruded profiles, cylinders, blobs, height fields) to a
// LabelledMesh, each face tagged with a class and a material. The scene generator is written in
// terms of these so that every component is a closed surface with outward normals.

#include "core/mesh/LabelledMesh.h"

#include <array>
#include <functional>
#include <vector>

namespace trestle::sim
{

struct Vec2
{
  double x = 0, y = 0;
};
struct Vec3
{
  double x = 0, y = 0, z = 0;
};

class MeshBuilder
{
public:
  explicit MeshBuilder(LabelledMesh& mesh) : mesh_(mesh) {}

  /// Current class and material for the faces that follow.
  void setClass(std::uint8_t classId, SurfaceMaterial material)
  {
    class_ = classId;
    material_ = material;
  }

  /// Extrusions along x (and unrotated boxes) longer than `metres` are cut into pieces no longer
  /// than that, so that a bent alignment (BridgeAlignment.h) bends them too; 0 = never cut.
  void setMaxSegment(double metres) { maxSegment_ = metres; }

  /// Axis-aligned box [lo, hi]; rotated by `yaw` radians about the vertical through its centre.
  void box(Vec3 lo, Vec3 hi, double yaw = 0);
  /// A prism: the polygon `profile` (in the y-z plane, counter-clockwise seen from +x, simple,
  /// may be concave) extruded along x from x0 to x1.
  void extrudeAlongX(const std::vector<Vec2>& profile, double x0, double x1);
  /// The same with the profile in the x-z plane extruded along y from y0 to y1.
  void extrudeAlongY(const std::vector<Vec2>& profile, double y0, double y1);
  /// Vertical cylinder (or frustum when radii differ), closed at both ends.
  void cylinder(Vec3 base, double radiusBottom, double radiusTop, double height, int segments);
  /// Cylinder between two arbitrary points.
  void tube(Vec3 a, Vec3 b, double radius, int segments);
  /// A straight member of rectangular section from a to b: `halfWidth` across it horizontally,
  /// `halfDepth` in the vertical plane through it (truss members, arch ribs, wires).
  void beam(Vec3 a, Vec3 b, double halfWidth, double halfDepth);
  /// Closed blob: an icosahedron subdivided once, scaled per axis, with vertex jitter from
  /// `jitter(i)` in [-1, 1] (tree crowns, bushes).
  void blob(Vec3 centre, Vec3 radii, const std::function<double(int)>& jitter);
  /// Height field z = height(x, y) over a grid; material per cell from `cellMaterial`.
  void heightField(double x0, double y0, double x1, double y1, double cell,
    const std::function<double(double, double)>& height,
    const std::function<SurfaceMaterial(double, double)>& cellMaterial);
  /// One quad (a, b, c, d counter-clockwise seen from its front).
  void quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d);

private:
  std::uint32_t vertex(const Vec3& p)
  {
    return mesh_.addVertex(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c)
  {
    mesh_.addTriangle(a, b, c, class_, material_);
  }
  void extrude(const std::vector<Vec2>& profile, double a0, double a1, bool alongX);

  LabelledMesh& mesh_;
  std::uint8_t class_ = 0;
  SurfaceMaterial material_ = SurfaceMaterial::Concrete;
  double maxSegment_ = 0;
};

/// Triangulates a simple polygon (either orientation) by ear clipping; returns index triples in
/// the polygon's own orientation.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec2>& polygon);

} // namespace trestle::sim
