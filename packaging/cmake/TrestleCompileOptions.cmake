# Warning and sanitizer flags applied to Trestle's own targets (never to third-party code).
add_library(trestle_compile_options INTERFACE)
add_library(trestle::compile_options ALIAS trestle_compile_options)

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(trestle_compile_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wno-unused-parameter)
  if(TRESTLE_STRICT)
    # GCC 12's -Wmaybe-uninitialized fires inside third-party templates (OpenMesh properties)
    # instantiated in our files; keep it a warning.
    target_compile_options(trestle_compile_options INTERFACE -Werror -Wno-error=maybe-uninitialized)
  endif()
  if(TRESTLE_SANITIZE)
    string(REPLACE ";" "," _san "${TRESTLE_SANITIZE}")
    target_compile_options(trestle_compile_options INTERFACE -fsanitize=${_san} -fno-omit-frame-pointer)
    target_link_options(trestle_compile_options INTERFACE -fsanitize=${_san})
  endif()
endif()

# trestle_core_module(NAME SOURCES ... [DEPENDS mod ...] [LIBS target ...])
# Each folder of core/ is one static library, trestle_core_<name>; trestle::core links them all.
function(trestle_core_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LIBS;PUBLIC_LIBS" ${ARGN})
  set(tgt trestle_core_${name})
  add_library(${tgt} STATIC ${ARG_SOURCES})
  add_library(trestle::core_${name} ALIAS ${tgt})
  target_include_directories(${tgt} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(${tgt} PRIVATE trestle::compile_options ${ARG_LIBS}
    PUBLIC Threads::Threads ${ARG_PUBLIC_LIBS})
  foreach(dep IN LISTS ARG_DEPENDS)
    target_link_libraries(${tgt} PUBLIC trestle_core_${dep})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY TRESTLE_CORE_MODULES ${tgt})
endfunction()
