# A project outside armkin that uses the installed library through find_package.
cmake_minimum_required(VERSION 3.20)
project(armkin_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(armkin REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE armkin::mujoco armkin::core)
# The core alone, with no MuJoCo on its compile or link line.
add_executable(consumer_core main_core.cpp)
target_link_libraries(consumer_core PRIVATE armkin::core)
