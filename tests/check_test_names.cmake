# Every doctest case must reach CTest as a test that runs it. doctest_discover_tests turns each case
# name into a CTest name and runs it with --test-case=<name>; a ';' in the name splits it into CMake
# list elements, so the CTest test matches no case and passes without running anything (four cases
# were lost this way, found in session 4).
file(GLOB_RECURSE files ${ROOT}/tests/*.cpp)
set(bad "")
foreach(f ${files})
  file(READ ${f} text)
  string(REGEX MATCHALL "TEST_CASE\\(\"[^\"\n]*;[^\"\n]*\"" hits "${text}")
  if(hits)
    file(RELATIVE_PATH rel ${ROOT} ${f})
    list(APPEND bad "${rel}: a TEST_CASE name with ';' (it never runs under CTest: doctest_discover_tests splits it)")
  endif()
endforeach()
if(bad)
  string(REPLACE ";" "\n" msg "${bad}")
  message(FATAL_ERROR "test names:\n${msg}")
endif()
