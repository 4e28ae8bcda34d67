find_package(GTest REQUIRED)
include(GoogleTest)

# trestle_add_gtest(NAME SOURCES ... [LIBS ...]): one GoogleTest executable, its tests registered
# with ctest one by one. TRESTLE_SOURCE_DIR and TRESTLE_SHARED_DATA point at fixtures.
function(trestle_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock
    trestle::compile_options)
  target_compile_definitions(${name} PRIVATE
    TRESTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRESTLE_SHARED_DATA="${TRESTLE_SHARED_DATA}"
    TRESTLE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# Real measured clouds live beside the repository (../shared/data/real); tests that need them
# skip with a message when the folder is absent.
get_filename_component(_shared "${PROJECT_SOURCE_DIR}/../shared/data/real" ABSOLUTE)
set(TRESTLE_SHARED_DATA "${_shared}" CACHE PATH "Folder of real point clouds used by tests")

add_subdirectory(core)
add_subdirectory(cli)
add_subdirectory(batch)
if(TRESTLE_BUILD_GUI)
  add_subdirectory(gui)
  add_subdirectory(packaging)
endif()
if(TRESTLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(TRESTLE_FUZZ)
  add_subdirectory(fuzz)
endif()
# Bounded runs of fuzzers built by a clang build (packaging/run-tests.sh): fuzz.<format> tests.
include(fuzz/FuzzTests.cmake)
