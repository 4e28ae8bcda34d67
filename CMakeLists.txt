cmake_minimum_required(VERSION 3.25)
# Debian 12's VTK 9.1 config needs the C language enabled (and MPI found) before find_package(VTK).
project(Trestle VERSION 0.1.0
  DESCRIPTION "Annotation and review of bridge point clouds with superpoints"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/packaging/cmake)

option(TRESTLE_BUILD_GUI "Build the Qt/VTK application and widgets" ON)
option(TRESTLE_BUILD_TESTS "Build the test suite" ON)
option(TRESTLE_BUILD_BENCH "Build trestle-bench" ON)
option(TRESTLE_STRICT "Treat warnings as errors (-Wall -Wextra -Werror)" OFF)
set(TRESTLE_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address;undefined or thread")
option(TRESTLE_FUZZ "Build libFuzzer targets for the readers (needs clang)" OFF)
option(TRESTLE_USE_CCACHE "Use ccache when it is installed" ON)

if(TRESTLE_USE_CCACHE)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
    set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  endif()
endif()

include(TrestleCompileOptions)

# ---- third-party libraries (Debian 12 packages) ---------------------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(PCL 1.13 REQUIRED COMPONENTS common io sample_consensus kdtree)
find_package(Torch REQUIRED)

if(TRESTLE_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Concurrent Svg LinguistTools Test)
  find_package(MPI QUIET)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    GUISupportQt RenderingOpenGL2 RenderingCore RenderingLOD InteractionStyle InteractionWidgets
    RenderingAnnotation IOImage CommonCore CommonDataModel)
endif()

add_subdirectory(core)
if(TRESTLE_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources)
if(TRESTLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(translations)
add_subdirectory(packaging)

# ---- configure summary ---------------------------------------------------------------------
message(STATUS "")
message(STATUS "Trestle ${PROJECT_VERSION} configuration")
message(STATUS "  build type        : ${CMAKE_BUILD_TYPE}")
message(STATUS "  compiler          : ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
message(STATUS "  GUI (Qt ${Qt5_VERSION}, VTK ${VTK_VERSION}) : ${TRESTLE_BUILD_GUI}")
message(STATUS "  tests / bench     : ${TRESTLE_BUILD_TESTS} / ${TRESTLE_BUILD_BENCH}")
message(STATUS "  strict warnings   : ${TRESTLE_STRICT}")
message(STATUS "  sanitizers        : ${TRESTLE_SANITIZE}")
message(STATUS "  fuzz targets      : ${TRESTLE_FUZZ}")
message(STATUS "  PCL ${PCL_VERSION}, Eigen ${Eigen3_VERSION}, TBB ${TBB_VERSION}, Torch ${Torch_VERSION}")
message(STATUS "  ccache            : ${CCACHE_PROGRAM}")
message(STATUS "")
