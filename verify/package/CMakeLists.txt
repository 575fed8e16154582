# The installed package works from a separate project (find_package + mesh567::mesh567).
set(consumer_link_flags "")
if(MESH567_SANITIZE)
  set(consumer_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME package_install_and_consume
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer_work -DCXX=${CMAKE_CXX_COMPILER}
                 -DLINK_FLAGS=${consumer_link_flags} -DCLI=$<TARGET_FILE:mesh567>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(package_install_and_consume PROPERTIES TIMEOUT 300)
