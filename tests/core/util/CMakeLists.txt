trestle_add_gtest(util_tests
  SOURCES HashTest.cpp ProgressTest.cpp AtomicFileTest.cpp
  LIBS trestle::core_util
  LABELS core)
