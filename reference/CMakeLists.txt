# The reference pipeline: one phase per file, on OpenMesh.
file(GLOB MESH567_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/patterns/*.cpp)
add_library(mesh567_reference STATIC ${MESH567_REFERENCE_SOURCES})
target_include_directories(mesh567_reference PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
target_compile_options(mesh567_reference PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_reference PUBLIC mesh567_core OpenMeshCore)

# The pattern data is compiled in as a string, so the library needs no data file at run time.
set(patterns_json ${CMAKE_CURRENT_SOURCE_DIR}/patterns/low_valence_patterns.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${patterns_json})
file(READ ${patterns_json} MESH567_LOW_VALENCE_PATTERNS_JSON)
configure_file(patterns/low_valence_patterns_json.hpp.in
               ${PROJECT_BINARY_DIR}/reference/patterns/low_valence_patterns_json.hpp @ONLY)
