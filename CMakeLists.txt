cmake_minimum_required(VERSION 3.22)
project(poresph VERSION 0.1.0 DESCRIPTION "SPH permeability of porous media on Kokkos" LANGUAGES C CXX)

# C++17 is the floor (Kokkos 3.4 and 4.x). Kokkos 5 raises it to C++20 through
# its target's compile features; -DCMAKE_CXX_STANDARD=20 checks that here.
if(NOT DEFINED CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(POREPH_BACKEND "OpenMP" CACHE STRING "Kokkos execution space poresph runs on: Serial, OpenMP, Cuda or Default")
set_property(CACHE POREPH_BACKEND PROPERTY STRINGS Serial OpenMP Cuda Default)
option(POREPH_PROVIDE_KOKKOS "Build Kokkos 3.4.01 (Serial+OpenMP) from Debian's trilinos source when no Kokkos is found" ON)
option(POREPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POREPH_BUILD_PERF "Build the Google Benchmark harness" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PoresphKokkos)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(TIFF REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(src)
if(POREPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POREPH_BUILD_PERF)
  add_subdirectory(perf)
endif()
