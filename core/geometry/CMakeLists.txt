trestle_core_module(geometry
  SOURCES VoxelGrid.cpp VoxelFeatures.cpp GroundModel.cpp RansacGroundPlane.cpp AdjacencyGraph.h
    TangentBlend.h
  DEPENDS cloud util
  LIBS Eigen3::Eigen nanoflann::nanoflann ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_COMMON_LIBRARIES})
