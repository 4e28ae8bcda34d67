trestle_add_gtest(eval_tests
  SOURCES ConfusionMatrixTest.cpp ReportWritersTest.cpp
  LIBS trestle::core_eval nlohmann_json::nlohmann_json
  LABELS core)
