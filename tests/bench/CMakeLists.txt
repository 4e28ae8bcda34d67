# trestle-bench: one subcommand per area (load, save, render, partition, infer, brush, sim).
# Each subcommand is a file that registers itself (BenchCommand.h); output is one
# "name: value unit" line per figure so runs can be compared across commits.
add_executable(trestle-bench
  main.cpp
  BenchCommand.cpp
  BenchUtil.cpp
  BenchClouds.cpp LoadBench.cpp LazBench.cpp SaveBench.cpp
  InferBench.cpp
  PartitionBench.cpp
  KnnBench.cpp
  OracleBench.cpp
  BrushBench.cpp
  SimBench.cpp)
target_link_libraries(trestle-bench PRIVATE trestle::core trestle::compile_options CLI11::CLI11
  ${PCL_KDTREE_LIBRARIES})
target_include_directories(trestle-bench PRIVATE ${PCL_INCLUDE_DIRS})
set_target_properties(trestle-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_compile_definitions(trestle-bench PRIVATE TRESTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRESTLE_SHARED_DATA="${TRESTLE_SHARED_DATA}")
# render draws through the real CloudView, so it exists only in GUI builds.
if(TRESTLE_BUILD_GUI)
  target_sources(trestle-bench PRIVATE RenderBench.cpp BrushViewBench.cpp)
  target_link_libraries(trestle-bench PRIVATE trestle::widgets)
  target_compile_definitions(trestle-bench PRIVATE TRESTLE_BENCH_GUI=1)
endif()
# The load benchmark measures peak memory in this small process (only the I/O library linked).
add_executable(trestle-load-probe LoadProbe.cpp)
target_link_libraries(trestle-load-probe PRIVATE trestle::core_io trestle::compile_options)
set_target_properties(trestle-load-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_dependencies(trestle-bench trestle-load-probe)

# CI runs every subcommand in --quick mode; each prints its figures and fails on broken output.
# Global options go before the subcommand (CLI11).
add_test(NAME bench.quick COMMAND trestle-bench --quick --workdir ${CMAKE_CURRENT_BINARY_DIR}/quick all)
set_tests_properties(bench.quick PROPERTIES LABELS bench TIMEOUT 900)
