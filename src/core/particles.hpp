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

// Bytes a View holds.
template <class V>
std::size_t bytes_of(const V& v) {
  return v.span() * sizeof(typename V::value_type);
}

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

// The fluid state a force pass reads and writes. The particles carry one,
// the marching's; the steady solver's shared pass over several forcing
// directions adds one per further direction (solver/steady_solver.hpp).
template <int D, class MemSpace>
struct FlowField {
  using memory_space = MemSpace;
  using vec_view = Kokkos::View<double* [D], MemSpace>;
  using scalar_view = Kokkos::View<double*, MemSpace>;

  vec_view v;        // velocity [m/s]; for a solid, the velocity its fluid neighbours see
  vec_view a;        // acceleration [m/s^2]
  scalar_view rho;   // density [kg/m^3]
  scalar_view drho;  // density rate [kg/m^3/s]; dummy particles: see DummyWallState
  scalar_view p;     // pressure [Pa]
  // Derived from rho and p by set_state, so that the pair loops divide less.
  scalar_view inv_rho;      // 1 / rho [m^3/kg]
  scalar_view p_over_rho2;  // p / rho^2 [m^5/(kg s^2)]

  FlowField() = default;
  // Labels "poresph::<prefix>v" and so on.
  FlowField(int n, const std::string& prefix) {
    auto alloc = [&](const char* name) { return Kokkos::view_alloc("poresph::" + prefix + name); };
    v = vec_view(alloc("v"), n);
    a = vec_view(alloc("a"), n);
    rho = scalar_view(alloc("rho"), n);
    drho = scalar_view(alloc("drho"), n);
    p = scalar_view(alloc("p"), n);
    inv_rho = scalar_view(alloc("inv_rho"), n);
    p_over_rho2 = scalar_view(alloc("p_over_rho2"), n);
  }

  // Density and pressure of particle i, with the fields derived from them.
  KOKKOS_INLINE_FUNCTION void set_state(const int i, const double density, const double pressure) const {
    rho(i) = density;
    p(i) = pressure;
    inv_rho(i) = 1.0 / density;
    p_over_rho2(i) = pressure / (density * density);
  }

  std::size_t memory_bytes() const {
    return bytes_of(v) + bytes_of(a) + bytes_of(rho) + bytes_of(drho) + bytes_of(p) + bytes_of(inv_rho) +
           bytes_of(p_over_rho2);
  }

  template <class ExecSpace, class PermView>
  void permute(const ExecSpace& space, const PermView& perm) {
    permute_field(space, v, perm);
    permute_field(space, a, perm);
    permute_field(space, rho, perm);
    permute_field(space, drho, perm);
    permute_field(space, p, perm);
    permute_field(space, inv_rho, perm);
    permute_field(space, p_over_rho2, perm);
  }
};

template <int D, class MemSpace>
struct Particles : FlowField<D, MemSpace> {
  using typename FlowField<D, MemSpace>::vec_view;
  using typename FlowField<D, MemSpace>::scalar_view;

  int n = 0;
  vec_view x;             // position [m], wrapped into the box
  vec_view v_start;       // fluid: velocity at the start of the step; solid: prescribed wall velocity
  scalar_view rho_start;  // density at the start of the step
  Kokkos::View<std::uint8_t*, MemSpace> type;
  Kokkos::View<int*, MemSpace> id;  // index at creation; survives reordering
  // Solid: the scene solid (grain or slab) whose true surface its fluid
  // neighbours' no-slip extrapolates to; -1 for none (lattice walls, fluid).
  Kokkos::View<int*, MemSpace> owner;

  Particles() = default;
  explicit Particles(int count) : FlowField<D, MemSpace>(count, ""), n(count) {
    auto alloc = [](const char* name) { return Kokkos::view_alloc(std::string("poresph::") + name); };
    x = vec_view(alloc("x"), n);
    v_start = vec_view(alloc("v_start"), n);
    rho_start = scalar_view(alloc("rho_start"), n);
    type = decltype(type)(alloc("type"), n);
    id = decltype(id)(alloc("id"), n);
    owner = decltype(owner)(alloc("owner"), n);
  }

  std::size_t memory_bytes() const {
    return FlowField<D, MemSpace>::memory_bytes() + bytes_of(x) + bytes_of(v_start) + bytes_of(rho_start) +
           bytes_of(type) + bytes_of(id) + bytes_of(owner);
  }

  // Applies old -> new order new_field(i) = old_field(perm(i)) to every field.
  template <class ExecSpace, class PermView>
  void permute(const ExecSpace& space, const PermView& perm) {
    FlowField<D, MemSpace>::permute(space, perm);
    permute_field(space, x, perm);
    permute_field(space, v_start, perm);
    permute_field(space, rho_start, perm);
    permute_field(space, type, perm);
    permute_field(space, id, perm);
    permute_field(space, owner, perm);
  }
};

}  // namespace poresph
