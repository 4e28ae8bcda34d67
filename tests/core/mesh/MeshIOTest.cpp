#include "core/mesh/MeshIO.h"
#include "core/util/Error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace trestle;

namespace
{

std::filesystem::path tempDir()
{
  auto d = std::filesystem::temp_directory_path() /
    ("trestle-mesh-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
      ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

void writeText(const std::filesystem::path& f, const std::string& text)
{
  std::ofstream(f, std::ios::binary) << text;
}

/// Two unit squares: one superstructure (concrete), one parapet (steel).
LabelledMesh twoSquares()
{
  LabelledMesh m;
  for (int s = 0; s < 2; ++s)
  {
    const float x = 2.0f * s;
    auto a = m.addVertex(x, 0, 0), b = m.addVertex(x + 1, 0, 0), c = m.addVertex(x + 1, 1, 0.5f),
         d = m.addVertex(x, 1, 0.5f);
    const std::uint8_t cls = s ? 3 : 2;
    const auto mat = s ? SurfaceMaterial::Steel : SurfaceMaterial::Concrete;
    m.addTriangle(a, b, c, cls, mat);
    m.addTriangle(a, c, d, cls, mat);
  }
  return m;
}

void expectSameMesh(const LabelledMesh& a, const LabelledMesh& b)
{
  ASSERT_EQ(a.faceCount(), b.faceCount());
  // Faces may be regrouped by class, so compare per-class areas and material sets.
  double areaA[4] = {}, areaB[4] = {};
  for (std::size_t f = 0; f < a.faceCount(); ++f)
    areaA[a.faceClass()[f] & 3] += a.faceArea(f);
  for (std::size_t f = 0; f < b.faceCount(); ++f)
    areaB[b.faceClass()[f] & 3] += b.faceArea(f);
  for (int c = 0; c < 4; ++c)
    EXPECT_NEAR(areaA[c], areaB[c], 1e-6) << "class " << c;
  for (std::size_t f = 0; f < b.faceCount(); ++f)
    EXPECT_EQ(b.faceMaterial()[f], b.faceClass()[f] == 3 ? std::uint8_t(SurfaceMaterial::Steel)
                                                         : std::uint8_t(SurfaceMaterial::Concrete));
}

} // namespace

TEST(MeshIO, ObjRoundTripKeepsClassesAndMaterials)
{
  const auto dir = tempDir();
  const LabelledMesh m = twoSquares();
  writeMesh(m, dir / "scene.obj");
  EXPECT_TRUE(std::filesystem::exists(dir / "scene.classes.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "scene.mtl"));
  expectSameMesh(m, readMesh(dir / "scene.obj"));
}

TEST(MeshIO, PlyRoundTripKeepsFaceClassThroughOpenMesh)
{
  const auto dir = tempDir();
  const LabelledMesh m = twoSquares();
  writeMesh(m, dir / "scene.ply");
  const LabelledMesh r = readMesh(dir / "scene.ply");
  expectSameMesh(m, r);
  EXPECT_EQ(r.faceClass()[0], 2);
  EXPECT_EQ(r.faceClass()[3], 3);
}

TEST(MeshIO, PlyFacePropertyNamedLabelOfTypeIntIsRead)
{
  const auto dir = tempDir();
  writeText(dir / "l.ply",
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 2\nproperty list uchar int vertex_indices\nproperty int label\nend_header\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 1\n3 0 2 3 3\n");
  const LabelledMesh r = readMesh(dir / "l.ply");
  ASSERT_EQ(r.faceCount(), 2u);
  EXPECT_EQ(r.faceClass()[0], 1);
  EXPECT_EQ(r.faceClass()[1], 3);
}

TEST(MeshIO, OffAndStlHoldOneClassPerFile)
{
  const auto dir = tempDir();
  EXPECT_THROW(writeMesh(twoSquares(), dir / "two.off"), FileError);
  const auto files = writeMeshPerClass(twoSquares(), dir, "part", MeshFormat::Stl);
  ASSERT_EQ(files.size(), 2u);
  MeshReadOptions o;
  o.defaultClass = 1;
  const LabelledMesh r = readMesh(files[0], o);
  EXPECT_EQ(r.faceCount(), 2u);
  EXPECT_EQ(r.faceClass()[0], 1);
  writeMesh(twoSquares().selectClass(3), dir / "para.off");
  EXPECT_EQ(readMesh(dir / "para.off", o).faceCount(), 2u);
}

TEST(MeshIO, ObjGroupsAndMaterialsMapToClassesThroughTheMappingFile)
{
  const auto dir = tempDir();
  writeText(dir / "b.obj",
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n"
    "g Girder_01\nf 1 2 3\n"
    "g Pier_A\nf 1 3 4\n"
    "g misc\nusemtl Railing_steel\nf -5 -4 -1\n"
    "g Tree_7\nusemtl bark\nf 2 3 5\n");
  writeText(dir / "map.txt", "# comment\nGirder* superstructure\nPier* 1\n*Railing* parapet\n");
  MeshReadOptions o;
  o.mapping = ClassMapping::fromFile(dir / "map.txt", ClassSchema::bridge4());
  o.defaultClass = 0;
  MeshReadReport report;
  const LabelledMesh r = readMesh(dir / "b.obj", o, &report);
  ASSERT_EQ(r.faceCount(), 4u);
  EXPECT_EQ(r.faceClass()[0], 2);
  EXPECT_EQ(r.faceClass()[1], 1);
  EXPECT_EQ(r.faceClass()[2], 3); // no rule for group "misc": the material decides
  EXPECT_EQ(r.faceClass()[3], 0); // unmapped: the default class, and reported
  ASSERT_EQ(report.unmappedNames.size(), 1u);
  EXPECT_NE(report.unmappedNames[0].find("Tree_7"), std::string::npos);
}

TEST(MeshIO, UnknownClassNameInMappingIsAnErrorNamingTheLine)
{
  try
  {
    ClassMapping::parse("Girder* superstructure\nPier* substructre\n", ClassSchema::bridge4(), "map.txt");
    FAIL() << "no error";
  }
  catch (const Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("substructre"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ClassMapping::parse("Pier*\n", ClassSchema::bridge4()), Error);
  EXPECT_THROW(ClassMapping::parse("Pier* 77\n", ClassSchema::bridge4()), Error);
}

TEST(MeshIO, MeshWithoutFacesIsAClearError)
{
  const auto dir = tempDir();
  writeText(dir / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  try
  {
    readMesh(dir / "points.obj");
    FAIL() << "no error";
  }
  catch (const FileError& e)
  {
    EXPECT_NE(std::string(e.what()).find("no faces"), std::string::npos) << e.what();
  }
  writeText(dir / "empty.off", "OFF\n0 0 0\n");
  EXPECT_THROW(readMesh(dir / "empty.off"), FileError);
  EXPECT_THROW(readMesh(dir / "missing.obj"), FileError);
  writeText(dir / "garbage.ply", "this is not a ply file");
  EXPECT_THROW(readMesh(dir / "garbage.ply"), FileError);
}

TEST(MeshIO, DegenerateAndZeroAreaFacesAreDroppedAndCounted)
{
  const auto dir = tempDir();
  writeText(dir / "d.obj",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\n"
    "f 1 2 3\n"      // fine
    "f 1 1 2\n"      // repeated vertex
    "f 1 2 4\n"      // collinear: zero area
    "f 1 2 9\n");    // index past the vertices
  MeshReadReport report;
  const LabelledMesh r = readMesh(dir / "d.obj", {}, &report);
  EXPECT_EQ(r.faceCount(), 1u);
  EXPECT_EQ(report.droppedFaces, 3u);
  writeText(dir / "all-bad.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_THROW(readMesh(dir / "all-bad.obj"), FileError);
}

TEST(MeshIO, NonManifoldMeshesKeepEveryFace)
{
  const auto dir = tempDir();
  // Three triangles on one edge, plus a Moebius-like flipped neighbour.
  writeText(dir / "nm.off", "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                            "3 0 1 2\n3 0 1 3\n3 0 1 4\n3 1 0 2\n");
  MeshReadOptions o;
  o.defaultClass = 2;
  const LabelledMesh r = readMesh(dir / "nm.off", o);
  EXPECT_EQ(r.faceCount(), 4u);
  // And they survive writing through OpenMesh.
  writeMesh(r, dir / "nm.ply");
  EXPECT_EQ(readMesh(dir / "nm.ply").faceCount(), 4u);
}

TEST(MeshIO, GlobMatching)
{
  EXPECT_TRUE(globMatch("Pier*", "Pier_01"));
  EXPECT_TRUE(globMatch("*rail*", "steel_railing"));
  EXPECT_TRUE(globMatch("P?er", "Pier"));
  EXPECT_FALSE(globMatch("Pier*", "pier_01"));
  EXPECT_FALSE(globMatch("a*b", "acbd"));
}
