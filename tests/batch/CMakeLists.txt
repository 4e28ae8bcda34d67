# trestle-cli batch end to end: the local engine with bad inputs and resumption (seconds), and a
# real one-node Slurm cluster started and stopped by the script (needs root and Debian's
# slurm-wlm + munge, else skipped; a few minutes, labelled slow).
add_test(NAME batch.local
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/local-test.sh $<TARGET_FILE:trestle-cli>)
set_tests_properties(batch.local PROPERTIES LABELS cli TIMEOUT 180)
add_test(NAME batch.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm-test.sh $<TARGET_FILE:trestle-cli>)
set_tests_properties(batch.slurm PROPERTIES LABELS "slurm;slow" TIMEOUT 600 SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE)

# The batch's projects open with the window's project loader (no display needed).
if(TRESTLE_BUILD_GUI)
  add_executable(batch_project_test BatchProjectTest.cpp)
  target_link_libraries(batch_project_test PRIVATE trestle::gui trestle::core GTest::gtest
    trestle::compile_options)
  target_compile_definitions(batch_project_test PRIVATE TRESTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(batch_project_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui TIMEOUT 120)
endif()
