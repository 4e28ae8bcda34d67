// PLY, OFF and STL meshes through OpenMesh. Face properties "class"/"label" (any integer or float
// type) and "material" come through OpenMesh's custom-property support.

#include "core/mesh/MeshIO.h"
#include "core/util/Error.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cmath>

namespace trestle
{
namespace
{

using OmMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// Reads a face property of unknown scalar type into `out` as class ids; false when absent.
template <class T>
bool readFaceProperty(OmMesh& m, const char* name, std::vector<std::uint8_t>& out)
{
  OpenMesh::FPropHandleT<T> h;
  if (!m.get_property_handle(h, name))
    return false;
  out.resize(m.n_faces());
  for (auto f : m.faces())
  {
    const double v = static_cast<double>(m.property(h, f));
    out[static_cast<std::size_t>(f.idx())] =
      (std::isfinite(v) && v >= 0 && v <= 255 && v == std::floor(v)) ? static_cast<std::uint8_t>(v)
                                                                      : 255;
  }
  return true;
}

bool readAnyFaceProperty(OmMesh& m, const char* name, std::vector<std::uint8_t>& out)
{
  return readFaceProperty<unsigned char>(m, name, out) ||
    readFaceProperty<signed char>(m, name, out) || readFaceProperty<char>(m, name, out) ||
    readFaceProperty<short>(m, name, out) || readFaceProperty<unsigned short>(m, name, out) ||
    readFaceProperty<int>(m, name, out) || readFaceProperty<unsigned int>(m, name, out) ||
    readFaceProperty<float>(m, name, out) || readFaceProperty<double>(m, name, out);
}

} // namespace

LabelledMesh readOpenMesh(const std::filesystem::path& file, MeshFormat format,
  const MeshReadOptions& options, MeshReadReport& report)
{
  OmMesh om;
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::Custom;
  if (!OpenMesh::IO::read_mesh(om, file.string(), opt))
    throw FileError(file, "could not be read as a mesh (OpenMesh rejected it: damaged or not a " +
        std::string(format == MeshFormat::Ply ? "PLY" : format == MeshFormat::Off ? "OFF" : "STL") +
        " mesh)");
  LabelledMesh mesh;
  mesh.reserve(om.n_vertices(), om.n_faces());
  for (auto v : om.vertices())
  {
    const auto& p = om.point(v);
    mesh.addVertex(p[0], p[1], p[2]);
  }
  std::vector<std::uint8_t> classes;
  std::vector<std::uint8_t> materials;
  bool hasClass = false;
  if (format == MeshFormat::Ply)
  {
    for (const char* name : { "class", "label", "classification", "scalar_class", "sem_class" })
      if ((hasClass = readAnyFaceProperty(om, name, classes)))
        break;
    readAnyFaceProperty(om, "material", materials);
  }
  for (auto f : om.faces())
  {
    std::uint32_t idx[3];
    int k = 0;
    for (auto v : om.fv_range(f))
    {
      if (k < 3)
        idx[k] = static_cast<std::uint32_t>(v.idx());
      ++k;
    }
    if (k != 3)
    {
      ++report.droppedFaces;
      continue;
    }
    const auto fi = static_cast<std::size_t>(f.idx());
    const std::uint8_t cls = hasClass ? classes[fi] : options.defaultClass;
    const std::uint8_t mat = fi < materials.size() &&
        materials[fi] < static_cast<std::uint8_t>(SurfaceMaterial::Count)
      ? materials[fi]
      : 0;
    mesh.addTriangle(idx[0], idx[1], idx[2], cls, static_cast<SurfaceMaterial>(mat));
  }
  return mesh;
}

void writeOpenMesh(const LabelledMesh& mesh, const std::filesystem::path& file, MeshFormat format)
{
  OmMesh om;
  om.reserve(mesh.vertexCount(), 3 * mesh.faceCount(), mesh.faceCount());
  std::vector<OmMesh::VertexHandle> handles;
  handles.reserve(mesh.vertexCount());
  for (std::uint32_t i = 0; i < mesh.vertexCount(); ++i)
  {
    const auto p = mesh.vertex(i);
    handles.push_back(om.add_vertex(OmMesh::Point(p[0], p[1], p[2])));
  }
  OpenMesh::FPropHandleT<unsigned char> cls, mat;
  om.add_property(cls, "class");
  om.property(cls).set_persistent(true);
  om.add_property(mat, "material");
  om.property(mat).set_persistent(true);
  std::size_t skipped = 0;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f)
  {
    const std::uint32_t* t = &mesh.triangles()[3 * f];
    // A non-manifold edge makes add_face fail; give that face its own vertices so that nothing
    // is lost (the file then holds duplicate vertices, which every reader accepts).
    auto fh = om.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
    if (!fh.is_valid())
    {
      OmMesh::VertexHandle v[3];
      for (int k = 0; k < 3; ++k)
        v[k] = om.add_vertex(om.point(handles[t[k]]));
      fh = om.add_face(v[0], v[1], v[2]);
    }
    if (!fh.is_valid())
    {
      ++skipped;
      continue;
    }
    om.property(cls, fh) = mesh.faceClass()[f];
    om.property(mat, fh) = mesh.faceMaterial()[f];
  }
  if (skipped)
    throw FileError(file, std::to_string(skipped) + " faces could not be stored");
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::Binary;
  if (format == MeshFormat::Ply)
    opt += OpenMesh::IO::Options::Custom;
  // The temporary keeps the extension: OpenMesh picks the writer from it.
  auto tmp = file;
  tmp.replace_extension(".tmp" + file.extension().string());
  if (!OpenMesh::IO::write_mesh(om, tmp.string(), opt))
  {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw FileError(file, "could not be written (OpenMesh failed: folder missing or disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec)
    throw FileError(file, "could not be renamed into place: " + ec.message());
}

} // namespace trestle
