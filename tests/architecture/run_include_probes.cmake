# Guards issue 19 item 7: the build itself keeps a library from including the headers of a library
# it does not link (manual/architecture.md, "How the build enforces it"). Builds the probe targets
# of tests/CMakeLists.txt one after the other in the build tree BIN:
#   include_probe_allowed        (ch.5 includes a ch.3 header)     must compile;
#   include_probe_later_chapter  (ch.5 includes a ch.7 header)     must fail, naming that header;
#   include_probe_deck           (ch.7 includes deck/deck.hpp)      must fail, naming that header.
#   cmake -DBIN=<build dir> -P run_include_probes.cmake
function(build_probe target result output)
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BIN} --target ${target}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(${result} ${rc} PARENT_SCOPE)
  set(${output} "${out}${err}" PARENT_SCOPE)
endfunction()

build_probe(include_probe_allowed rc out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "include_probe_allowed (ch.5 including ch.3) does not compile:\n${out}")
endif()
foreach(probe "include_probe_later_chapter;ch07_motions/ch07_motions.hpp"
              "include_probe_deck;deck/deck.hpp")
  list(GET probe 0 target)
  list(GET probe 1 header)
  build_probe(${target} rc out)
  if(rc EQUAL 0)
    message(FATAL_ERROR "${target} compiled: ${header} is reachable where the link graph forbids it")
  endif()
  string(FIND "${out}" "${header}" at)
  if(at EQUAL -1 OR NOT out MATCHES "No such file|not found")
    message(FATAL_ERROR "${target} failed, but not for want of ${header}:\n${out}")
  endif()
endforeach()
