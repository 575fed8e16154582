# A project outside the source tree that uses an installed mesh567, as the README tells users to.
cmake_minimum_required(VERSION 3.25)
project(mesh567_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mesh567 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mesh567::mesh567)
