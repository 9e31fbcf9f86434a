# A project that uses an installed poresph: find_package, link, run.
cmake_minimum_required(VERSION 3.22)
project(poresph_downstream LANGUAGES C CXX)
find_package(poresph REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE poresph::poresph)
