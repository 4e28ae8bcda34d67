trestle_add_gtest(util_tests
  SOURCES HashTest.cpp ProgressTest.cpp
  LIBS trestle::core_util
  LABELS core)
