trestle_add_gtest(labels_tests
  SOURCES LabelHistoryTest.cpp
  LIBS trestle::core_labels
  LABELS core)
