#pragma once
// The number of fluid particles a scene's lattice holds, for host-only code
// (the scene parser) that must not include Kokkos; throws
// std::invalid_argument when the cell is not a whole number of spacings.
#include "scene/scene.hpp"

namespace poresph {

int lattice_fluid_count(const Scene& scene);

}  // namespace poresph
