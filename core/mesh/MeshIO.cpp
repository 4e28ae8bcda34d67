#include "core/mesh/MeshIO.h"

#include "core/cloud/ClassSchema.h"
#include "core/util/Error.h"
#include "core/util/Log.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <system_error>

namespace trestle
{

std::optional<MeshFormat> meshFormatFromExtension(const std::filesystem::path& file)
{
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj")
    return MeshFormat::Obj;
  if (ext == ".ply")
    return MeshFormat::Ply;
  if (ext == ".off")
    return MeshFormat::Off;
  if (ext == ".stl")
    return MeshFormat::Stl;
  return std::nullopt;
}

std::filesystem::path classMappingPathFor(const std::filesystem::path& objFile)
{
  auto p = objFile;
  p.replace_extension(".classes.txt");
  return p;
}

LabelledMesh readMesh(const std::filesystem::path& file, const MeshReadOptions& options,
  MeshReadReport* reportOut, Progress* progress)
{
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw FileError(file, "does not exist");
  if (std::filesystem::is_directory(file, ec))
    throw FileError(file, "is a folder, not a mesh file");
  const auto format = meshFormatFromExtension(file);
  if (!format)
    throw FileError(file, "is not a mesh format Trestle reads (use .obj, .ply, .off or .stl)");
  MeshReadReport report;
  LabelledMesh mesh = *format == MeshFormat::Obj
    ? readObjMesh(file, options, report, progress)
    : readOpenMesh(file, *format, options, report);
  report.droppedFaces += mesh.removeDegenerateFaces(options.minFaceArea);
  if (mesh.empty())
    throw FileError(file, report.droppedFaces
        ? "has no usable faces (all " + std::to_string(report.droppedFaces) +
          " are degenerate or zero-area)"
        : "has no faces (a point set or an empty mesh cannot be sampled or ray cast)");
  if (report.droppedFaces)
    log::warning(file.string() + ": dropped " + std::to_string(report.droppedFaces) +
      " degenerate or zero-area faces");
  if (!report.unmappedNames.empty())
  {
    std::string names;
    for (const auto& n : report.unmappedNames)
      names += (names.empty() ? "" : ", ") + n;
    log::warning(file.string() + ": no class rule for " + names + "; their faces get class " +
      std::to_string(options.defaultClass));
  }
  mesh.comments.emplace_back("source", file.filename().string());
  if (reportOut)
    *reportOut = std::move(report);
  return mesh;
}

void writeMesh(const LabelledMesh& mesh, const std::filesystem::path& file)
{
  const auto format = meshFormatFromExtension(file);
  if (!format)
    throw FileError(file, "is not a mesh format Trestle writes (use .obj, .ply, .off or .stl)");
  if (mesh.empty())
    throw FileError(file, "cannot write a mesh without faces");
  if (*format == MeshFormat::Obj)
    writeObjMesh(mesh, file);
  else
  {
    if (*format != MeshFormat::Ply)
    {
      std::set<std::uint8_t> classes(mesh.faceClass().begin(), mesh.faceClass().end());
      if (classes.size() > 1)
        throw FileError(file, "OFF and STL hold one class per file but the mesh has " +
            std::to_string(classes.size()) + "; write PLY or OBJ, or one file per class");
    }
    writeOpenMesh(mesh, file, *format);
  }
}

std::vector<std::filesystem::path> writeMeshPerClass(const LabelledMesh& mesh,
  const std::filesystem::path& directory, const std::string& stem, MeshFormat format)
{
  static const char* ext[] = { ".obj", ".ply", ".off", ".stl" };
  std::set<std::uint8_t> classes(mesh.faceClass().begin(), mesh.faceClass().end());
  std::vector<std::filesystem::path> written;
  const ClassSchema& schema = ClassSchema::bridge4();
  for (std::uint8_t c : classes)
  {
    const ClassInfo* info = schema.find(c);
    const std::string name = info ? info->name : "class" + std::to_string(c);
    auto path = directory / (stem + "." + name + ext[static_cast<int>(format)]);
    writeMesh(mesh.selectClass(c), path);
    written.push_back(path);
  }
  return written;
}

} // namespace trestle
