set(CMAKE_AUTOMOC ON)
# The window's assembly is a library so the GUI tests drive the same MainWindow the app shows.
add_library(trestle_gui STATIC
  AnnotationDocument.cpp
  AnnotationJobs.cpp
  ExportActions.cpp
  JobProgressWidget.cpp
  JobRunner.cpp
  MainWindow.cpp
  MainWindowSession.cpp
  MainWindowTools.cpp
  PreferencesDialog.cpp
  ProjectController.cpp
  RecentFiles.cpp
  ReviewPanel.cpp
  ReviewStatistics.cpp
  StartScreen.cpp
  Screenshot.cpp
  StrokeScript.cpp
  UncertaintyQueue.cpp)
add_library(trestle::gui ALIAS trestle_gui)
target_include_directories(trestle_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(trestle_gui PUBLIC trestle::widgets trestle::translations
  PRIVATE trestle::compile_options)

add_executable(trestle main.cpp)
target_link_libraries(trestle PRIVATE trestle::gui trestle::compile_options)
target_compile_definitions(trestle PRIVATE TRESTLE_VERSION="${PROJECT_VERSION}")
set_target_properties(trestle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS trestle RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
