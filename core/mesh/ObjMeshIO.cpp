// OBJ reading and writing with face sets (groups, materials) mapped to classes.

#include "core/cloud/ClassSchema.h"
#include "core/mesh/MeshIO.h"
#include "core/util/AtomicFile.h"
#include "core/util/Error.h"
#include "core/util/Progress.h"

#include <cctype>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <tuple>
#include <sstream>

namespace trestle
{
namespace
{

struct FaceSet
{
  std::string group;
  std::string material;
  std::string object;
};

std::string readWholeFile(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw FileError(file, "cannot be opened for reading");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  in.seekg(0);
  std::string text(size, '\0');
  if (size && !in.read(text.data(), static_cast<std::streamsize>(size)))
    throw FileError(file, "could not be read completely");
  return text;
}

const char* skipSpace(const char* p, const char* end)
{
  while (p < end && (*p == ' ' || *p == '\t'))
    ++p;
  return p;
}

std::string restOfLine(const char* p, const char* end)
{
  p = skipSpace(p, end);
  const char* e = p;
  while (e < end && *e != '\n' && *e != '\r')
    ++e;
  while (e > p && (e[-1] == ' ' || e[-1] == '\t'))
    --e;
  // Groups may list several names; the first one names the face set.
  const char* space = p;
  while (space < e && *space != ' ' && *space != '\t')
    ++space;
  return std::string(p, space);
}

SurfaceMaterial materialFromName(const std::string& name)
{
  for (int m = 0; m < static_cast<int>(SurfaceMaterial::Count); ++m)
    if (name == materialName(static_cast<SurfaceMaterial>(m)))
      return static_cast<SurfaceMaterial>(m);
  return SurfaceMaterial::Concrete;
}

} // namespace

namespace
{

/// What the face lines have built so far: each face's set (group, material, object).
struct ObjFaceSets
{
  std::vector<std::uint32_t> setOfFace;
  std::vector<FaceSet> sets;
  std::map<std::tuple<std::string, std::string, std::string>, std::uint32_t> index;
  FaceSet current;
  std::uint32_t currentSet = UINT32_MAX;

  std::uint32_t setForCurrent()
  {
    if (currentSet != UINT32_MAX)
      return currentSet;
    auto key = std::make_tuple(current.group, current.material, current.object);
    auto [it, inserted] = index.emplace(key, static_cast<std::uint32_t>(sets.size()));
    if (inserted)
      sets.push_back(current);
    return currentSet = it->second;
  }
};

/// "# key: value" lines with a plain key are the provenance the writer keeps (mesh.comments:
/// seed, moving_vehicles ...); other comments are ignored.
void readObjComment(const char* q, const char* lineEnd, LabelledMesh& mesh)
{
  const char* k = skipSpace(q + 1, lineEnd);
  const char* colon = k;
  while (colon < lineEnd && (std::islower(static_cast<unsigned char>(*colon)) ||
                              std::isdigit(static_cast<unsigned char>(*colon)) || *colon == '_'))
    ++colon;
  if (colon > k && colon + 1 < lineEnd && colon[0] == ':' && colon[1] == ' ')
  {
    const char* v = colon + 2;
    const char* vEnd = lineEnd;
    while (vEnd > v && (vEnd[-1] == '\r' || vEnd[-1] == ' '))
      --vEnd;
    mesh.comments.emplace_back(std::string(k, colon), std::string(v, vEnd));
  }
}

/// An "f" line (after "f "): a polygon fanned into triangles of the current face set; fewer
/// than three vertices drop the face.
void readObjFace(const char* q, const char* lineEnd, const std::filesystem::path& file,
  std::size_t lineNo, LabelledMesh& mesh, ObjFaceSets& sets, std::vector<long>& polygon,
  MeshReadReport& report)
{
  polygon.clear();
  while (true)
  {
    q = skipSpace(q, lineEnd);
    if (q >= lineEnd || *q == '\r')
      break;
    long index = 0;
    auto r = std::from_chars(q, lineEnd, index);
    if (r.ec != std::errc() || index == 0)
      throw FileError(file, "line " + std::to_string(lineNo) + ": bad face vertex index");
    // Negative indices count back from the last vertex read so far.
    const long n = static_cast<long>(mesh.vertexCount());
    polygon.push_back(index > 0 ? index - 1 : n + index);
    q = r.ptr;
    while (q < lineEnd && *q != ' ' && *q != '\t' && *q != '\r') // skip /vt/vn
      ++q;
  }
  if (polygon.size() < 3)
  {
    ++report.droppedFaces;
    return;
  }
  if (polygon.size() > 3)
    ++report.polygonsTriangulated;
  const std::uint32_t set = sets.setForCurrent();
  // Out-of-range indices are kept as UINT32_MAX and dropped by removeDegenerateFaces.
  auto idx = [&](long v) {
    return v < 0 ? UINT32_MAX : static_cast<std::uint32_t>(std::min<long>(v, UINT32_MAX));
  };
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
  {
    mesh.addTriangle(idx(polygon[0]), idx(polygon[k]), idx(polygon[k + 1]), 0);
    sets.setOfFace.push_back(set);
  }
}

/// Each face set's class (from its group, material or object name through the class mapping)
/// and surface material, resolved once and given to its faces.
void classifyFaceSets(const std::filesystem::path& file, const MeshReadOptions& options,
  const ObjFaceSets& sets, LabelledMesh& mesh, MeshReadReport& report)
{
  const ClassSchema& schema = ClassSchema::bridge4();
  ClassMapping mapping;
  if (options.mapping)
    mapping = *options.mapping;
  else if (std::filesystem::exists(classMappingPathFor(file)))
    mapping = ClassMapping::fromFile(classMappingPathFor(file), schema);
  else
    mapping = ClassMapping::identity(schema);

  std::vector<std::uint8_t> setClass(sets.sets.size(), options.defaultClass);
  std::vector<SurfaceMaterial> setMaterial(sets.sets.size(), SurfaceMaterial::Concrete);
  for (std::size_t s = 0; s < sets.sets.size(); ++s)
  {
    const FaceSet& fs = sets.sets[s];
    std::optional<std::uint8_t> cls;
    if (options.objNames != ObjNameSource::Material)
      cls = mapping.classOf(fs.group);
    if (!cls && options.objNames != ObjNameSource::Group)
      cls = mapping.classOf(fs.material);
    if (!cls && options.objNames == ObjNameSource::Auto)
      cls = mapping.classOf(fs.object);
    if (cls)
      setClass[s] = *cls;
    else
    {
      std::string name = fs.group.empty() ? fs.material : fs.group;
      report.unmappedNames.push_back(name.empty() ? "(faces outside any group)" : "'" + name + "'");
    }
    setMaterial[s] = materialFromName(fs.material);
  }
  auto& cls = mesh.faceClass();
  auto& mat = mesh.faceMaterial();
  for (std::size_t f = 0; f < cls.size(); ++f)
  {
    cls[f] = setClass[sets.setOfFace[f]];
    mat[f] = static_cast<std::uint8_t>(setMaterial[sets.setOfFace[f]]);
  }
}

} // namespace

LabelledMesh readObjMesh(const std::filesystem::path& file, const MeshReadOptions& options,
  MeshReadReport& report, Progress* progress)
{
  const std::string text = readWholeFile(file);
  const char* p = text.data();
  const char* end = p + text.size();
  LabelledMesh mesh;
  ObjFaceSets sets;
  std::vector<long> polygon;
  std::size_t lineNo = 0;
  std::size_t nextReport = 1 << 24;
  while (p < end)
  {
    ++lineNo;
    const char* lineEnd = static_cast<const char*>(std::memchr(p, '\n', std::size_t(end - p)));
    if (!lineEnd)
      lineEnd = end;
    const char* q = skipSpace(p, lineEnd);
    if (q < lineEnd && q[0] == '#')
      readObjComment(q, lineEnd, mesh);
    else if (q + 1 < lineEnd && q[0] == 'v' && (q[1] == ' ' || q[1] == '\t'))
    {
      float xyz[3];
      q += 2;
      for (float& c : xyz)
      {
        q = skipSpace(q, lineEnd);
        auto r = std::from_chars(q, lineEnd, c);
        if (r.ec != std::errc())
          throw FileError(file, "line " + std::to_string(lineNo) + ": a vertex needs 3 numbers");
        q = r.ptr;
      }
      mesh.addVertex(xyz[0], xyz[1], xyz[2]);
    }
    else if (q + 1 < lineEnd && q[0] == 'f' && (q[1] == ' ' || q[1] == '\t'))
      readObjFace(q + 2, lineEnd, file, lineNo, mesh, sets, polygon, report);
    else if (q + 1 < lineEnd && (q[0] == 'g' || q[0] == 'o') && (q[1] == ' ' || q[1] == '\t'))
    {
      (q[0] == 'g' ? sets.current.group : sets.current.object) = restOfLine(q + 2, lineEnd);
      sets.currentSet = UINT32_MAX;
    }
    else if (lineEnd - q > 7 && std::strncmp(q, "usemtl", 6) == 0)
    {
      sets.current.material = restOfLine(q + 6, lineEnd);
      sets.currentSet = UINT32_MAX;
    }
    p = lineEnd + 1;
    if (std::size_t(p - text.data()) > nextReport)
    {
      nextReport += 1 << 24;
      reportProgress(progress, double(p - text.data()) / double(text.size()));
    }
  }
  classifyFaceSets(file, options, sets, mesh, report);
  return mesh;
}

namespace
{
void appendFloat(std::string& out, float v)
{
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

} // namespace

void writeObjMesh(const LabelledMesh& mesh, const std::filesystem::path& file)
{
  const ClassSchema& schema = ClassSchema::bridge4();
  std::string out;
  out.reserve(mesh.vertexCount() * 30 + mesh.faceCount() * 24);
  auto mtl = file;
  mtl.replace_extension(".mtl");
  out += "# Trestle labelled mesh: groups name classes (see " +
    classMappingPathFor(file).filename().string() + "), materials name surfaces\n";
  for (const auto& [k, v] : mesh.comments)
    out += "# " + k + ": " + v + "\n";
  out += "mtllib " + mtl.filename().string() + "\n";
  const auto& pos = mesh.positions();
  for (std::size_t i = 0; i < pos.size(); i += 3)
  {
    out += "v ";
    appendFloat(out, pos[i]);
    out += ' ';
    appendFloat(out, pos[i + 1]);
    out += ' ';
    appendFloat(out, pos[i + 2]);
    out += '\n';
  }
  // Faces grouped by (class, material), in a fixed order so equal meshes give equal files.
  std::map<std::pair<int, int>, std::vector<std::uint32_t>> groups;
  for (std::size_t f = 0; f < mesh.faceCount(); ++f)
    groups[{ mesh.faceClass()[f], mesh.faceMaterial()[f] }].push_back(static_cast<std::uint32_t>(f));
  ClassMapping mapping;
  std::set<int> usedClasses;
  std::set<int> usedMaterials;
  char buf[16];
  for (const auto& [key, faces] : groups)
  {
    const ClassInfo* info = schema.find(static_cast<std::uint8_t>(key.first));
    const std::string name = info ? info->name
      : key.first == 255      ? std::string("unlabelled")
                              : "class" + std::to_string(key.first);
    if (usedClasses.insert(key.first).second)
      mapping.addRule(name, static_cast<std::uint8_t>(key.first));
    usedMaterials.insert(key.second);
    out += "g " + name + "\nusemtl " + materialName(static_cast<SurfaceMaterial>(key.second)) +
      "\n";
    for (std::uint32_t f : faces)
    {
      out += 'f';
      for (int k = 0; k < 3; ++k)
      {
        out += ' ';
        auto r = std::to_chars(buf, buf + sizeof buf, mesh.triangles()[3 * f + k] + 1);
        out.append(buf, r.ptr);
      }
      out += '\n';
    }
  }
  std::string materials = "# Trestle surface materials (Kd = grey of the LiDAR reflectivity)\n";
  for (int m : usedMaterials)
  {
    const float r = materialReflectivity(static_cast<SurfaceMaterial>(m));
    std::ostringstream s;
    s << "newmtl " << materialName(static_cast<SurfaceMaterial>(m)) << "\nKd " << r << ' ' << r
      << ' ' << r << "\n";
    materials += s.str();
  }
  writeFileAtomically(file, out);
  writeFileAtomically(mtl, materials);
  writeFileAtomically(classMappingPathFor(file), mapping.toText());
}

} // namespace trestle
