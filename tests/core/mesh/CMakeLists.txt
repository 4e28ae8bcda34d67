trestle_add_gtest(mesh_tests
  SOURCES MeshIOTest.cpp
  LIBS trestle::core_mesh
  LABELS core)
