cmake_minimum_required(VERSION 3.20)
project(seastrip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# A user's build (README command 1) is the program alone; the test suite, its tools (numcompare, the
# bless-<deck> targets) and the benchmarks are built with -DSEASTRIP_BUILD_TESTS=ON, which
# scripts/test-all.sh (README command 2, .ci/run) sets (issue 18 item 14).
option(SEASTRIP_BUILD_TESTS "Build the test suite, its tools and the benchmarks" OFF)
option(SEASTRIP_WERROR "Treat warnings as errors" OFF)
option(SEASTRIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SEASTRIP_TSAN "Build with ThreadSanitizer (scripts/test-tsan.sh; not with SEASTRIP_SANITIZE)" OFF)
option(SEASTRIP_FUZZ "Build the libFuzzer target (clang only) and run it as a test" OFF)
set(SEASTRIP_FUZZ_SECONDS 60 CACHE STRING "How long the fuzz test runs [s]")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)

# One place for warning flags (fmt's FMT_PEDANTIC pattern).
add_library(seastrip_warnings INTERFACE)
target_compile_options(seastrip_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${SEASTRIP_WERROR}>:-Werror>)
if(SEASTRIP_SANITIZE)
  target_compile_options(seastrip_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(seastrip_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(SEASTRIP_TSAN)
  if(SEASTRIP_SANITIZE)
    message(FATAL_ERROR "SEASTRIP_TSAN and SEASTRIP_SANITIZE cannot be combined (ThreadSanitizer excludes AddressSanitizer)")
  endif()
  target_compile_options(seastrip_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(seastrip_warnings INTERFACE -fsanitize=thread)
endif()
if(SEASTRIP_FUZZ)
  # coverage instrumentation for libFuzzer in every target (the fuzz target adds the runtime)
  target_compile_options(seastrip_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(src)
if(SEASTRIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
