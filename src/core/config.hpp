#pragma once
// The execution and memory space this build of poresph runs on, chosen at
// configure time (PORESPH_BACKEND); every kernel is a template on the space, so
// the same source serves Serial, OpenMP and CUDA.
#include "core/compat.hpp"

namespace poresph {

#if defined(PORESPH_BACKEND_SERIAL)
using ExecutionSpace = Kokkos::Serial;
#elif defined(PORESPH_BACKEND_OPENMP)
using ExecutionSpace = Kokkos::OpenMP;
#elif defined(PORESPH_BACKEND_CUDA)
using ExecutionSpace = Kokkos::Cuda;
#else
using ExecutionSpace = Kokkos::DefaultExecutionSpace;
#endif
using MemorySpace = ExecutionSpace::memory_space;

// poresph's version, "major.minor.patch".
inline std::string version() {
  return std::to_string(PORESPH_VERSION_MAJOR) + "." + std::to_string(PORESPH_VERSION_MINOR) + "." +
         std::to_string(PORESPH_VERSION_PATCH);
}

// One line naming the backend, its concurrency and the Kokkos version.
inline std::string backend_description() {
  return std::string(ExecutionSpace::name()) + " (concurrency " + std::to_string(ExecutionSpace().concurrency()) +
         "), Kokkos " + compat::version_string();
}

}  // namespace poresph
