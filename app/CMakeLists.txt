add_executable(mesh567 main.cpp input_options.cpp stats_command.cpp remesh_command.cpp compare_command.cpp features_command.cpp)
target_compile_options(mesh567 PRIVATE ${MESH567_WARNINGS})
target_link_libraries(mesh567 PRIVATE mesh567_core mesh567_reference mesh567_optimized CLI11::CLI11)
