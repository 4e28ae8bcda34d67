# Writes a man page for PROGRAM from its own --help (and each subcommand's --help when
# SUBCOMMANDS is set), so the man pages never drift from the binaries.
# Usage: cmake -DPROGRAM=path -DNAME=trestle-cli -DSECTION_TITLE=... -DDESCRIPTION=... -DOUT=file
#        [-DSUBCOMMANDS=ON] -P GenerateManPage.cmake
set(ENV{QT_QPA_PLATFORM} offscreen)
execute_process(COMMAND ${PROGRAM} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc ERROR_QUIET TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --help failed (${rc})")
endif()
execute_process(COMMAND ${PROGRAM} --version OUTPUT_VARIABLE version ERROR_QUIET TIMEOUT 60)
string(STRIP "${version}" version)

function(roff_escape in out)
  string(REPLACE "\\" "\\\\" s "${in}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" s "${s}")
  set(${out} "${s}" PARENT_SCOPE)
endfunction()

string(REPLACE "${PROGRAM}" "${NAME}" help "${help}")
roff_escape("${help}" help_roff)
string(TIMESTAMP today "%Y-%m-%d" UTC)
set(page ".TH ${NAME} 1 \"${today}\" \"${version}\" \"${SECTION_TITLE}\"\n")
string(APPEND page ".SH NAME\n${NAME} \\- ${DESCRIPTION}\n")
string(APPEND page ".SH SYNOPSIS\n.nf\n${help_roff}\n.fi\n")

if(SUBCOMMANDS)
  string(REGEX MATCH "Subcommands:\n(.*)" subs "${help}")
  string(REGEX MATCHALL "\n  ([a-z][a-z0-9-]*)" names "${CMAKE_MATCH_1}")
  string(APPEND page ".SH COMMANDS\n")
  foreach(n IN LISTS names)
    string(STRIP "${n}" n)
    execute_process(COMMAND ${PROGRAM} ${n} --help OUTPUT_VARIABLE sub ERROR_QUIET TIMEOUT 60)
    roff_escape("${sub}" sub_roff)
    string(APPEND page ".SS ${n}\n.nf\n${sub_roff}\n.fi\n")
  endforeach()
endif()
string(APPEND page ".SH FILES\n.TP\n/usr/share/trestle\nclass schemas, the shipped model, the demo bridge, translations\n")
string(APPEND page ".SH SEE ALSO\ntrestle(1), trestle-cli(1)\n")
file(WRITE ${OUT} "${page}")
