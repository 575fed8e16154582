# The optimized pipeline: flat-array half-edge mesh and the same phases as reference/, without OpenMesh.
# Sources are globbed so that each phase lives in its own file without touching this list.
file(GLOB MESH567_OPTIMIZED_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mesh567_optimized STATIC ${MESH567_OPTIMIZED_SOURCES})
target_include_directories(mesh567_optimized PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/mesh567>)
target_compile_options(mesh567_optimized PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_optimized PUBLIC mesh567_core Threads::Threads)
