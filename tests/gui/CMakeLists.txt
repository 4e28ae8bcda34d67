# GUI tests: the real MainWindow on an X display (the test command runs ctest under xvfb-run).
# Tests are listed at test time (PRE_TEST), which needs no display; without one they skip.
add_executable(gui_tests
  AnnotationSessionTest.cpp
  AnnotatorWindowTest.cpp
  DesktopHabitsTest.cpp
  EndToEndTest.cpp
  GuiTestMain.cpp
  ImageCompare.cpp
  MainWindowTest.cpp
  ModelJobsTest.cpp)
target_link_libraries(gui_tests PRIVATE trestle::gui trestle::core Qt5::Test GTest::gtest
  SQLite::SQLite3 trestle::compile_options)
target_include_directories(gui_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gui)
target_compile_definitions(gui_tests PRIVATE
  TRESTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRESTLE_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(gui_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS gui TIMEOUT 300)
# The end-to-end test starts the trestle binary as a child process.
add_dependencies(gui_tests trestle)

# Widget tools on a real CloudView (no main window): the brush, view modes and actions.
add_executable(widget_gui_tests
  GuiTestMain.cpp
  ImageCompare.cpp
  BrushToolTest.cpp
  CloudViewTest.cpp)
target_link_libraries(widget_gui_tests PRIVATE trestle::widgets trestle::core Qt5::Test GTest::gtest
  trestle::compile_options)
target_include_directories(widget_gui_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gui)
target_compile_definitions(widget_gui_tests PRIVATE
  TRESTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRESTLE_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(widget_gui_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
  TEST_PREFIX "widget_gui." PROPERTIES LABELS gui TIMEOUT 300)

# Widget logic without a window: colours, budget samples.
trestle_add_gtest(widgets_tests
  SOURCES PointColorizerTest.cpp BudgetSampleTest.cpp ColorModesTest.cpp
  LIBS trestle::widgets
  LABELS widgets)

# The binary itself, as docs and scripts use it.
set(_shots ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
file(MAKE_DIRECTORY ${_shots})
# What the binary drew is compared with its baseline (tests/data/gui/screenshot/), as the GUI
# tests compare theirs.
add_executable(compare-screenshot CompareScreenshot.cpp ImageCompare.cpp)
target_link_libraries(compare-screenshot PRIVATE Qt5::Gui GTest::gtest trestle::compile_options)
target_include_directories(compare-screenshot PRIVATE ${PROJECT_SOURCE_DIR}/tests/gui)
target_compile_definitions(compare-screenshot PRIVATE
  TRESTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TRESTLE_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME gui.screenshot
  COMMAND sh -c "rm -f '${_shots}/small-bridge.png' && \"$0\" --screenshot '${_shots}/small-bridge.png' --size 480x300 '${PROJECT_SOURCE_DIR}/tests/data/gui/small-bridge.ply' && \"$1\" '${_shots}/small-bridge.png' screenshot/small-bridge-480x300"
    $<TARGET_FILE:trestle> $<TARGET_FILE:compare-screenshot>)
add_test(NAME gui.screenshot_missing_file_fails
  COMMAND trestle --screenshot ${_shots}/never.png ${_shots}/no-such-cloud.ply)
set_tests_properties(gui.screenshot_missing_file_fails PROPERTIES WILL_FAIL TRUE)
add_test(NAME gui.screenshot_missing_file_message
  COMMAND trestle --screenshot ${_shots}/never.png ${_shots}/no-such-cloud.ply)
set_tests_properties(gui.screenshot_missing_file_message PROPERTIES
  PASS_REGULAR_EXPRESSION "no-such-cloud\\.ply")
add_test(NAME gui.help COMMAND trestle --help)
set_tests_properties(gui.help PROPERTIES PASS_REGULAR_EXPRESSION "--screenshot <OUT>")
set_tests_properties(gui.screenshot gui.screenshot_missing_file_fails
  gui.screenshot_missing_file_message gui.help PROPERTIES LABELS gui TIMEOUT 120)
# trestle exits with 3 when there is no display: skipped, not failed, outside xvfb-run.
set_tests_properties(gui.screenshot gui.screenshot_missing_file_message PROPERTIES
  SKIP_RETURN_CODE 3)

# The window's logic without a window: review statistics and the uncertainty queue.
trestle_add_gtest(gui_logic_tests
  SOURCES ReviewStatisticsTest.cpp
  LIBS trestle::gui
  LABELS widgets)
