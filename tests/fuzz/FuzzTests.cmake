# Registers bounded libFuzzer runs as ctest tests (fuzz.ply, fuzz.ascii, fuzz.las, fuzz.laz) in the main
# build, using fuzzers built beforehand by a clang build (packaging/run-tests.sh passes
# -DTRESTLE_FUZZ_BIN_DIR=<build-fuzz>/tests/fuzz). A crash, sanitizer report, leak or timeout
# makes the test fail; the input that caused it is written beside the build as crash-*/timeout-*.
set(TRESTLE_FUZZ_BIN_DIR "" CACHE PATH "Folder holding fuzz-<format> binaries to run as tests")
set(TRESTLE_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzzer runs under ctest")
if(TRESTLE_FUZZ_BIN_DIR)
  foreach(format IN ITEMS Ply Ascii Las Laz)
    string(TOLOWER ${format} lower)
    if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/corpus/${lower})
      set(work ${CMAKE_CURRENT_BINARY_DIR}/fuzz/${lower})
      file(MAKE_DIRECTORY ${work}/corpus)
      add_test(NAME fuzz.${lower}
        COMMAND ${TRESTLE_FUZZ_BIN_DIR}/fuzz-${lower} -max_total_time=${TRESTLE_FUZZ_SECONDS}
          -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=${work}/
          ${work}/corpus ${CMAKE_CURRENT_LIST_DIR}/corpus/${lower}
        WORKING_DIRECTORY ${work})
      set_tests_properties(fuzz.${lower} PROPERTIES LABELS fuzz
        TIMEOUT 300 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1")
    endif()
  endforeach()
endif()
