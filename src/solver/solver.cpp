#include "solver/lattice_count.hpp"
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
    case DtLimiter::EndTime:
      return "end time";
    case DtLimiter::Damping:
      return "acoustic damping";
    case DtLimiter::Skin:
      return "neighbour skin";
  }
  return "?";
}

int lattice_fluid_count(const Scene& scene) {
  return scene.dim == 2 ? build_lattice<2>(scene).fluid : build_lattice<3>(scene).fluid;
}

template class Solver<2, CubicSpline<2>>;
template class Solver<3, CubicSpline<3>>;
template class Solver<2, WendlandC2<2>>;
template class Solver<3, WendlandC2<3>>;
template class Solver<2, Quintic<2>>;
template class Solver<3, Quintic<3>>;

}  // namespace poresph
