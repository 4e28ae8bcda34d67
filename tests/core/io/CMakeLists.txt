# io_tests: readers and writers of every format. Each format's tests are their own files; add
# new ones to this list.
set(IO_TEST_SOURCES
  LasRoundTripTest.cpp
  LasRealDataTest.cpp
  LasBadInputTest.cpp
  LazTest.cpp
  CloudCompare.h
  PcdRoundTripTest.cpp
  PcdBadInputTest.cpp
  IoTestFiles.h
  PlyRoundTripTest.cpp
  PlyBadInputTest.cpp
  AsciiIOTest.cpp
  LabelExportTest.cpp
)
trestle_add_gtest(io_tests
  SOURCES ${IO_TEST_SOURCES}
  LIBS trestle::core_io ${PCL_LIBRARIES}
  LABELS core)
