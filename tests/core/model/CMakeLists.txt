trestle_add_gtest(model_tests
  SOURCES SuperpointTransformerTest.cpp SegmentOpsTest.cpp PointStageTest.cpp
    TrainingInputsTest.cpp GeneralisationTest.cpp SyntheticPartition.cpp
  LIBS trestle::core_model "${TORCH_LIBRARIES}"
  LABELS core)
