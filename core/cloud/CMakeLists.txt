file(READ ${PROJECT_SOURCE_DIR}/resources/schemas/bridge-4class.json TRESTLE_BRIDGE4_JSON)
configure_file(DefaultSchema.h.in ${PROJECT_BINARY_DIR}/generated/core/cloud/DefaultSchema.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/resources/schemas/bridge-4class.json)

trestle_core_module(cloud
  SOURCES ScalarType.cpp Column.cpp PointCloud.cpp ClassSchema.cpp
  DEPENDS util
  LIBS nlohmann_json::nlohmann_json)
target_include_directories(trestle_core_cloud PRIVATE ${PROJECT_BINARY_DIR}/generated)
