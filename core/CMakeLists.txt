# One library: the exchange type, readers and writers, validation, statistics and the numeric kernel.
# Sources are globbed so that each concept can live in its own file without touching this list.
file(GLOB_RECURSE MESH567_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mesh567_core STATIC ${MESH567_CORE_SOURCES})
target_include_directories(mesh567_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/mesh567>)
target_compile_options(mesh567_core PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_core PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
