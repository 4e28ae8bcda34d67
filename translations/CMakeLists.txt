# Qt translations. translations/trestle_<lang>.ts are committed; the build turns them into .qm
# with lrelease and installs them into share/trestle/translations. `cmake --build . --target
# lupdate` refreshes the .ts files from the sources (opt-in: it rewrites files in the source tree).
if(NOT TRESTLE_BUILD_GUI)
  return()
endif()
set(TRESTLE_TRANSLATIONS_BINARY_DIR ${PROJECT_BINARY_DIR}/translations)
file(GLOB _ts_files ${CMAKE_CURRENT_SOURCE_DIR}/trestle_*.ts)
if(_ts_files)
  set_source_files_properties(${_ts_files} PROPERTIES OUTPUT_LOCATION ${TRESTLE_TRANSLATIONS_BINARY_DIR})
  qt5_add_translation(_qm_files ${_ts_files})
  add_custom_target(translations ALL DEPENDS ${_qm_files})
  install(FILES ${_qm_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/trestle/translations)
endif()

# trestle::translations: picks the language (--lang, Preferences, system locale) and installs
# the translators. Qt Core only.
add_library(trestle_translations STATIC TranslationCatalog.cpp TranslationCatalog.h
  ClassNameTranslation.cpp ClassNameTranslation.h)
add_library(trestle::translations ALIAS trestle_translations)
target_include_directories(trestle_translations PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(trestle_translations PUBLIC Qt5::Core
  PRIVATE trestle::core_util trestle::compile_options)
target_compile_definitions(trestle_translations PRIVATE
  TRESTLE_BUILD_TRANSLATIONS="${TRESTLE_TRANSLATIONS_BINARY_DIR}")
if(TARGET translations)
  add_dependencies(trestle_translations translations)
endif()

get_target_property(_lupdate Qt5::lupdate IMPORTED_LOCATION)
add_custom_target(lupdate
  COMMAND ${_lupdate} -no-obsolete -locations relative -I ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/widgets
    ${CMAKE_CURRENT_SOURCE_DIR} -ts ${CMAKE_CURRENT_SOURCE_DIR}/trestle_ko.ts
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Updating translations/trestle_ko.ts from the sources"
  VERBATIM)
