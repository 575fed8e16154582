# The reference pipeline: one phase per file, on OpenMesh.
file(GLOB MESH567_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mesh567_reference STATIC ${MESH567_REFERENCE_SOURCES})
target_include_directories(mesh567_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(mesh567_reference PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_reference PUBLIC mesh567_core OpenMeshCore)
