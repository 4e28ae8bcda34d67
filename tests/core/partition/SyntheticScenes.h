#pragma once
// Labelled clouds generated for the partition tests and trestle-bench: surfaces (rectangles and
// cylinders) sampled uniformly with Gaussian noise. The label of a point is the piece (or
// bridge class) it was sampled from. Header-only so the tests and the bench share it.

#include "core/cloud/PointCloud.h"
#include "core/util/Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace trestle::scenes
{

struct SurfacePatch
{
  enum Kind
  {
    Rectangle, ///< origin + s * edgeA + t * edgeB
    Cylinder, ///< vertical, centre origin (base), radius edgeA[0], height edgeA[2]
    Terrain ///< rectangle origin + s * edgeA + t * edgeB, z + 1.5 sin(x / 25) + cos(y / 15)
  };
  Kind kind = Rectangle;
  double origin[3] = { 0, 0, 0 };
  double edgeA[3] = { 0, 0, 0 };
  double edgeB[3] = { 0, 0, 0 };
  std::uint8_t label = 0;

  double area() const
  {
    if (kind == Cylinder)
      return 2 * M_PI * edgeA[0] * edgeA[2];
    const double c[3] = { edgeA[1] * edgeB[2] - edgeA[2] * edgeB[1],
      edgeA[2] * edgeB[0] - edgeA[0] * edgeB[2], edgeA[0] * edgeB[1] - edgeA[1] * edgeB[0] };
    return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  }
};

inline double terrainHeight(double x, double y)
{
  return 1.5 * std::sin(x / 25.0) + std::cos(y / 15.0);
}

inline SurfacePatch rectangle(double ox, double oy, double oz, double ax, double ay, double az,
  double bx, double by, double bz, std::uint8_t label)
{
  SurfacePatch p;
  p.origin[0] = ox, p.origin[1] = oy, p.origin[2] = oz;
  p.edgeA[0] = ax, p.edgeA[1] = ay, p.edgeA[2] = az;
  p.edgeB[0] = bx, p.edgeB[1] = by, p.edgeB[2] = bz;
  p.label = label;
  return p;
}

/// The faces of an axis-aligned box; skipBottom / skipTop leave out faces in contact.
inline void addBox(std::vector<SurfacePatch>& out, double x0, double y0, double z0, double x1,
  double y1, double z1, std::uint8_t label, bool skipBottom = false, bool skipTop = false)
{
  const double dx = x1 - x0, dy = y1 - y0, dz = z1 - z0;
  if (!skipBottom)
    out.push_back(rectangle(x0, y0, z0, dx, 0, 0, 0, dy, 0, label));
  if (!skipTop)
    out.push_back(rectangle(x0, y0, z1, dx, 0, 0, 0, dy, 0, label));
  out.push_back(rectangle(x0, y0, z0, dx, 0, 0, 0, 0, dz, label));
  out.push_back(rectangle(x0, y1, z0, dx, 0, 0, 0, 0, dz, label));
  out.push_back(rectangle(x0, y0, z0, 0, dy, 0, 0, 0, dz, label));
  out.push_back(rectangle(x1, y0, z0, 0, dy, 0, 0, 0, dz, label));
}

inline SurfacePatch cylinder(double cx, double cy, double z0, double radius, double height,
  std::uint8_t label)
{
  SurfacePatch p;
  p.kind = SurfacePatch::Cylinder;
  p.origin[0] = cx, p.origin[1] = cy, p.origin[2] = z0;
  p.edgeA[0] = radius;
  p.edgeA[2] = height;
  p.label = label;
  return p;
}

/// Samples `density` points per square metre on every patch, noise sigma in metres.
inline PointCloud samplePatches(const std::vector<SurfacePatch>& patches, double density,
  double sigma, std::uint64_t seed)
{
  std::vector<std::size_t> start(patches.size() + 1, 0);
  for (std::size_t i = 0; i < patches.size(); ++i)
    start[i + 1] = start[i] + std::size_t(std::llround(patches[i].area() * density));
  PointCloud cloud;
  cloud.resize(start.back());
  cloud.ensureLabels();
  float* xyz = cloud.xyz();
  std::uint8_t* labels = cloud.labels();
  tbb::parallel_for(std::size_t(0), patches.size(),
    [&](std::size_t i)
    {
      const SurfacePatch& p = patches[i];
      std::mt19937_64 rng(seed * 7919 + i);
      std::uniform_real_distribution<double> u(0, 1);
      std::normal_distribution<double> noise(0, sigma);
      for (std::size_t k = start[i]; k < start[i + 1]; ++k)
      {
        double q[3];
        const double s = u(rng), t = u(rng);
        if (p.kind == SurfacePatch::Cylinder)
        {
          const double a = 2 * M_PI * s;
          q[0] = p.origin[0] + p.edgeA[0] * std::cos(a);
          q[1] = p.origin[1] + p.edgeA[0] * std::sin(a);
          q[2] = p.origin[2] + p.edgeA[2] * t;
        }
        else
        {
          for (int c = 0; c < 3; ++c)
            q[c] = p.origin[c] + s * p.edgeA[c] + t * p.edgeB[c];
          if (p.kind == SurfacePatch::Terrain)
            q[2] += terrainHeight(q[0], q[1]);
        }
        for (int c = 0; c < 3; ++c)
          xyz[3 * k + c] = float(q[c] + noise(rng));
        labels[k] = p.label;
      }
    });
  return cloud;
}

/// Distance from p to a rectangle (with perpendicular edges) or a cylinder's side; a terrain
/// patch counts as its flat rectangle.
inline double distanceToPatch(const SurfacePatch& patch, const float* p)
{
  if (patch.kind == SurfacePatch::Cylinder)
  {
    const double r = std::hypot(p[0] - patch.origin[0], p[1] - patch.origin[1]);
    const double z = std::clamp(double(p[2]), patch.origin[2], patch.origin[2] + patch.edgeA[2]);
    return std::hypot(r - patch.edgeA[0], p[2] - z);
  }
  double d[3], aa = 0, bb = 0, da = 0, db = 0;
  for (int c = 0; c < 3; ++c)
  {
    d[c] = p[c] - patch.origin[c];
    aa += patch.edgeA[c] * patch.edgeA[c];
    bb += patch.edgeB[c] * patch.edgeB[c];
    da += d[c] * patch.edgeA[c];
    db += d[c] * patch.edgeB[c];
  }
  const double s = std::clamp(da / aa, 0.0, 1.0), t = std::clamp(db / bb, 0.0, 1.0);
  double e = 0;
  for (int c = 0; c < 3; ++c)
    e += std::pow(d[c] - s * patch.edgeA[c] - t * patch.edgeB[c], 2);
  return std::sqrt(e);
}

/// The label of the patch nearest p (`fallback` when there is none).
inline std::uint8_t nearestPiece(const std::vector<SurfacePatch>& patches, const float* p,
  std::uint8_t fallback)
{
  double best = std::numeric_limits<double>::infinity();
  std::uint8_t label = fallback;
  for (const SurfacePatch& patch : patches)
  {
    const double d = distanceToPatch(patch, p);
    if (d < best)
    {
      best = d;
      label = patch.label;
    }
  }
  return label;
}

/// The points whose nearest true surface belongs to another piece than the one they were
/// sampled from: sensor noise carried them across a contact, and no method that sees only
/// positions can give them their own piece.
inline std::size_t pointsNearerAnotherPiece(const PointCloud& cloud,
  const std::vector<SurfacePatch>& patches)
{
  std::size_t count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    count += nearestPiece(patches, cloud.xyz() + 3 * i, cloud.labels()[i]) != cloud.labels()[i];
  return count;
}

/// The surfaces of piecesScene: planes, boxes and cylinders, each its own piece (label = piece
/// id): a ground plane, a box standing on it, a cylinder standing on it, a free-standing wall,
/// a box lying on the box.
inline std::vector<SurfacePatch> piecesPatches()
{
  std::vector<SurfacePatch> patches;
  patches.push_back(rectangle(-10, -10, 0, 20, 0, 0, 0, 20, 0, 0));
  addBox(patches, -6, -6, 0, -3, -2, 1.5, 1, true);
  patches.push_back(cylinder(4, 4, 0, 0.6, 4, 2));
  patches.push_back(rectangle(2, -6, 0, 5, 0, 0, 0, 0, 3, 3));
  addBox(patches, -5.5, -5.5, 1.5, -4, -3, 2.5, 4, true);
  return patches;
}

/// piecesPatches sampled with 4 mm of noise.
inline PointCloud piecesScene(double density = 150, std::uint64_t seed = 1)
{
  return samplePatches(piecesPatches(), density, 0.004, seed);
}

/// A deck edge with a curb, each its own piece: a 30 x 6 m deck slab top at z = 0 with its
/// 0.3 m edge face at y = 3 (0), and a 0.25 m high, 0.4 m wide curb on the edge (1) whose outer
/// face continues the slab's edge face: the curb differs from the deck only by standing 25 cm
/// higher (the case of a steel railing's curb on a simulated bridge).
inline PointCloud curbScene(double density = 800, std::uint64_t seed = 5)
{
  std::vector<SurfacePatch> patches;
  patches.push_back(rectangle(0, -3, 0, 30, 0, 0, 0, 5.6, 0, 0));
  patches.push_back(rectangle(0, 3, -0.3, 30, 0, 0, 0, 0, 0.3, 0));
  addBox(patches, 0, 2.6, 0, 30, 3, 0.25, 1, true);
  return samplePatches(patches, density, 0.004, seed);
}

/// A girder bridge over rolling terrain with the paper's classes: 0 background (terrain),
/// 1 substructure (pier columns and caps), 2 superstructure (deck slab and girders), 3 parapet.
/// The bridge gets longer with `targetPoints` at a fixed density, so the point count grows
/// with the scene and not with the sampling.
inline PointCloud bridgeScene(std::size_t targetPoints, double density = 800, std::uint64_t seed = 3)
{
  // Area per metre of bridge: deck 2 x 12 + edges, 4 girders x 3.5, 2 parapets x 2.3, terrain 40.
  const double perMetre = 24 + 0.6 + 14 + 4.6 + 40;
  double length = double(targetPoints) / density / perMetre;
  length = std::max(length, 20.0);
  std::vector<SurfacePatch> p;
  const double halfWidth = 6;
  // Terrain, wider than the bridge.
  SurfacePatch ground = rectangle(-5, -20, 0, length + 10, 0, 0, 0, 40, 0, 0);
  ground.kind = SurfacePatch::Terrain;
  p.push_back(ground);
  // Deck slab 9.5 .. 9.8 m.
  addBox(p, 0, -halfWidth, 9.5, length, halfWidth, 9.8, 2);
  // Girders under the deck, top in contact with the slab.
  for (int g = 0; g < 4; ++g)
  {
    const double y = -4.5 + 3.0 * g;
    addBox(p, 0, y - 0.25, 8.0, length, y + 0.25, 9.5, 2, false, true);
  }
  // Parapets on the deck, set back 0.1 m from its edges (a parapet flush with the deck edge
  // would continue the deck's side face in one plane, which no geometric feature separates).
  addBox(p, 0, -halfWidth + 0.1, 9.8, length, -halfWidth + 0.4, 10.8, 3, true);
  addBox(p, 0, halfWidth - 0.4, 9.8, length, halfWidth - 0.1, 10.8, 3, true);
  // Piers every 30 m: a cap under the girders (bearing gap 0.2 m) on two columns.
  for (double x = std::min(15.0, length / 2); x < length - 3; x += 30)
  {
    addBox(p, x - 0.75, -5, 6.8, x + 0.75, 5, 7.8, 1, true);
    for (double y : { -3.0, 3.0 })
    {
      const double base = terrainHeight(x, y) - 0.3;
      p.push_back(cylinder(x, y, base, 0.6, 6.8 - base, 1));
    }
  }
  return samplePatches(p, density, 0.006, seed);
}

} // namespace trestle::scenes
