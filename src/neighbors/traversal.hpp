#pragma once
// The particle loop of every pair kernel: body(i, cell) for each particle i,
// with the cell it is binned in. The default is a team per cell (the
// particles of one cell share their neighbour cells, which stay in cache);
// a plain range over particles exists beside it for comparison.
#include <string>

#include "core/options.hpp"
#include "neighbors/cell_list.hpp"

namespace poresph {

template <int D, class ExecSpace, class Body>
void for_each_particle(const ExecSpace& space, const std::string& label, const CellList<D, ExecSpace>& cells,
                       Traversal traversal, const Body& body) {
  const auto offsets = cells.offsets();
  const auto particles = cells.particles();
  if (traversal == Traversal::Team) {
    using Policy = Kokkos::TeamPolicy<ExecSpace>;
    using Member = typename Policy::member_type;
    Kokkos::parallel_for(
        label, compat::light_weight(Policy(space, cells.cells(), Kokkos::AUTO)), KOKKOS_LAMBDA(const Member& team) {
          const int c = team.league_rank();
          Kokkos::parallel_for(Kokkos::TeamThreadRange(team, offsets(c), offsets(c + 1)),
                               [&](const int s) { body(particles(s), c); });
        });
  } else {
    const auto cell_id = cells.cell_of_particle();
    Kokkos::parallel_for(
        label, compat::light_weight(Kokkos::RangePolicy<ExecSpace>(space, 0, static_cast<int>(particles.extent(0)))),
        KOKKOS_LAMBDA(const int i) { body(i, cell_id(i)); });
  }
}

}  // namespace poresph
