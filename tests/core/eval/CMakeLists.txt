trestle_add_gtest(eval_tests
  SOURCES ConfusionMatrixTest.cpp ReportWritersTest.cpp TruthCodesTest.cpp
  LIBS trestle::core_eval nlohmann_json::nlohmann_json
  LABELS core)
