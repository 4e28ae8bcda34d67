# libFuzzer targets, one per reader (built with -DTRESTLE_FUZZ=ON by clang, see
# packaging/run-tests.sh). The readers are compiled with TRESTLE_SANITIZE=fuzzer-no-link;address;
# undefined so coverage and sanitizers reach into core; each target links libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TRESTLE_FUZZ needs clang (libFuzzer): configure with "
    "-DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
endif()

add_custom_target(trestle-fuzz)
# fuzz-<format> from Fuzz<Format>.cpp, when that file exists (each reader's author adds theirs).
# LAZ goes through the LAS reader's entry point; its target differs by its corpus of LAZ files.
foreach(format IN ITEMS Ply Ascii Las Laz)
  set(source Fuzz${format}.cpp)
  if(format STREQUAL "Laz")
    set(source FuzzLas.cpp)
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    string(TOLOWER ${format} lower)
    add_executable(fuzz-${lower} ${source})
    target_link_libraries(fuzz-${lower} PRIVATE trestle::core_io trestle::compile_options)
    target_compile_options(fuzz-${lower} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz-${lower} PRIVATE -fsanitize=fuzzer)
    add_dependencies(trestle-fuzz fuzz-${lower})
  endif()
endforeach()
