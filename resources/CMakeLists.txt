# Data shipped with Trestle, installed into share/trestle (found at run time by core/util/DataPaths).
install(DIRECTORY schemas DESTINATION ${CMAKE_INSTALL_DATADIR}/trestle)
foreach(dir demo models)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    install(DIRECTORY ${dir} DESTINATION ${CMAKE_INSTALL_DATADIR}/trestle PATTERN "README.md" EXCLUDE)
  endif()
endforeach()
