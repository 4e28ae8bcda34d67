#include "core/sim/MeshBuilder.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace trestle::sim
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

double signedArea(const std::vector<Vec2>& p)
{
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * a;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b)
{
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

/// The unit vector from a to b; false when they coincide.
bool unitDirection(const Vec3& a, const Vec3& b, Vec3& w)
{
  const Vec3 d{ b.x - a.x, b.y - a.y, b.z - a.z };
  const double len = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  if (len <= 0)
    return false;
  w = { d.x / len, d.y / len, d.z / len };
  return true;
}

bool insideTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c)
{
  return cross(a, b, p) > 1e-12 && cross(b, c, p) > 1e-12 && cross(c, a, p) > 1e-12;
}
} // namespace

std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec2>& polygon)
{
  std::vector<std::array<int, 3>> out;
  const int n = static_cast<int>(polygon.size());
  if (n < 3)
    return out;
  const bool ccw = signedArea(polygon) > 0;
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i)
    idx[i] = ccw ? i : n - 1 - i;
  int guard = 0;
  while (idx.size() > 3 && guard++ < 10 * n)
  {
    bool clipped = false;
    const int m = static_cast<int>(idx.size());
    for (int i = 0; i < m; ++i)
    {
      const int a = idx[(i + m - 1) % m], b = idx[i], c = idx[(i + 1) % m];
      if (cross(polygon[a], polygon[b], polygon[c]) <= 1e-12)
        continue;
      bool empty = true;
      for (int k : idx)
        if (k != a && k != b && k != c && insideTriangle(polygon[k], polygon[a], polygon[b], polygon[c]))
        {
          empty = false;
          break;
        }
      if (!empty)
        continue;
      out.push_back(ccw ? std::array<int, 3>{ a, b, c } : std::array<int, 3>{ a, c, b });
      idx.erase(idx.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped)
      break; // degenerate remainder: leave it open rather than emit crossing triangles
  }
  if (idx.size() == 3)
    out.push_back(ccw ? std::array<int, 3>{ idx[0], idx[1], idx[2] }
                      : std::array<int, 3>{ idx[0], idx[2], idx[1] });
  return out;
}

void MeshBuilder::quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d)
{
  const auto ia = vertex(a), ib = vertex(b), ic = vertex(c), id = vertex(d);
  triangle(ia, ib, ic);
  triangle(ia, ic, id);
}

void MeshBuilder::box(Vec3 lo, Vec3 hi, double yaw)
{
  if (maxSegment_ > 0 && yaw == 0 && hi.x - lo.x > maxSegment_)
  {
    extrude({ { lo.y, lo.z }, { hi.y, lo.z }, { hi.y, hi.z }, { lo.y, hi.z } }, lo.x, hi.x, true);
    return;
  }
  const double cx = 0.5 * (lo.x + hi.x), cy = 0.5 * (lo.y + hi.y);
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto corner = [&](int i) {
    const double x = (i & 1) ? hi.x : lo.x, y = (i & 2) ? hi.y : lo.y, z = (i & 4) ? hi.z : lo.z;
    const double dx = x - cx, dy = y - cy;
    return vertex({ cx + c * dx - s * dy, cy + s * dx + c * dy, z });
  };
  std::uint32_t v[8];
  for (int i = 0; i < 8; ++i)
    v[i] = corner(i);
  // Faces with outward normals: -z, +z, -y, +y, -x, +x.
  const int faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  for (const auto& f : faces)
  {
    triangle(v[f[0]], v[f[1]], v[f[2]]);
    triangle(v[f[0]], v[f[2]], v[f[3]]);
  }
}

void MeshBuilder::extrude(const std::vector<Vec2>& profileIn, double a0, double a1, bool alongX)
{
  std::vector<Vec2> profile = profileIn;
  if (signedArea(profile) < 0)
    profile.assign(profileIn.rbegin(), profileIn.rend());
  const int n = static_cast<int>(profile.size());
  // Profile (u, v) maps to (a, u, v) along x or (u, a, v) along y. Along y the mapping is a
  // reflection, so winding flips.
  auto at = [&](const Vec2& p, double a) {
    return alongX ? Vec3{ a, p.x, p.y } : Vec3{ p.x, a, p.y };
  };
  // Stations along the axis: the two ends, and cuts every maxSegment_ along x when set.
  const int pieces = alongX && maxSegment_ > 0 ? std::max(1, static_cast<int>(std::ceil(std::fabs(a1 - a0) / maxSegment_))) : 1;
  std::vector<std::vector<std::uint32_t>> rings(static_cast<std::size_t>(pieces) + 1, std::vector<std::uint32_t>(n));
  if (pieces == 1) // start and end vertices interleaved, as uncut extrusions always were
    for (int i = 0; i < n; ++i)
    {
      rings[0][i] = vertex(at(profile[i], a0));
      rings[1][i] = vertex(at(profile[i], a1));
    }
  else
    for (int k = 0; k <= pieces; ++k)
    {
      const double a = k == pieces ? a1 : a0 + (a1 - a0) * k / pieces;
      for (int i = 0; i < n; ++i)
        rings[static_cast<std::size_t>(k)][i] = vertex(at(profile[i], a));
    }
  const std::vector<std::uint32_t>& start = rings.front();
  const std::vector<std::uint32_t>& finish = rings.back();
  const bool flip = !alongX;
  auto tri = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (flip)
      triangle(a, c, b);
    else
      triangle(a, b, c);
  };
  for (int k = 0; k < pieces; ++k)
  {
    const auto& r0 = rings[static_cast<std::size_t>(k)];
    const auto& r1 = rings[static_cast<std::size_t>(k) + 1];
    for (int i = 0; i < n; ++i)
    {
      const int j = (i + 1) % n;
      tri(r0[i], r1[j], r1[i]);
      tri(r0[i], r0[j], r1[j]);
    }
  }
  for (const auto& t : triangulatePolygon(profile))
  {
    tri(start[t[0]], start[t[2]], start[t[1]]); // cap facing -a
    tri(finish[t[0]], finish[t[1]], finish[t[2]]); // cap facing +a
  }
}

void MeshBuilder::extrudeAlongX(const std::vector<Vec2>& profile, double x0, double x1)
{
  extrude(profile, x0, x1, true);
}

void MeshBuilder::extrudeAlongY(const std::vector<Vec2>& profile, double y0, double y1)
{
  extrude(profile, y0, y1, false);
}

void MeshBuilder::cylinder(Vec3 base, double r0, double r1, double height, int segments)
{
  std::vector<std::uint32_t> bottom(segments), top(segments);
  for (int i = 0; i < segments; ++i)
  {
    const double a = 2 * kPi * i / segments;
    bottom[i] = vertex({ base.x + r0 * std::cos(a), base.y + r0 * std::sin(a), base.z });
    top[i] = vertex({ base.x + r1 * std::cos(a), base.y + r1 * std::sin(a), base.z + height });
  }
  for (int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % segments;
    triangle(bottom[i], bottom[j], top[j]);
    triangle(bottom[i], top[j], top[i]);
  }
  const auto cb = vertex(base), ct = vertex({ base.x, base.y, base.z + height });
  for (int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % segments;
    triangle(cb, bottom[j], bottom[i]);
    triangle(ct, top[i], top[j]);
  }
}

void MeshBuilder::tube(Vec3 a, Vec3 b, double radius, int segments)
{
  Vec3 w;
  if (!unitDirection(a, b, w))
    return;
  Vec3 u = std::fabs(w.z) < 0.9 ? Vec3{ -w.y, w.x, 0 } : Vec3{ 1, 0, 0 };
  const double ul = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  u = { u.x / ul, u.y / ul, u.z / ul };
  const Vec3 v{ w.y * u.z - w.z * u.y, w.z * u.x - w.x * u.z, w.x * u.y - w.y * u.x };
  std::vector<std::uint32_t> r0(segments), r1(segments);
  for (int i = 0; i < segments; ++i)
  {
    const double t = 2 * kPi * i / segments;
    const double cu = radius * std::cos(t), cv = radius * std::sin(t);
    const Vec3 off{ cu * u.x + cv * v.x, cu * u.y + cv * v.y, cu * u.z + cv * v.z };
    r0[i] = vertex({ a.x + off.x, a.y + off.y, a.z + off.z });
    r1[i] = vertex({ b.x + off.x, b.y + off.y, b.z + off.z });
  }
  const auto ca = vertex(a), cb = vertex(b);
  for (int i = 0; i < segments; ++i)
  {
    const int j = (i + 1) % segments;
    triangle(r0[i], r0[j], r1[j]);
    triangle(r0[i], r1[j], r1[i]);
    triangle(ca, r0[j], r0[i]);
    triangle(cb, r1[i], r1[j]);
  }
}

void MeshBuilder::beam(Vec3 a, Vec3 b, double halfWidth, double halfDepth)
{
  Vec3 w;
  if (!unitDirection(a, b, w))
    return;
  // u: horizontal, across the member; v = w x u, in the vertical plane through the member.
  const double h = std::sqrt(w.x * w.x + w.y * w.y);
  const Vec3 u = h > 1e-9 ? Vec3{ -w.y / h, w.x / h, 0 } : Vec3{ 0, 1, 0 };
  const Vec3 v{ w.y * u.z - w.z * u.y, w.z * u.x - w.x * u.z, w.x * u.y - w.y * u.x };
  std::uint32_t ring[2][4];
  const double su[4] = { -1, 1, 1, -1 }, sv[4] = { -1, -1, 1, 1 };
  for (int e = 0; e < 2; ++e)
  {
    const Vec3& o = e ? b : a;
    for (int i = 0; i < 4; ++i)
    {
      const double cu = su[i] * halfWidth, cv = sv[i] * halfDepth;
      ring[e][i] = vertex({ o.x + cu * u.x + cv * v.x, o.y + cu * u.y + cv * v.y, o.z + cu * u.z + cv * v.z });
    }
  }
  // (u, v, w) is right-handed, so the corners run counter-clockwise seen from +w.
  for (int i = 0; i < 4; ++i)
  {
    const int j = (i + 1) % 4;
    triangle(ring[0][i], ring[0][j], ring[1][j]);
    triangle(ring[0][i], ring[1][j], ring[1][i]);
  }
  triangle(ring[0][0], ring[0][2], ring[0][1]);
  triangle(ring[0][0], ring[0][3], ring[0][2]);
  triangle(ring[1][0], ring[1][1], ring[1][2]);
  triangle(ring[1][0], ring[1][2], ring[1][3]);
}

void MeshBuilder::blob(Vec3 c, Vec3 radii, const std::function<double(int)>& jitter)
{
  // Icosahedron.
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t },
    { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 },
    { -t, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 },
    { 0, 10, 11 }, { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
    { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 },
    { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  // One subdivision.
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end())
      return it->second;
    v.push_back({ 0.5 * (v[a].x + v[b].x), 0.5 * (v[a].y + v[b].y), 0.5 * (v[a].z + v[b].z) });
    return mid[key] = static_cast<int>(v.size() - 1);
  };
  std::vector<std::array<int, 3>> g;
  for (const auto& tr : f)
  {
    const int a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]), cc = midpoint(tr[2], tr[0]);
    g.push_back({ tr[0], a, cc });
    g.push_back({ tr[1], b, a });
    g.push_back({ tr[2], cc, b });
    g.push_back({ a, b, cc });
  }
  std::vector<std::uint32_t> ids(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    const double len = std::sqrt(v[i].x * v[i].x + v[i].y * v[i].y + v[i].z * v[i].z);
    const double s = (1.0 + 0.25 * jitter(static_cast<int>(i))) / len;
    ids[i] = vertex({ c.x + radii.x * v[i].x * s, c.y + radii.y * v[i].y * s,
      c.z + radii.z * v[i].z * s });
  }
  for (const auto& tr : g)
    triangle(ids[tr[0]], ids[tr[1]], ids[tr[2]]);
}

void MeshBuilder::heightField(double x0, double y0, double x1, double y1, double cell,
  const std::function<double(double, double)>& height,
  const std::function<SurfaceMaterial(double, double)>& cellMaterial)
{
  const int nx = std::max(1, static_cast<int>(std::ceil((x1 - x0) / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil((y1 - y0) / cell)));
  const double dx = (x1 - x0) / nx, dy = (y1 - y0) / ny;
  std::vector<std::uint32_t> ids(static_cast<std::size_t>(nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
    {
      const double x = x0 + i * dx, y = y0 + j * dy;
      ids[static_cast<std::size_t>(j) * (nx + 1) + i] = vertex({ x, y, height(x, y) });
    }
  const SurfaceMaterial saved = material_;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
    {
      material_ = cellMaterial(x0 + (i + 0.5) * dx, y0 + (j + 0.5) * dy);
      const auto a = ids[static_cast<std::size_t>(j) * (nx + 1) + i];
      const auto b = a + 1;
      const auto c = a + static_cast<std::uint32_t>(nx + 1);
      const auto d = c + 1;
      triangle(a, b, d);
      triangle(a, d, c);
    }
  material_ = saved;
}

} // namespace trestle::sim
