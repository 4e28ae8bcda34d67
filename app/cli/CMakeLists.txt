# trestle-cli: every headless job, one file per subcommand (registered in CliCommand.h).
add_executable(trestle-cli
  main.cpp
  CliCommand.cpp
  TerminalProgress.cpp
  InfoCommand.cpp
  ConvertCommand.cpp
  PartitionCommand.cpp
  FeaturesCommand.cpp
  EvalCommand.cpp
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
target_link_libraries(trestle-cli PRIVATE trestle::core trestle::compile_options CLI11::CLI11 ZLIB::ZLIB)
target_compile_definitions(trestle-cli PRIVATE TRESTLE_VERSION="${PROJECT_VERSION}")
set_target_properties(trestle-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS trestle-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
