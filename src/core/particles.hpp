#pragma once
// Particle storage: structure of arrays in Kokkos Views, templated on the
// spatial dimension and the memory space.
//
// Fluid and solid (grain and wall) particles share one set of arrays with a
// type tag. One neighbour structure and one traversal then serve every pair
// kind, cell ordering gives locality to fluid and solid neighbours alike, and
// a solid-free scene simply has no solid entries. The price, a few unused
// fields per solid particle, is small because solids are a minority and only
// those within one support radius of fluid are ever read in the pair loops.
#include <cstdint>
#include <string>
#include <type_traits>

#include "core/vec.hpp"

namespace poresph {

enum ParticleType : std::uint8_t { Fluid = 0, Solid = 1 };

// out(i) = in(perm(i)), row by row, for 1D and (n x D) Views.
template <class V, class PermView>
struct PermutedCopy {
  V in, out;
  PermView perm;
  template <class W = V>
  KOKKOS_INLINE_FUNCTION std::enable_if_t<unsigned(W::rank) == 1> operator()(const int i) const {
    out(i) = in(perm(i));
  }
  template <class W = V>
  KOKKOS_INLINE_FUNCTION std::enable_if_t<unsigned(W::rank) == 2> operator()(const int i) const {
    for (std::size_t k = 0; k < in.extent(1); ++k) out(i, k) = in(perm(i), k);
  }
};

template <class ExecSpace, class V, class PermView>
void permute_field(const ExecSpace& space, V& field, const PermView& perm) {
  V out(Kokkos::view_alloc(Kokkos::WithoutInitializing, field.label()), field.extent(0));
  Kokkos::parallel_for("poresph::permute", Kokkos::RangePolicy<ExecSpace>(space, 0, field.extent(0)),
                       PermutedCopy<V, PermView>{field, out, perm});
  field = out;
}

template <int D, class MemSpace>
struct Particles {
  using memory_space = MemSpace;
  using vec_view = Kokkos::View<double* [D], MemSpace>;
  using scalar_view = Kokkos::View<double*, MemSpace>;

  int n = 0;
  vec_view x;             // position [m], wrapped into the box
  vec_view v;             // velocity [m/s]; for a solid, the velocity its fluid neighbours see
  vec_view v_start;       // fluid: velocity at the start of the step; solid: prescribed wall velocity
  vec_view a;             // acceleration [m/s^2]
  scalar_view rho;        // density [kg/m^3]
  scalar_view rho_start;  // density at the start of the step
  scalar_view drho;       // density rate [kg/m^3/s]
  scalar_view p;          // pressure [Pa]
  Kokkos::View<std::uint8_t*, MemSpace> type;
  Kokkos::View<int*, MemSpace> id;  // index at creation; survives reordering

  Particles() = default;
  explicit Particles(int count) : n(count) {
    auto alloc = [](const char* name) { return Kokkos::view_alloc(std::string("poresph::") + name); };
    x = vec_view(alloc("x"), n);
    v = vec_view(alloc("v"), n);
    v_start = vec_view(alloc("v_start"), n);
    a = vec_view(alloc("a"), n);
    rho = scalar_view(alloc("rho"), n);
    rho_start = scalar_view(alloc("rho_start"), n);
    drho = scalar_view(alloc("drho"), n);
    p = scalar_view(alloc("p"), n);
    type = decltype(type)(alloc("type"), n);
    id = decltype(id)(alloc("id"), n);
  }

  // Applies old -> new order new_field(i) = old_field(perm(i)) to every field.
  template <class ExecSpace, class PermView>
  void permute(const ExecSpace& space, const PermView& perm) {
    permute_field(space, x, perm);
    permute_field(space, v, perm);
    permute_field(space, v_start, perm);
    permute_field(space, a, perm);
    permute_field(space, rho, perm);
    permute_field(space, rho_start, perm);
    permute_field(space, drho, perm);
    permute_field(space, p, perm);
    permute_field(space, type, perm);
    permute_field(space, id, perm);
  }
};

}  // namespace poresph
