# Runs trestle-cli with the arguments of one test and checks its exit code and output; called by
# the ctest tests that trestle_cli_test() declares (see CMakeLists.txt beside this file).
#   cmake -DCLI=<trestle-cli> -DSPEC=<test>.cmake -P RunCli.cmake
include("${SPEC}")
if(DEFINED WORKDIR)
  file(MAKE_DIRECTORY "${WORKDIR}")
endif()
execute_process(COMMAND "${CLI}" ${ARGS}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
  WORKING_DIRECTORY "${WORKDIR}")
set(all "${out}${err}")
string(REPLACE ";" "," shown "${ARGS}")
if(NOT rc STREQUAL EXIT)
  message(FATAL_ERROR "trestle-cli ${shown}: exit code ${rc}, expected ${EXIT}\n${all}")
endif()
foreach(re IN LISTS EXPECT)
  if(NOT all MATCHES "${re}")
    message(FATAL_ERROR "trestle-cli ${shown}: the output does not match '${re}':\n${all}")
  endif()
endforeach()
foreach(re IN LISTS REJECT)
  if(all MATCHES "${re}")
    message(FATAL_ERROR "trestle-cli ${shown}: the output matches '${re}', which it must not:\n${all}")
  endif()
endforeach()
message(STATUS "trestle-cli ${shown}: exit ${rc} as expected\n${all}")
