add_subdirectory(cli)
if(TRESTLE_BUILD_GUI)
  add_subdirectory(gui)
endif()
