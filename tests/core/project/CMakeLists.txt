trestle_add_gtest(project_tests
  SOURCES ProjectFileTest.cpp EditEncodingTest.cpp ProjectBlobsTest.cpp
  LIBS trestle::core_project
  LABELS core)
