#pragma once
// Reading and writing labelled triangle meshes: OBJ (groups or materials name the class through a
// ClassMapping), PLY (face property class/label, optional material), OFF and STL (geometry only,
// one class per file). PLY, OFF and STL go through OpenMesh; OBJ has its own reader because
// OpenMesh's does not report group names.

#include "core/mesh/ClassMapping.h"
#include "core/mesh/LabelledMesh.h"

#include <filesystem>
#include <optional>
#include <string>

namespace trestle
{

class Progress;

enum class MeshFormat
{
  Obj,
  Ply,
  Off,
  Stl
};

std::optional<MeshFormat> meshFormatFromExtension(const std::filesystem::path& file);

enum class ObjNameSource
{
  Auto, ///< the group name, or the material when no rule matches the group
  Group,
  Material
};

struct MeshReadOptions
{
  /// OBJ: face-set name to class. Without one, names equal to a schema class name map to it and a
  /// mapping file "<stem>.classes.txt" beside the OBJ is used when present.
  std::optional<ClassMapping> mapping;
  ObjNameSource objNames = ObjNameSource::Auto;
  /// Class of faces no rule names, and of every face of an OFF/STL file.
  std::uint8_t defaultClass = 255;
  /// Faces smaller than this (m²) count as degenerate and are dropped with a warning.
  double minFaceArea = 1e-12;
};

struct MeshReadReport
{
  std::size_t droppedFaces = 0; ///< degenerate, zero-area or with bad indices
  std::size_t polygonsTriangulated = 0;
  std::vector<std::string> unmappedNames; ///< OBJ face sets that got defaultClass
};

/// Reads a mesh; throws FileError naming the file when it cannot be read, has no usable faces or
/// a mapping rule names an unknown class. Degenerate faces are dropped (counted in the report and
/// logged as a warning); non-manifold meshes are read as they are.
LabelledMesh readMesh(const std::filesystem::path& file, const MeshReadOptions& options = {},
  MeshReadReport* report = nullptr, Progress* progress = nullptr);

/// Writes a mesh in the format its extension names. OBJ also writes "<stem>.mtl" and the class
/// mapping "<stem>.classes.txt" beside it; PLY stores uchar face properties class and material.
/// OFF and STL hold one class: a mesh with several throws (use writeMeshPerClass). Atomic: a
/// temporary file is renamed over the target.
void writeMesh(const LabelledMesh& mesh, const std::filesystem::path& file);

/// Writes one file per class present, "<stem>.<class name>.<ext>"; returns the paths written.
std::vector<std::filesystem::path> writeMeshPerClass(const LabelledMesh& mesh,
  const std::filesystem::path& directory, const std::string& stem, MeshFormat format);

/// The mapping file written beside an OBJ: "<stem>.classes.txt".
std::filesystem::path classMappingPathFor(const std::filesystem::path& objFile);

// Per-format entry points (used by readMesh/writeMesh).
LabelledMesh readObjMesh(const std::filesystem::path& file, const MeshReadOptions& options,
  MeshReadReport& report, Progress* progress);
void writeObjMesh(const LabelledMesh& mesh, const std::filesystem::path& file);
LabelledMesh readOpenMesh(const std::filesystem::path& file, MeshFormat format,
  const MeshReadOptions& options, MeshReadReport& report);
void writeOpenMesh(const LabelledMesh& mesh, const std::filesystem::path& file, MeshFormat format);

} // namespace trestle
