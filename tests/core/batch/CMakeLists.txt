trestle_add_gtest(batch_tests
  SOURCES BatchManifestTest.cpp SlurmTest.cpp BatchReportTest.cpp BatchRunTest.cpp
  LIBS trestle::core_batch
  LABELS core)
