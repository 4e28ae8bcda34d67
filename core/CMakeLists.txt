# trestle::core — everything that is not drawing or input. No Qt, no VTK rendering headers.
# One static library per folder (trestle::core_<folder>); trestle::core links them all.
set(TRESTLE_CORE_DIRS util cloud io mesh geometry partition model eval labels project sim batch)
foreach(dir IN LISTS TRESTLE_CORE_DIRS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

get_property(_modules GLOBAL PROPERTY TRESTLE_CORE_MODULES)
add_library(trestle_core INTERFACE)
add_library(trestle::core ALIAS trestle_core)
target_link_libraries(trestle_core INTERFACE ${_modules})
