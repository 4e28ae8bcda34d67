trestle_core_module(eval
  SOURCES ConfusionMatrix.cpp SegmentationMetrics.cpp EvaluationReport.cpp ReportWriters.cpp
    JsonReportWriter.cpp CsvReportWriter.cpp HtmlReportWriter.cpp OracleAnnotator.cpp
    TruthCodes.cpp Reliability.cpp
  DEPENDS cloud util labels partition
  LIBS nlohmann_json::nlohmann_json TBB::tbb)
