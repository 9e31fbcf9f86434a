#pragma once
// Every difference between the Kokkos versions poresph supports (3.4.01 up to
// 5.x) lives here, selected by KOKKOS_VERSION, so the rest of the code is
// written once against these names.
#include <Kokkos_Core.hpp>
#include <string>

namespace poresph {
namespace compat {

// Math functions moved from Kokkos::Experimental to Kokkos in 3.7 (the
// Experimental names were removed in 4.x).
#if KOKKOS_VERSION >= 30700
using Kokkos::cbrt;
using Kokkos::exp;
using Kokkos::fabs;
using Kokkos::floor;
using Kokkos::isfinite;
using Kokkos::pow;
using Kokkos::sqrt;
#else
using Kokkos::Experimental::cbrt;
using Kokkos::Experimental::exp;
using Kokkos::Experimental::fabs;
using Kokkos::Experimental::floor;
using Kokkos::Experimental::isfinite;
using Kokkos::Experimental::pow;
using Kokkos::Experimental::sqrt;
#endif

// Kokkos::min/max (and numbers::pi_v) exist only from 3.7 on; these small
// device-safe versions serve every version.
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T min(T a, T b) {
  return b < a ? b : a;
}
template <class T>
KOKKOS_INLINE_FUNCTION constexpr T max(T a, T b) {
  return a < b ? b : a;
}
constexpr double pi = 3.14159265358979323846;

// A policy whose kernels are launched with the functor as a kernel argument.
// The CUDA backend otherwise copies a functor of 512 bytes or more (the pair
// kernels' are about 600) into constant memory, after waiting for the last
// kernel launched that way: a transfer and a host-device synchronisation per
// launch (Kokkos_Cuda_KernelLaunch.hpp). As an argument (up to 4 KB) a launch
// needs neither. Other backends ignore the hint; the API is the same in 3.4
// to 5.x, but it is Experimental, so it is named here once.
template <class Policy>
auto light_weight(const Policy& policy) {
  return Kokkos::Experimental::require(policy, Kokkos::Experimental::WorkItemProperty::HintLightWeight);
}

}  // namespace compat

// Reducers before 4.0 also join through volatile references (the CUDA
// backend's shared-memory tree); 4.x dropped them.
#if KOKKOS_VERSION < 40000
#define PORESPH_KOKKOS_VOLATILE_JOIN 1
#else
#define PORESPH_KOKKOS_VOLATILE_JOIN 0
#endif

// Not a Kokkos difference but a compiler one: GCC does not inline the large
// pair lambdas into the neighbour loops by itself, which keeps the
// accumulators in memory and costs about half the pair throughput on CPUs.
// nvcc inlines device lambdas anyway, so the attribute is for host compilers.
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__CUDACC__)
#define PORESPH_INLINE_LAMBDA __attribute__((always_inline))
#else
#define PORESPH_INLINE_LAMBDA
#endif

namespace compat {

// Initialisation with pass-through of Kokkos' own command-line arguments
// (InitializationSettings appeared in 3.7; argc/argv works everywhere).
inline void initialize(int& argc, char* argv[]) { Kokkos::initialize(argc, argv); }

// The thread-count option this Kokkos knows: --kokkos-num-threads from 3.7
// (Kokkos PR 5111), --kokkos-threads before (dropped in 4.3).
inline const char* threads_option() { return KOKKOS_VERSION >= 30700 ? "--kokkos-num-threads" : "--kokkos-threads"; }

// KOKKOS_VERSION is major*10000 + minor*100 + patch in every supported version.
inline std::string version_string() {
  const int v = KOKKOS_VERSION;
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
}

}  // namespace compat
}  // namespace poresph
