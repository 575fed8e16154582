# One library: the exchange type, readers and writers, validation, statistics and the numeric kernel.
# Sources are globbed so that each concept can live in its own file without touching this list.
file(GLOB_RECURSE MESH567_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mesh567_core STATIC ${MESH567_CORE_SOURCES})
target_include_directories(mesh567_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}> $<INSTALL_INTERFACE:include/mesh567>)
target_compile_options(mesh567_core PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)

# The low-valence patterns (ALGORITHM.md §1.1) are compiled in as a string, so the library needs no data
# file at run time.
set(patterns_json ${CMAKE_CURRENT_SOURCE_DIR}/patterns/low_valence_patterns.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${patterns_json})
file(READ ${patterns_json} MESH567_LOW_VALENCE_PATTERNS_JSON)
configure_file(patterns/low_valence_patterns_json.hpp.in ${PROJECT_BINARY_DIR}/core/patterns/low_valence_patterns_json.hpp
               @ONLY)
