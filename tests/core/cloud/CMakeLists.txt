trestle_add_gtest(cloud_tests
  SOURCES PointCloudTest.cpp ClassSchemaTest.cpp
  LIBS trestle::core_cloud
  LABELS core)
