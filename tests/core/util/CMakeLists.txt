trestle_add_gtest(util_tests
  SOURCES HashTest.cpp ProgressTest.cpp AtomicFileTest.cpp DataPathsTest.cpp
  LIBS trestle::core_util
  LABELS core)
