trestle_core_module(mesh
  SOURCES LabelledMesh.cpp ClassMapping.cpp MeshIO.cpp ObjMeshIO.cpp OpenMeshIO.cpp
  DEPENDS cloud util
  LIBS OpenMeshCore)
