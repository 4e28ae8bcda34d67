# trestle::widgets — Qt5 + VTK: views, tools, panels, job runner.
set(CMAKE_AUTOMOC ON)
add_library(trestle_widgets STATIC
  BrushOverlay.cpp
  BrushTool.cpp
  BudgetSample.cpp
  ClassVisibilityActions.cpp
  CloudLoader.cpp
  CloudView.cpp
  ColorMode.cpp
  ColorModeText.cpp
  PointCloudMapper.cpp
  PointColorizer.cpp
  ViewLegend.cpp
  ClassPalette.cpp
  ClipActions.cpp)
add_library(trestle::widgets ALIAS trestle_widgets)
# PointCloudMapper issues its draw calls itself (glDrawArrays is a libGL symbol, not GLEW's).
find_package(OpenGL REQUIRED)
target_include_directories(trestle_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(trestle_widgets PUBLIC QT_NO_KEYWORDS)
target_link_libraries(trestle_widgets
  PUBLIC trestle::core trestle::translations Qt5::Widgets Qt5::Concurrent ${VTK_LIBRARIES}
  PRIVATE OpenGL::GL trestle::compile_options)
vtk_module_autoinit(TARGETS trestle_widgets MODULES ${VTK_LIBRARIES})
