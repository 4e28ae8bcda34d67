#include "core/mesh/LabelledMesh.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trestle
{

float materialReflectivity(SurfaceMaterial material) noexcept
{
  switch (material)
  {
    case SurfaceMaterial::Concrete: return 0.35f;
    case SurfaceMaterial::Asphalt: return 0.12f;
    case SurfaceMaterial::Steel: return 0.55f;
    case SurfaceMaterial::Soil: return 0.25f;
    case SurfaceMaterial::Grass: return 0.40f;
    case SurfaceMaterial::Foliage: return 0.45f;
    case SurfaceMaterial::Bark: return 0.20f;
    case SurfaceMaterial::Brick: return 0.30f;
    case SurfaceMaterial::Glass: return 0.08f;
    case SurfaceMaterial::VehiclePaint: return 0.60f;
    case SurfaceMaterial::Water: return 0.03f;
    case SurfaceMaterial::Count: break;
  }
  return 0.3f;
}

const char* materialName(SurfaceMaterial material) noexcept
{
  static const char* names[] = { "concrete", "asphalt", "steel", "soil", "grass", "foliage", "bark",
    "brick", "glass", "vehicle_paint", "water" };
  auto i = static_cast<std::size_t>(material);
  return i < static_cast<std::size_t>(SurfaceMaterial::Count) ? names[i] : "unknown";
}

void LabelledMesh::append(const LabelledMesh& other)
{
  const auto shift = static_cast<std::uint32_t>(vertexCount());
  positions_.insert(positions_.end(), other.positions_.begin(), other.positions_.end());
  triangles_.reserve(triangles_.size() + other.triangles_.size());
  for (std::uint32_t v : other.triangles_)
    triangles_.push_back(v + shift);
  faceClass_.insert(faceClass_.end(), other.faceClass_.begin(), other.faceClass_.end());
  faceMaterial_.insert(faceMaterial_.end(), other.faceMaterial_.begin(), other.faceMaterial_.end());
}

void LabelledMesh::reserve(std::size_t vertices, std::size_t faces)
{
  positions_.reserve(3 * vertices);
  triangles_.reserve(3 * faces);
  faceClass_.reserve(faces);
  faceMaterial_.reserve(faces);
}

double LabelledMesh::faceArea(std::size_t f) const noexcept
{
  const std::uint32_t* t = &triangles_[3 * f];
  const float* a = &positions_[3 * std::size_t(t[0])];
  const float* b = &positions_[3 * std::size_t(t[1])];
  const float* c = &positions_[3 * std::size_t(t[2])];
  const double ux = double(b[0]) - a[0], uy = double(b[1]) - a[1], uz = double(b[2]) - a[2];
  const double vx = double(c[0]) - a[0], vy = double(c[1]) - a[1], vz = double(c[2]) - a[2];
  const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  return 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
}

namespace
{
// Why a face is unusable, or 0 when it is fine: 1 out of range, 2 degenerate.
int faceDefect(const LabelledMesh& m, std::size_t f, double minArea,
  const std::vector<bool>& badVertex)
{
  const std::uint32_t* t = &m.triangles()[3 * f];
  const std::size_t n = m.vertexCount();
  if (t[0] >= n || t[1] >= n || t[2] >= n)
    return 1;
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || badVertex[t[0]] || badVertex[t[1]] ||
    badVertex[t[2]])
    return 2;
  const double area = m.faceArea(f);
  return (!(area >= minArea)) ? 2 : 0;
}

std::vector<bool> nonFiniteVertices(const std::vector<float>& p, std::size_t* count)
{
  std::vector<bool> bad(p.size() / 3, false);
  std::size_t c = 0;
  for (std::size_t i = 0; i < bad.size(); ++i)
    if (!std::isfinite(p[3 * i]) || !std::isfinite(p[3 * i + 1]) || !std::isfinite(p[3 * i + 2]))
    {
      bad[i] = true;
      ++c;
    }
  if (count)
    *count = c;
  return bad;
}
} // namespace

MeshQualityReport LabelledMesh::inspect(double minArea) const
{
  MeshQualityReport r;
  r.faces = faceCount();
  const std::vector<bool> bad = nonFiniteVertices(positions_, &r.nonFiniteVertices);
  for (std::size_t f = 0; f < r.faces; ++f)
  {
    const int d = faceDefect(*this, f, minArea, bad);
    if (d == 1)
      ++r.outOfRangeFaces;
    else if (d == 2)
      ++r.degenerateFaces;
    else
      r.totalArea += faceArea(f);
  }
  return r;
}

std::size_t LabelledMesh::removeDegenerateFaces(double minArea)
{
  const std::vector<bool> bad = nonFiniteVertices(positions_, nullptr);
  std::size_t out = 0;
  const std::size_t n = faceCount();
  for (std::size_t f = 0; f < n; ++f)
  {
    if (faceDefect(*this, f, minArea, bad) != 0)
      continue;
    if (out != f)
    {
      std::copy_n(&triangles_[3 * f], 3, &triangles_[3 * out]);
      faceClass_[out] = faceClass_[f];
      faceMaterial_[out] = faceMaterial_[f];
    }
    ++out;
  }
  triangles_.resize(3 * out);
  faceClass_.resize(out);
  faceMaterial_.resize(out);
  return n - out;
}

LabelledMesh LabelledMesh::selectClass(std::uint8_t classId) const
{
  LabelledMesh m;
  m.positions_ = positions_;
  for (std::size_t f = 0; f < faceCount(); ++f)
    if (faceClass_[f] == classId)
    {
      m.triangles_.insert(m.triangles_.end(), &triangles_[3 * f], &triangles_[3 * f] + 3);
      m.faceClass_.push_back(classId);
      m.faceMaterial_.push_back(faceMaterial_[f]);
    }
  m.comments = comments;
  return m;
}

std::array<float, 6> LabelledMesh::bounds() const noexcept
{
  if (positions_.empty())
    return { 0, 0, 0, 0, 0, 0 };
  constexpr float inf = std::numeric_limits<float>::infinity();
  std::array<float, 6> b{ inf, inf, inf, -inf, -inf, -inf };
  for (std::size_t i = 0; i < positions_.size(); i += 3)
    for (int k = 0; k < 3; ++k)
    {
      b[k] = std::min(b[k], positions_[i + k]);
      b[3 + k] = std::max(b[3 + k], positions_[i + k]);
    }
  return b;
}

} // namespace trestle
