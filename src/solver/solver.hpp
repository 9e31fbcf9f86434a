#pragma once
// The time integrator: position Verlet (symplectic, second order, one force
// evaluation per step) with an adaptive time step, and the stability guards.
//
//   x_{n+1/2} = x_n + dt/2 v_n,  v* = v_n + dt/2 a_{n-1/2},  rho_{n+1/2} = rho_n + dt/2 drho_{n-1/2}
//   a_{n+1/2}, drho_{n+1/2} from the half-step state
//   v_{n+1} = v_n + dt a_{n+1/2},  rho_{n+1} = rho_n + dt drho_{n+1/2},  x_{n+1} = x_{n+1/2} + dt/2 v_{n+1}
//
// The predicted v* and rho_{n+1/2} carry O(dt^2) errors, so the scheme stays
// second order with a single pass over the neighbours per step.
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/config.hpp"
#include "neighbors/traversal.hpp"
#include "neighbors/verlet_list.hpp"
#include "solver/geometry.hpp"
#include "solver/interactions.hpp"

namespace poresph {

// Raised when a run goes unstable; what() is the full diagnosis.
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class DtLimiter { Acoustic, Viscous, Force, EndTime };
const char* to_string(DtLimiter l);

struct StepInfo {
  double dt = 0.0;
  DtLimiter limiter = DtLimiter::Acoustic;
  double v_max = 0.0;            // fastest fluid particle [m/s]
  double a_max = 0.0;            // largest fluid acceleration [m/s^2]
  double density_deviation = 0;  // max |rho / rho0 - 1| over fluid
};

template <int D, class Kernel, class ExecSpace = ExecutionSpace>
class Solver {
 public:
  static constexpr int dimension = D;
  using memory_space = typename ExecSpace::memory_space;
  using particles_type = Particles<D, memory_space>;

  explicit Solver(const Scene& scene, const ExecSpace& space = ExecSpace());

  // Advances one step of at most dt_cap seconds; throws InstabilityError.
  void step(double dt_cap = 1e300);

  const Scene& scene() const { return scene_; }
  const SphModel<D, Kernel>& model() const { return model_; }
  const PeriodicBox<D>& box() const { return model_.box; }
  const particles_type& particles() const { return p_; }
  const ExecSpace& space() const { return space_; }
  const CellList<D, ExecSpace>& cells() const { return *cells_; }
  // Built only when the scene uses NeighborSearch::Verlet.
  const VerletList<D, ExecSpace>& verlet_list() const { return verlet_; }
  int fluid_count() const { return nfluid_; }
  int solid_count() const { return nsolid_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  long rebuilds() const { return rebuilds_; }
  const StepInfo& last_step() const { return info_; }
  double h() const { return model_.kernel.h; }
  double support() const { return Kernel::support_ratio * model_.kernel.h; }
  // The time step the next step() will take before any cap, and what limits it.
  std::pair<double, DtLimiter> choose_dt() const;
  double viscous_number() const {
    if (scene_.visc_number > 0.0) return scene_.visc_number;
    // Half of the measured stability limits (cases/stress/stability_map.py:
    // 0.165 Morris, 0.050 Cleary, whose grad div v term triples the
    // diffusivity of compression modes).
    return scene_.viscosity == ViscosityForm::Cleary ? 0.0625 / 3.0 : 0.0625;
  }
  // Throws InstabilityError if a fluid particle lies inside a solid.
  void check_penetration() const;
  // Bytes of device memory held: particle fields and neighbour structures.
  std::size_t memory_bytes() const;
  // Kernel launches of the wall extrapolation so far (zero without solids).
  long wall_kernel_launches() const { return wall_launches_; }

  // One pass of the pair kernels (wall state, then density and momentum) on
  // the current state; step() calls it, benchmarks time it alone.
  void evaluate_forces();
  // The wall pass alone (dummy walls with solids; otherwise nothing).
  void evaluate_wall_state();
  // Bins (and, when enabled, reorders) the particles.
  void rebuild_neighbors();

 private:
  // Calls f with the view of the scene's neighbour search.
  template <class F>
  void with_neighbors(F&& f);
  template <class Neighbors>
  void evaluate_forces(const Neighbors& nbrs);
  template <class Neighbors>
  void evaluate_wall_state(const Neighbors& nbrs);
  void half_drift_and_predict(double dt);
  void finish_step(double dt);
  [[noreturn]] void fail(const std::string& what, int particle) const;

  Scene scene_;
  ExecSpace space_;
  SphModel<D, Kernel> model_;
  particles_type p_;
  std::unique_ptr<CellList<D, ExecSpace>> cells_;
  VerletList<D, ExecSpace> verlet_;
  Kokkos::View<Shape<D>*, memory_space> shapes_;
  int nfluid_ = 0, nsolid_ = 0;
  double time_ = 0.0;
  long steps_ = 0;
  long rebuilds_ = 0;
  long wall_launches_ = 0;
  double skin_ = 0.0;
  double drift_since_build_ = 0.0;  // bound on any particle's displacement
  StepInfo info_;
};

}  // namespace poresph
