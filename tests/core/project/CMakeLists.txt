trestle_add_gtest(project_tests
  SOURCES ProjectFileTest.cpp EditEncodingTest.cpp ProjectBlobsTest.cpp ProjectLabelsTest.cpp
  LIBS trestle::core_project
  LABELS core)
