trestle_add_gtest(labels_tests
  SOURCES LabelHistoryTest.cpp SuperpointIndexTest.cpp BrushSelectionTest.cpp BrushStrokeTest.cpp
    ClipRegionTest.cpp
  LIBS trestle::core_labels
  LABELS core)
