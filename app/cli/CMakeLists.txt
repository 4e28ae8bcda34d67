# Two binaries from one main (CommandCatalog.h): trestle-cli runs the commands that need only
# clouds, partitions and reports, and starts in a few hundredths of a second because it links
# none of LibTorch, Embree or MPI; it hands the model, simulator and batch commands to
# trestle-cli-jobs (beside it in the build tree, in libexec/trestle when installed).
add_library(trestle_cli_common OBJECT CliCommand.cpp TerminalProgress.cpp)
target_link_libraries(trestle_cli_common PUBLIC trestle::core_util trestle::compile_options CLI11::CLI11)

add_executable(trestle-cli
  main.cpp
  InfoCommand.cpp
  ConvertCommand.cpp
  PartitionCommand.cpp
  FeaturesCommand.cpp
  ExportCommand.cpp
  EvalCommand.cpp)
target_link_libraries(trestle-cli PRIVATE trestle_cli_common trestle::core_io trestle::core_project
  trestle::core_partition
  trestle::core_geometry trestle::core_eval trestle::core_cloud trestle::core_util
  trestle::compile_options CLI11::CLI11)
target_compile_definitions(trestle-cli PRIVATE TRESTLE_VERSION="${PROJECT_VERSION}" TRESTLE_CLI_FRONT=1)
set_target_properties(trestle-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS trestle-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_executable(trestle-cli-jobs
  main.cpp
  ModelInputs.cpp
  TrainCommand.cpp
  InferCommand.cpp
  BatchCommand.cpp
  SceneCommand.cpp
  SimulateCommand.cpp
  DatasetCommand.cpp
  PreviewImage.cpp)
# zlib: the PNG previews of `dataset --preview`.
find_package(ZLIB REQUIRED)
target_link_libraries(trestle-cli-jobs PRIVATE trestle_cli_common trestle::core trestle::compile_options
  CLI11::CLI11 ZLIB::ZLIB)
target_compile_definitions(trestle-cli-jobs PRIVATE TRESTLE_VERSION="${PROJECT_VERSION}")
set_target_properties(trestle-cli-jobs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS trestle-cli-jobs RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/trestle)
# Whoever builds trestle-cli gets every command.
add_dependencies(trestle-cli trestle-cli-jobs)
