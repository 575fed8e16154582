# The installable package: `find_package(mesh567 CONFIG)` gives mesh567::mesh567, the public header
# mesh567/mesh567.hpp over the core and optimized libraries (OpenMesh, a dependency of reference/ only, is
# not needed). Headers install under <prefix>/include/mesh567, keeping the source tree's paths.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

add_library(mesh567_library INTERFACE)
set_target_properties(mesh567_library PROPERTIES EXPORT_NAME mesh567)
target_link_libraries(mesh567_library INTERFACE mesh567_optimized mesh567_core)
add_library(mesh567::mesh567 ALIAS mesh567_library)

set(MESH567_INSTALL_INCLUDE ${CMAKE_INSTALL_INCLUDEDIR}/mesh567)
set(MESH567_INSTALL_CMAKE ${CMAKE_INSTALL_LIBDIR}/cmake/mesh567)
install(TARGETS mesh567_library mesh567_core mesh567_optimized EXPORT mesh567Targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS mesh567 RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES mesh567.hpp DESTINATION ${MESH567_INSTALL_INCLUDE}/mesh567)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core DESTINATION ${MESH567_INSTALL_INCLUDE} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/optimized/remesh.hpp DESTINATION ${MESH567_INSTALL_INCLUDE}/optimized)
install(EXPORT mesh567Targets NAMESPACE mesh567:: DESTINATION ${MESH567_INSTALL_CMAKE})

configure_package_config_file(mesh567Config.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mesh567Config.cmake
                              INSTALL_DESTINATION ${MESH567_INSTALL_CMAKE})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mesh567ConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mesh567Config.cmake ${CMAKE_CURRENT_BINARY_DIR}/mesh567ConfigVersion.cmake
        DESTINATION ${MESH567_INSTALL_CMAKE})
