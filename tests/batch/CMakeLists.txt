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
