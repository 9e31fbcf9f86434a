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

set(PORESPH_BACKEND "OpenMP" CACHE STRING "Kokkos execution space poresph runs on: Serial, OpenMP, Cuda or Default")
set_property(CACHE PORESPH_BACKEND PROPERTY STRINGS Serial OpenMP Cuda Default)
option(PORESPH_PROVIDE_KOKKOS "Build Kokkos 3.4.01 (Serial+OpenMP) from Debian's trilinos source when no Kokkos is found" ON)
option(PORESPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PORESPH_BUILD_PERF "Build the Google Benchmark harness" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PoresphKokkos)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(TIFF REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

include(GNUInstallDirs)
add_subdirectory(src)

# The installed package: find_package(poresph) gives poresph::poresph (the
# library, its headers under include/poresph/, Kokkos and the rest found).
include(CMakePackageConfigHelpers)
install(EXPORT poresphTargets NAMESPACE poresph:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/poresph)
configure_package_config_file(cmake/poresphConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/poresphConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/poresph)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/poresphConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/poresphConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/poresphConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/poresph)
if(PORESPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PORESPH_BUILD_PERF)
  add_subdirectory(perf)
endif()
