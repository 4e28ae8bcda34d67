trestle_add_gtest(partition_tests
  SOURCES CutPursuitTest.cpp HierarchicalPartitionTest.cpp PartitionFileTest.cpp
    PartitionParametersJsonTest.cpp PartitionQualityTest.cpp
  LIBS trestle::core_partition
  LABELS core)
trestle_add_gtest(oracle_tests
  SOURCES OracleAnnotatorTest.cpp
  LIBS trestle::core_eval trestle::core_partition
  LABELS core)
