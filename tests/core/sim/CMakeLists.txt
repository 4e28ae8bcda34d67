trestle_add_gtest(sim_tests
  SOURCES LidarSimulatorTest.cpp BridgeGeneratorTest.cpp SurfaceSamplerTest.cpp
    MovingVehicleTest.cpp ScannerSimulatorTest.cpp BridgeFamiliesTest.cpp
  LIBS trestle::core_sim trestle::core_io
  LABELS core)
