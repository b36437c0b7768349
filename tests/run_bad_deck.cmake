# Run seastrip --check on a bad deck; its stderr must equal <name>.err byte for byte and the exit
# code must be 4 (or the code on the first line of <name>.err as "# exit N", which is then skipped).
get_filename_component(name ${DECK} NAME_WE)
execute_process(COMMAND ${SEASTRIP} --check ${DECK} WORKING_DIRECTORY ${DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${DIR}/${name}.err expected)
set(code 4)
if(expected MATCHES "^# exit ([0-9]+)\n")
  set(code ${CMAKE_MATCH_1})
  string(REGEX REPLACE "^# exit [0-9]+\n" "" expected "${expected}")
endif()
if(NOT rc EQUAL code)
  message(FATAL_ERROR "expected exit code ${code}, got ${rc}\n${err}")
endif()
if(NOT err STREQUAL expected)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${name}.err.actual "${err}")
  message(FATAL_ERROR "diagnostics differ from ${name}.err.\n--- expected:\n${expected}\n--- got:\n${err}")
endif()
