string(TOUPPER "${PORESPH_BACKEND}" _backend)

add_library(poresph_lib
  analysis/permeability.cpp
  analysis/references.cpp
  analysis/steady_state.cpp
  geometry/grains.cpp
  geometry/image.cpp
  geometry/pore_grid.cpp
  io/checkpoint.cpp
  io/hdf5_image.cpp
  io/output.cpp
  scene/scene_file.cpp
  solver/solver.cpp
)
add_library(poresph::poresph ALIAS poresph_lib)
set_target_properties(poresph_lib PROPERTIES OUTPUT_NAME poresph)
set_target_properties(poresph_lib PROPERTIES EXPORT_NAME poresph)
# Installed, a user includes <poresph/core/config.hpp>; the headers' own
# includes ("core/...") resolve through include/poresph.
target_include_directories(poresph_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/poresph>)
# The version as numbers: a quoted string define does not survive nvcc_wrapper.
target_compile_definitions(poresph_lib PUBLIC PORESPH_BACKEND_${_backend} PORESPH_VERSION_MAJOR=${PROJECT_VERSION_MAJOR}
                                              PORESPH_VERSION_MINOR=${PROJECT_VERSION_MINOR}
                                              PORESPH_VERSION_PATCH=${PROJECT_VERSION_PATCH})
target_link_libraries(poresph_lib PUBLIC Kokkos::kokkos Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE tomlplusplus::tomlplusplus HDF5::HDF5 TIFF::TIFF)
target_compile_options(poresph_lib PRIVATE -Wall -Wextra)

add_executable(poresph app/main.cpp app/report.cpp app/run.cpp app/workflows.cpp)
target_link_libraries(poresph PRIVATE poresph::poresph CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(poresph PRIVATE -Wall -Wextra)

# Host-only sources (no Kokkos): with Kokkos' nvcc_wrapper they are compiled
# by the host compiler alone, which toml++ needs.
if(_backend STREQUAL "CUDA")
  set_source_files_properties(scene/scene_file.cpp io/output.cpp io/hdf5_image.cpp analysis/permeability.cpp analysis/references.cpp analysis/steady_state.cpp
                              geometry/grains.cpp geometry/image.cpp geometry/pore_grid.cpp app/workflows.cpp
                              PROPERTIES COMPILE_OPTIONS --host-only)
endif()

install(TARGETS poresph_lib EXPORT poresphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS poresph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY analysis core geometry io neighbors physics scene solver
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/poresph FILES_MATCHING PATTERN "*.hpp")
