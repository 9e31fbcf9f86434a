#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/solver_impl.hpp"

namespace poresph {

const char* to_string(DtLimiter l) {
  switch (l) {
    case DtLimiter::Acoustic:
      return "acoustic";
    case DtLimiter::Viscous:
      return "viscous";
    case DtLimiter::Force:
      return "force";
    case DtLimiter::Damping:
      return "acoustic damping";
    case DtLimiter::Skin:
      return "neighbour skin";
  }
  return "?";
}

// Morris, Fox & Zhu (1997), J. Comput. Phys. 136, 214, section 4: a relative
// density variation delta needs c^2 >= max(V^2, nu V / L, F L) / delta for
// the velocity V, length L and body force F of the flow; here V is the
// fastest fluid particle, L the longest cell side, F = |body force|. The
// hint asks for delta = density_bound / 5, and at least the c that scales the
// measured deviation down to it (deviation ~ 1 / c^2).
std::string sound_speed_hint(const Scene& scene, double v_max, double density_deviation) {
  const double delta = 0.2 * scene.density_bound;
  const double morris = morris_sound_speed(scene, v_max, delta);
  const double L = longest_side(scene), F = body_force_magnitude(scene);
  const double scaled = scene.c * std::sqrt(density_deviation / delta);
  std::ostringstream hint;
  hint.precision(3);
  hint << ": the sound speed c = " << scene.c << " m/s is too low for the pressure differences of this flow (Morris et "
       << "al. 1997: c^2 >= max(V^2, nu V / L, F L) / delta with V = " << v_max << " m/s, L = " << L << " m, F = " << F
       << " m/s^2); fluid.sound_speed = " << std::max(morris, scaled) << " m/s keeps delta near " << delta;
  return hint.str();
}

template class Solver<2, CubicSpline<2>>;
template class Solver<3, CubicSpline<3>>;
template class Solver<2, WendlandC2<2>>;
template class Solver<3, WendlandC2<3>>;
template class Solver<2, Quintic<2>>;
template class Solver<3, Quintic<3>>;

// The passes over K = 1 .. D fields (the steady solver's shared pass).
template void Solver<2, CubicSpline<2>>::evaluate_forces(const FieldSet<2, MemorySpace, 1>&);
template void Solver<2, WendlandC2<2>>::evaluate_forces(const FieldSet<2, MemorySpace, 1>&);
template void Solver<2, Quintic<2>>::evaluate_forces(const FieldSet<2, MemorySpace, 1>&);
template void Solver<2, CubicSpline<2>>::evaluate_forces(const FieldSet<2, MemorySpace, 2>&);
template void Solver<2, WendlandC2<2>>::evaluate_forces(const FieldSet<2, MemorySpace, 2>&);
template void Solver<2, Quintic<2>>::evaluate_forces(const FieldSet<2, MemorySpace, 2>&);
template void Solver<3, CubicSpline<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 1>&);
template void Solver<3, WendlandC2<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 1>&);
template void Solver<3, Quintic<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 1>&);
template void Solver<3, CubicSpline<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 2>&);
template void Solver<3, WendlandC2<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 2>&);
template void Solver<3, Quintic<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 2>&);
template void Solver<3, CubicSpline<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 3>&);
template void Solver<3, WendlandC2<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 3>&);
template void Solver<3, Quintic<3>>::evaluate_forces(const FieldSet<3, MemorySpace, 3>&);

}  // namespace poresph
