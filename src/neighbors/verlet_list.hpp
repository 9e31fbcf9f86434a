#pragma once
// Verlet neighbour list in compressed rows, built from a cell list: for each
// particle i, the particles j != i within `radius` (support + skin) for which
// keep(i, j) holds. It stays valid until some particle has moved skin / 2.
//
// Why: in 3D the 27-cell stencil offers about 8 candidates per pair inside the
// support; the list offers about 1.3, so the pair loop does little but pairs.
// With fixed particles (permeability runs) it is built once.
#include "neighbors/traversal.hpp"

namespace poresph {

// What a kernel needs of a built list, copied by value into kernels. Rows
// are of fixed capacity: with the default layout a row is contiguous on CPUs
// and a column (one entry of many particles) is contiguous on GPUs.
template <class MemSpace>
struct VerletListView {
  Kokkos::View<const int*, MemSpace> counts;
  Kokkos::View<const int**, MemSpace> neighbors;

  template <class F>
  KOKKOS_FORCEINLINE_FUNCTION void for_each_neighbor_of(int i, int /*cell*/, F&& f) const {
    const int end = counts(i);
    for (int s = 0; s < end; ++s) f(neighbors(i, s));
  }
};

// Stores the row of particle i up to the capacity and counts it in full.
template <int D, class Mem, class PositionView, class Keep>
struct VerletRow {
  CellListView<D, Mem> cells;
  PositionView x;
  PeriodicBox<D> box;
  double radius2;
  Keep keep;
  Kokkos::View<int*, Mem> counts;
  Kokkos::View<int**, Mem> neighbors;

  KOKKOS_INLINE_FUNCTION void operator()(const int i, const int cell) const {
    const Vec<D> xi = load<D>(x, i);
    const int capacity = static_cast<int>(neighbors.extent(1));
    int k = 0;
    cells.for_each_neighbor(cell, [&](const int j) PORESPH_INLINE_LAMBDA {
      if (j == i || !keep(i, j) || norm2(box.separation(xi, load<D>(x, j))) >= radius2) return;
      if (k < capacity) neighbors(i, k) = j;
      ++k;
    });
    counts(i) = k;
  }
};

template <int D, class ExecSpace>
class VerletList {
 public:
  using memory_space = typename ExecSpace::memory_space;

  VerletListView<memory_space> view() const { return {counts_, neighbors_}; }
  // Entries in all rows, and the row capacity, at the last build.
  long entries() const { return entries_; }
  int capacity() const { return static_cast<int>(neighbors_.extent(1)); }
  std::size_t memory_bytes() const { return (counts_.span() + neighbors_.span()) * sizeof(int); }

  // One pass over the cell stencil; a second only when a row outgrew the
  // capacity, which then grows with 1/8 headroom (so at most the first build
  // and rare later ones pay twice).
  template <class PositionView, class Keep>
  void build(const ExecSpace& space, const CellList<D, ExecSpace>& cells, const PositionView& x,
             const PeriodicBox<D>& box, double radius, const Keep& keep) {
    const int n = static_cast<int>(x.extent(0));
    // A new particle count: rows for every particle before any is written.
    if (static_cast<int>(counts_.extent(0)) != n) {
      counts_ = Kokkos::View<int*, memory_space>(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "poresph::verlet_counts"), n);
      neighbors_ = Kokkos::View<int**, memory_space>(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "poresph::verlet_neighbors"), n, capacity());
    }
    for (;;) {
      for_each_particle(space, "poresph::verlet_build", cells, Traversal::Range,
                        VerletRow<D, memory_space, PositionView, Keep>{cells.view(), x, box, radius * radius, keep,
                                                                       counts_, neighbors_});
      const auto counts = counts_;
      int longest = 0;
      long total = 0;
      Kokkos::parallel_reduce(
          "poresph::verlet_rows", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
          KOKKOS_LAMBDA(const int i, int& m, long& t) {
            m = compat::max(m, counts(i));
            t += counts(i);
          },
          Kokkos::Max<int>(longest), total);
      entries_ = total;
      if (longest <= capacity()) return;
      neighbors_ = Kokkos::View<int**, memory_space>(
          Kokkos::view_alloc(Kokkos::WithoutInitializing, "poresph::verlet_neighbors"), n, longest + longest / 8 + 1);
    }
  }

 private:
  Kokkos::View<int*, memory_space> counts_;
  Kokkos::View<int**, memory_space> neighbors_;
  long entries_ = 0;
};

}  // namespace poresph
