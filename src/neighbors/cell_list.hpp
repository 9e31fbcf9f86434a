#pragma once
// Periodic linked-cell list: particles binned into cells of edge >= the
// interaction radius, so every neighbour of a particle lies in its own or an
// adjacent cell. Built in parallel (count, exclusive scan, fill, then a sort
// inside each cell so that the order, and hence every sum, is deterministic).
#include <stdexcept>
#include <string>

#include "core/box.hpp"

namespace poresph {

// The geometry of the cell grid, copied by value into kernels.
template <int D>
struct CellGrid {
  int n[D];             // cells per direction (>= 1)
  double inv_size[D];   // 1 / cell edge
  int num_offsets[D];   // distinct neighbour offsets per direction: 3, 2 or 1
  int first_offset[D];  // -1, or 0 when fewer than three cells repeat images

  KOKKOS_INLINE_FUNCTION int cells() const {
    int c = 1;
    for (int d = 0; d < D; ++d) c *= n[d];
    return c;
  }
  KOKKOS_INLINE_FUNCTION int cell_of(const Vec<D>& x) const {
    int flat = 0;
    for (int d = D - 1; d >= 0; --d) {
      int c = static_cast<int>(x[d] * inv_size[d]);
      c = c < 0 ? 0 : (c >= n[d] ? n[d] - 1 : c);
      flat = flat * n[d] + c;
    }
    return flat;
  }
  KOKKOS_INLINE_FUNCTION void coords(int flat, int idx[D]) const {
    for (int d = 0; d < D; ++d) {
      idx[d] = flat % n[d];
      flat /= n[d];
    }
  }
  KOKKOS_INLINE_FUNCTION int neighbor_count() const {
    int k = 1;
    for (int d = 0; d < D; ++d) k *= num_offsets[d];
    return k;
  }
  // The k-th distinct cell adjacent (periodically) to cell idx, k < neighbor_count().
  KOKKOS_INLINE_FUNCTION int neighbor(const int idx[D], int k) const {
    int flat = 0;
    int stride = 1;
    for (int d = 0; d < D; ++d) {
      int c = idx[d] + first_offset[d] + k % num_offsets[d];
      k /= num_offsets[d];
      c = c < 0 ? c + n[d] : (c >= n[d] ? c - n[d] : c);
      flat += c * stride;
      stride *= n[d];
    }
    return flat;
  }
};

// What a kernel needs of a built cell list, copied by value into kernels.
template <int D, class MemSpace>
struct CellListView {
  CellGrid<D> grid;
  Kokkos::View<const int*, MemSpace> offsets, particles;

  // Calls f(j) for every particle j binned in cell `cell` or a cell adjacent to
  // it, each exactly once (the particle itself included).
  template <class F>
  KOKKOS_FORCEINLINE_FUNCTION void for_each_neighbor(int cell, F&& f) const {
    int idx[D];
    grid.coords(cell, idx);
    const int count = grid.neighbor_count();
    for (int k = 0; k < count; ++k) {
      const int c = grid.neighbor(idx, k);
      const int end = offsets(c + 1);
      for (int s = offsets(c); s < end; ++s) f(particles(s));
    }
  }
  // The interface the pair kernels share with VerletListView.
  template <class F>
  KOKKOS_FORCEINLINE_FUNCTION void for_each_neighbor_of(int /*i*/, int cell, F&& f) const {
    for_each_neighbor(cell, f);
  }
};

template <int D, class ExecSpace>
class CellList {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using index_view = Kokkos::View<int*, memory_space>;

  // radius: the largest distance at which pairs must be found (support + skin).
  // A direction shorter than two radii gets a single cell; pairs are then still
  // found, and the caller's minimum-image convention needs support < L/2 only.
  CellList(const PeriodicBox<D>& box, double radius) {
    if (!(radius > 0.0)) throw std::invalid_argument("cell list: radius must be positive");
    for (int d = 0; d < D; ++d) {
      const int n = static_cast<int>(box.length[d] / radius);
      grid_.n[d] = n < 1 ? 1 : n;
      grid_.inv_size[d] = grid_.n[d] / box.length[d];
      grid_.num_offsets[d] = grid_.n[d] >= 3 ? 3 : grid_.n[d];
      grid_.first_offset[d] = grid_.n[d] >= 3 ? -1 : 0;
    }
    offsets_ = index_view("poresph::cell_offsets", grid_.cells() + 1);
    cursor_ = index_view("poresph::cell_cursor", grid_.cells());
  }

  const CellGrid<D>& grid() const { return grid_; }
  CellListView<D, memory_space> view() const { return {grid_, offsets_, particles_}; }
  int cells() const { return grid_.cells(); }
  // Particles of cell c are particles()(offsets()(c)) .. particles()(offsets()(c+1)-1).
  const index_view& offsets() const { return offsets_; }
  const index_view& particles() const { return particles_; }
  std::size_t memory_bytes() const {
    return (offsets_.span() + cursor_.span() + particles_.span() + cell_id_.span()) * sizeof(int);
  }
  // The cell each particle was binned into at the last build.
  const index_view& cell_of_particle() const { return cell_id_; }

  template <class PositionView>
  void build(const ExecSpace& space, const PositionView& x) {
    const int n = static_cast<int>(x.extent(0));
    if (static_cast<int>(particles_.extent(0)) != n) {
      particles_ = index_view(Kokkos::view_alloc(Kokkos::WithoutInitializing, "poresph::cell_particles"), n);
      cell_id_ = index_view(Kokkos::view_alloc(Kokkos::WithoutInitializing, "poresph::cell_id"), n);
    }
    const auto grid = grid_;
    const auto offsets = offsets_;
    const auto cursor = cursor_;
    const auto cell_id = cell_id_;
    const auto particles = particles_;
    const int ncells = grid.cells();
    Kokkos::deep_copy(space, offsets, 0);
    Kokkos::deep_copy(space, cursor, 0);
    Kokkos::parallel_for(
        "poresph::bin_count", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
          const int c = grid.cell_of(load<D>(x, i));
          cell_id(i) = c;
          Kokkos::atomic_add(&offsets(c + 1), 1);
        });
    Kokkos::parallel_scan(
        "poresph::bin_scan", Kokkos::RangePolicy<ExecSpace>(space, 0, ncells + 1),
        KOKKOS_LAMBDA(const int c, int& sum, const bool final) {
          sum += offsets(c);
          if (final) offsets(c) = sum;
        });
    Kokkos::parallel_for(
        "poresph::bin_fill", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(const int i) {
          const int c = cell_id(i);
          particles(offsets(c) + Kokkos::atomic_fetch_add(&cursor(c), 1)) = i;
        });
    // Insertion sort inside each (small) cell: a fixed order for every backend.
    Kokkos::parallel_for(
        "poresph::bin_sort", Kokkos::RangePolicy<ExecSpace>(space, 0, ncells), KOKKOS_LAMBDA(const int c) {
          for (int k = offsets(c) + 1; k < offsets(c + 1); ++k) {
            const int v = particles(k);
            int j = k - 1;
            for (; j >= offsets(c) && particles(j) > v; --j) particles(j + 1) = particles(j);
            particles(j + 1) = v;
          }
        });
  }

  // After the particles were permuted into cell order (new i = old particles()(i)),
  // the binning is the identity.
  void set_cell_ordered(const ExecSpace& space) {
    const auto particles = particles_;
    const auto cell_id = cell_id_;
    const auto offsets = offsets_;
    Kokkos::parallel_for(
        "poresph::bin_identity", Kokkos::RangePolicy<ExecSpace>(space, 0, cells()), KOKKOS_LAMBDA(const int c) {
          for (int k = offsets(c); k < offsets(c + 1); ++k) {
            particles(k) = k;
            cell_id(k) = c;
          }
        });
  }

 private:
  CellGrid<D> grid_;
  index_view offsets_, cursor_, particles_, cell_id_;
};

}  // namespace poresph
