# A user's project: finds the installed package and links opencv_epf.
cmake_minimum_required(VERSION 3.16)
project(consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(RoboVision REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE opencv_epf)
