# seastrip_core: all physics, the deck reader and the report writers (one folder per report chapter).
# seastrip: the command-line program (main.cpp only).
file(GLOB_RECURSE SEASTRIP_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/deck/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ch*/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/options_from_deck.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/pipeline.cpp)
add_library(seastrip_core STATIC ${SEASTRIP_CORE_SOURCES})
add_library(seastrip::core ALIAS seastrip_core)
target_include_directories(seastrip_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(seastrip_core PUBLIC Eigen3::Eigen fmt::fmt Threads::Threads PRIVATE seastrip_warnings)
target_compile_definitions(seastrip_core PUBLIC SEASTRIP_VERSION="${PROJECT_VERSION}")
if(SEASTRIP_SANITIZE OR SEASTRIP_TSAN)
  target_link_libraries(seastrip_core PUBLIC seastrip_warnings)
endif()

# CLI11 (header-only; Debian libcli11-dev) parses the command lines of main.cpp and cli/ (issue 18 item 6).
find_package(CLI11 CONFIG QUIET)
if(NOT TARGET CLI11::CLI11)
  find_path(SEASTRIP_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
  add_library(CLI11::CLI11 INTERFACE IMPORTED)
  target_include_directories(CLI11::CLI11 INTERFACE ${SEASTRIP_CLI11_INCLUDE_DIR})
endif()
target_link_libraries(seastrip_core PRIVATE CLI11::CLI11)

add_executable(seastrip main.cpp)
target_link_libraries(seastrip PRIVATE seastrip_core seastrip_warnings CLI11::CLI11)
