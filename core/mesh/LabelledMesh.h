#pragma once
// A triangle soup whose faces carry a class id and a surface material: the scene the sampler and
// the LiDAR simulator work on. Plain arrays (no half-edge structure) because sampling and ray
// casting need neither adjacency nor manifoldness, and bridge scenes reach millions of faces.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace trestle
{

/// Surface materials; they set LiDAR reflectivity (intensity) and nothing else.
enum class SurfaceMaterial : std::uint8_t
{
  Concrete,
  Asphalt,
  Steel,
  Soil,
  Grass,
  Foliage,
  Bark,
  Brick,
  Glass,
  VehiclePaint,
  Water,
  Count
};

/// Lambertian reflectivity in [0, 1] of a material at normal incidence (VLP-16 style calibrated
/// reflectivity divided by 255; typical published values for these surfaces).
float materialReflectivity(SurfaceMaterial material) noexcept;
const char* materialName(SurfaceMaterial material) noexcept;

struct MeshQualityReport
{
  std::size_t faces = 0;
  std::size_t degenerateFaces = 0; ///< repeated vertex index or (near) zero area
  std::size_t outOfRangeFaces = 0; ///< a vertex index past the vertex array
  std::size_t nonFiniteVertices = 0;
  double totalArea = 0;
};

class LabelledMesh
{
public:
  std::size_t vertexCount() const noexcept { return positions_.size() / 3; }
  std::size_t faceCount() const noexcept { return faceClass_.size(); }
  bool empty() const noexcept { return faceClass_.empty(); }

  /// Appends a vertex; returns its index.
  std::uint32_t addVertex(float x, float y, float z)
  {
    positions_.push_back(x);
    positions_.push_back(y);
    positions_.push_back(z);
    return static_cast<std::uint32_t>(positions_.size() / 3 - 1);
  }
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint8_t classId,
    SurfaceMaterial material = SurfaceMaterial::Concrete)
  {
    triangles_.push_back(a);
    triangles_.push_back(b);
    triangles_.push_back(c);
    faceClass_.push_back(classId);
    faceMaterial_.push_back(static_cast<std::uint8_t>(material));
  }
  /// Appends another mesh (vertex indices shifted).
  void append(const LabelledMesh& other);
  void reserve(std::size_t vertices, std::size_t faces);

  /// Interleaved xyz, 3 floats per vertex.
  const std::vector<float>& positions() const noexcept { return positions_; }
  std::vector<float>& positions() noexcept { return positions_; }
  /// Three vertex indices per face.
  const std::vector<std::uint32_t>& triangles() const noexcept { return triangles_; }
  const std::vector<std::uint8_t>& faceClass() const noexcept { return faceClass_; }
  std::vector<std::uint8_t>& faceClass() noexcept { return faceClass_; }
  const std::vector<std::uint8_t>& faceMaterial() const noexcept { return faceMaterial_; }
  std::vector<std::uint8_t>& faceMaterial() noexcept { return faceMaterial_; }

  std::array<float, 3> vertex(std::uint32_t i) const noexcept
  {
    return { positions_[3 * i], positions_[3 * i + 1], positions_[3 * i + 2] };
  }
  double faceArea(std::size_t face) const noexcept;

  /// Counts degenerate and broken faces without changing anything.
  MeshQualityReport inspect(double minArea = 1e-12) const;
  /// Drops faces with a repeated or out-of-range vertex, non-finite vertices or area < minArea;
  /// returns how many were dropped.
  std::size_t removeDegenerateFaces(double minArea = 1e-12);
  /// Keeps only faces of one class (vertices are not compacted).
  LabelledMesh selectClass(std::uint8_t classId) const;

  /// Axis-aligned bounds {minx, miny, minz, maxx, maxy, maxz}; zeros when empty.
  std::array<float, 6> bounds() const noexcept;

  /// Free-form provenance kept for writers ("source", "seed" ...).
  std::vector<std::pair<std::string, std::string>> comments;

private:
  std::vector<float> positions_;
  std::vector<std::uint32_t> triangles_;
  std::vector<std::uint8_t> faceClass_;
  std::vector<std::uint8_t> faceMaterial_;
};

} // namespace trestle
