# Benchmarks: built with the project, run by hand (bench/README.md); never pass/fail tests.
file(GLOB SEASTRIP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SEASTRIP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE seastrip::all seastrip_warnings)
endforeach()
