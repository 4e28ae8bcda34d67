trestle_core_module(sim
  SOURCES MeshBuilder.cpp BridgeParameters.cpp BridgeStructure.cpp BridgeFamilies.cpp
    DeckFurniture.cpp SceneBackground.cpp SceneExtras.cpp BridgeAlignment.cpp
    SurfaceSampler.cpp RayCaster.cpp BridgeLayout.cpp FlightPath.cpp RegistrationError.cpp
    LidarSimulator.cpp ScannerSimulator.cpp VoxelFilter.cpp MovingVehicle.cpp
  DEPENDS mesh cloud util
  LIBS embree)
