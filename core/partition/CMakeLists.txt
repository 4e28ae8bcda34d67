trestle_core_module(partition
  SOURCES BinaryGraphCut.cpp ContactRefinement.cpp CutPursuit.cpp HierarchicalPartition.cpp PartitionFile.cpp
    PartitionQuality.cpp PartitionParametersJson.cpp
  DEPENDS geometry cloud util
  LIBS Boost::graph nlohmann_json::nlohmann_json Eigen3::Eigen nanoflann::nanoflann)
