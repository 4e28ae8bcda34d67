# Packaging and translations: the Korean catalogue, the language choice, Preferences, and the
# install tree the .deb is made from. (packaging/test-deb-install.sh installs the real .deb into a
# clean Debian 12 root; it needs debootstrap and a network mirror, so it is not part of ctest.)
get_target_property(_lupdate Qt5::lupdate IMPORTED_LOCATION)
trestle_add_gtest(translation_tests
  SOURCES TranslationCatalogTest.cpp TranslationFileTest.cpp
  LIBS trestle::translations Qt5::Core
  LABELS packaging)
target_compile_definitions(translation_tests PRIVATE TRESTLE_LUPDATE="${_lupdate}")
if(TARGET translations)
  add_dependencies(translation_tests translations)
endif()

trestle_add_gtest(preferences_tests
  SOURCES PreferencesDialogTest.cpp
  LIBS trestle::gui trestle::translations Qt5::Test
  LABELS packaging)

# `cmake --install` into a scratch prefix: every file the package needs, valid desktop entry and
# metainfo, icon sizes, man pages, and the installed binaries finding their data.
add_test(NAME packaging.install_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check-install-tree.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR})
set_tests_properties(packaging.install_tree PROPERTIES LABELS packaging TIMEOUT 300)

# House rules: core/geometry does not include core/partition, core includes neither Qt nor VTK,
# no core function grows past 120 lines (packaging/check-house.sh).
add_test(NAME packaging.house_rules COMMAND bash ${PROJECT_SOURCE_DIR}/packaging/check-house.sh)
set_tests_properties(packaging.house_rules PROPERTIES LABELS packaging TIMEOUT 60)
