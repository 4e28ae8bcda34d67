trestle_add_gtest(partition_tests
  SOURCES CutPursuitTest.cpp HierarchicalPartitionTest.cpp PartitionFileTest.cpp
    PartitionParametersJsonTest.cpp
  LIBS trestle::core_partition
  LABELS core)
