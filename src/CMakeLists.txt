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
if(SEASTRIP_SANITIZE)
  target_link_libraries(seastrip_core PUBLIC seastrip_warnings)
endif()

add_executable(seastrip main.cpp)
target_link_libraries(seastrip PRIVATE seastrip_core seastrip_warnings)
