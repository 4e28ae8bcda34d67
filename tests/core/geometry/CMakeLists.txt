trestle_add_gtest(geometry_tests
  SOURCES VoxelGridTest.cpp VoxelFeaturesTest.cpp RansacGroundTest.cpp TangentBlendTest.cpp
  LIBS trestle::core_geometry Eigen3::Eigen
  LABELS core)
