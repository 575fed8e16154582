# verify/ mirrors the source tree: verify/core/*_test.cpp tests core/, verify/reference/ tests reference/,
# verify/optimized/ tests optimized/ (with the same file names), verify/app/ the command line.
# verify/support/ holds what the tests share (generators of closed meshes, invariants).
include(GoogleTest)

file(GLOB_RECURSE MESH567_VERIFY_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(mesh567_verify_support STATIC ${MESH567_VERIFY_SUPPORT})
target_include_directories(mesh567_verify_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(mesh567_verify_support PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567_verify_support PUBLIC mesh567_core mesh567_reference rapidcheck rapidcheck_gtest
                                                     GTest::gtest)
if(TARGET mesh567_optimized)
  target_link_libraries(mesh567_verify_support PUBLIC mesh567_optimized)
endif()

# Where the tests find real meshes and the CLI binary; set by the setup script (see README).
set(MESH567_REAL_MESH_DIR "" CACHE PATH "Folder with CGAL's data/meshes (filled by .ci/install-deps)")
set(MESH567_SHARED_MESH_DIR "" CACHE PATH "Optional ../shared/meshes, for the thesis models")

# The default run is reproducible: every property starts from the same rapidcheck seed, so CI cannot pass
# or fail by luck. The soak explores: a fresh random seed per run and ten times the cases. Either way a
# failure prints the RC_PARAMS that replay it.
if(MESH567_SOAK)
  set(MESH567_RC_PARAMS "RC_PARAMS=max_success=1000")
else()
  set(MESH567_RC_PARAMS "RC_PARAMS=seed=567")
endif()

file(GLOB_RECURSE MESH567_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS MESH567_TEST_SOURCES)
  # verify/optimized/decimate_test.cpp mirrors optimized/decimate.cpp as verify/reference/decimate_test.cpp
  # mirrors reference/decimate.cpp: the folder keeps the two executables apart.
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(folder ${source} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  if(folder STREQUAL "optimized")
    set(name optimized_${name})
  endif()
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE ${MESH567_WARNINGS})
  target_link_libraries(${name} PRIVATE mesh567_verify_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MESH567_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MESH567_REAL_MESH_DIR="${MESH567_REAL_MESH_DIR}"
    MESH567_SHARED_MESH_DIR="${MESH567_SHARED_MESH_DIR}"
    MESH567_CLI="$<TARGET_FILE:mesh567>")
  if(MESH567_SOAK)
    target_compile_definitions(${name} PRIVATE MESH567_SOAK=1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 ENVIRONMENT "${MESH567_RC_PARAMS}")
endforeach()
add_subdirectory(package)
