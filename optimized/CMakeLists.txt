# The optimized pipeline: flat-array half-edge mesh and the same phases as reference/, without OpenMesh.
# Sources are globbed so that each phase lives in its own file without touching this list.
file(GLOB MESH567_OPTIMIZED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mesh567_optimized STATIC ${MESH567_OPTIMIZED_SOURCES})
target_include_directories(mesh567_optimized PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}> $<INSTALL_INTERFACE:include/mesh567>)
target_compile_options(mesh567_optimized PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_optimized PUBLIC mesh567_core Threads::Threads)

# The same pattern file the reference embeds (reference/patterns/low_valence_patterns.json, its single
# source of truth), compiled in so that the library needs no data file at run time.
set(patterns_json ${PROJECT_SOURCE_DIR}/reference/patterns/low_valence_patterns.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${patterns_json})
file(READ ${patterns_json} MESH567_LOW_VALENCE_PATTERNS_JSON)
configure_file(patterns_json.hpp.in ${PROJECT_BINARY_DIR}/optimized/patterns_json.hpp @ONLY)
