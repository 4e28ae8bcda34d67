trestle_add_gtest(geometry_tests
  SOURCES VoxelGridTest.cpp VoxelFeaturesTest.cpp RansacGroundTest.cpp
  LIBS trestle::core_geometry
  LABELS core)
