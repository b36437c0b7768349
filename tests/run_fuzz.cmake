# Run a fuzzer (FUZZER) for SECONDS seconds on a corpus seeded from the repository's seed corpus:
# every deck of decks/, every bad deck of tests/bad_decks/ (with the files they include) and the
# small decks and past findings of tests/fuzz/corpus/ (see tests/fuzz/README.md).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/seeds)
file(GLOB_RECURSE seeds ${SRC}/decks/*.dat ${SRC}/tests/bad_decks/*.dat ${SRC}/tests/bad_decks/*.inc
                        ${SRC}/tests/fuzz/corpus/*)
foreach(s ${seeds})
  get_filename_component(n ${s} NAME)
  file(COPY_FILE ${s} ${WORK}/seeds/${n})
endforeach()
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -max_len=20000 -timeout=10 -rss_limit_mb=2048
                        -artifact_prefix=${WORK}/ ${WORK}/corpus ${WORK}/seeds
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "Done [0-9]+ runs" done "${err}")
message(STATUS "fuzz: ${done}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the fuzzer found a problem (exit ${rc}); the reproducer is in ${WORK}:\n${err}")
endif()
