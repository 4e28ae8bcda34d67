# Install layout, man pages and the Debian package (CPack DEB from the install tree).

install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/org.trestle.Trestle.desktop
  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/org.trestle.Trestle.metainfo.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# The .trestle project type (shared-mime-info); the desktop entry lists it.
install(FILES ${PROJECT_SOURCE_DIR}/resources/desktop/org.trestle.Trestle.mime.xml
  DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME org.trestle.Trestle.xml)
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/trestle.svg
  DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
foreach(size 16 32 48 64 128 256)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/trestle-${size}.png
    DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps RENAME trestle.png)
endforeach()

# Debian policy: every package carries its licence as /usr/share/doc/<package>/copyright.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/trestle
  RENAME copyright)

# Man pages from the binaries' own --help.
set(_man_dir ${PROJECT_BINARY_DIR}/man)
add_custom_command(OUTPUT ${_man_dir}/trestle-cli.1.gz
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_man_dir}
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:trestle-cli> -DNAME=trestle-cli
    "-DSECTION_TITLE=Trestle manual" "-DDESCRIPTION=headless jobs on bridge point clouds"
    -DSUBCOMMANDS=ON -DOUT=${_man_dir}/trestle-cli.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateManPage.cmake
  DEPENDS trestle-cli ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateManPage.cmake
  COMMENT "Man page trestle-cli.1")
set(_man_pages ${_man_dir}/trestle-cli.1.gz)
if(TRESTLE_BUILD_GUI)
  add_custom_command(OUTPUT ${_man_dir}/trestle.1.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_man_dir}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:trestle> -DNAME=trestle
      "-DSECTION_TITLE=Trestle manual" "-DDESCRIPTION=annotate and review bridge point clouds"
      -DOUT=${_man_dir}/trestle.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateManPage.cmake
    DEPENDS trestle ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GenerateManPage.cmake
    COMMENT "Man page trestle.1")
  list(APPEND _man_pages ${_man_dir}/trestle.1.gz)
endif()
add_custom_target(man ALL DEPENDS ${_man_pages})
install(FILES ${_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# ---- CPack DEB -----------------------------------------------------------------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME trestle)
set(CPACK_PACKAGE_VENDOR "Trestle developers")
set(CPACK_PACKAGE_CONTACT "Trestle developers <trestle@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Annotate and review bridge point clouds with superpoints")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://localhost/trestle")
# Library dependencies come from dpkg-shlibdeps over the installed binaries; OpenBLAS is loaded
# through libblas.so.3's alternatives at run time, so it is named explicitly.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libopenblas0-pthread")
# Korean glyphs for the Korean interface; Qt's own Korean strings (standard buttons, file dialogs).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fonts-noto-cjk, qttranslations5-l10n")
set(CPACK_STRIP_FILES ON)
include(CPack)
