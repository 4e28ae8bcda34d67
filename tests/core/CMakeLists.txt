# One test executable per core module: tests/core/<module>/.
foreach(dir util cloud io mesh geometry partition model eval labels project sim batch)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
