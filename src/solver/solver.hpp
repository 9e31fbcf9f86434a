#pragma once
// The time integrator: position Verlet (symplectic, second order, one force
// evaluation per step) with an adaptive time step, and the stability guards.
// Steps run in batches on the device (solver/step_control.hpp): time(),
// steps() and last_step() are as of the last read-back, at the end of each
// step() or advance().
//
//   x_{n+1/2} = x_n + dt/2 v_n,  v* = v_n + dt/2 a_{n-1/2},  rho_{n+1/2} = rho_n + dt/2 drho_{n-1/2}
//   a_{n+1/2}, drho_{n+1/2} from the half-step state
//   v_{n+1} = v_n + dt a_{n+1/2},  rho_{n+1} = rho_n + dt drho_{n+1/2},  x_{n+1} = x_{n+1/2} + dt/2 v_{n+1}
//
// The predicted v* and rho_{n+1/2} carry O(dt^2) errors, so the scheme stays
// second order with a single pass over the neighbours per step.
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/archive_views.hpp"
#include "core/config.hpp"
#include "geometry/lattice.hpp"
#include "geometry/shapes.hpp"
#include "neighbors/traversal.hpp"
#include "neighbors/verlet_list.hpp"
#include "solver/interactions.hpp"
#include "solver/step_control.hpp"

namespace poresph {

// Raised when a run goes unstable; what() is the full diagnosis.
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Why a flow whose density deviation passed numerics.density_bound needs a
// larger sound speed, and which one (Morris, Fox & Zhu 1997), from its
// fastest fluid speed [m/s] and its deviation.
std::string sound_speed_hint(const Scene& scene, double v_max, double density_deviation);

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

  // The scene's geometry is built here, or passed in when the caller has
  // built it already (build_geometry(scene, kernel_support(scene))).
  explicit Solver(const Scene& scene, const ExecSpace& space = ExecSpace());
  Solver(const Scene& scene, const Geometry& geometry, const ExecSpace& space = ExecSpace());

  // Advances one step of at most dt_cap seconds; throws InstabilityError.
  void step(double dt_cap = 1e300);
  // Advances until time() reaches t_stop (the last step is cut to land on
  // it) or max_steps more steps were taken (0: no limit), reading the step
  // state back once per batch of steps; throws InstabilityError. With
  // return_at_rebuild it also returns right after a neighbour rebuild
  // (just_rebuilt()); calling it again continues the same steps.
  void advance(double t_stop, long max_steps = 0, bool return_at_rebuild = false);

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
  double time() const { return host_state_().time; }
  long steps() const { return host_state_().steps; }
  // Read-backs of the step state so far: one per batch, not one per step.
  long syncs() const { return syncs_; }
  long rebuilds() const { return rebuilds_; }
  // The last step taken, from the step state as last read back.
  StepInfo last_step() const {
    const StepState& s = host_state_();
    return {s.dt, static_cast<DtLimiter>(s.limiter), std::sqrt(s.v2), std::sqrt(s.a2), s.density_deviation};
  }
  double h() const { return model_.kernel.h; }
  double support() const { return Kernel::support_ratio * model_.kernel.h; }
  // The adaptive time-step rule of this scene.
  TimeStepRule time_step_rule() const;
  double viscous_number() const {
    if (scene_.viscous_number > 0.0) return scene_.viscous_number;
    // Half of the measured stability limits (cases/stress/stability_map.py:
    // 0.165 Morris, 0.050 Cleary, whose grad div v term triples the
    // diffusivity of compression modes).
    return scene_.viscosity == ViscosityForm::Cleary ? 0.0625 / 3.0 : 0.0625;
  }
  // Bytes of device memory held: particle fields and neighbour structures.
  std::size_t memory_bytes() const;
  // Kernel launches of the wall extrapolation so far (zero without solids).
  long wall_kernel_launches() const { return wall_launches_; }

  // One pass of the pair kernels (wall state, then density and momentum) on
  // the current state, outside stepping; benchmarks time it alone.
  void evaluate_forces();
  // The same pass over K flow fields at once (fixed particles: the steady
  // solver's shared pass); their solid rows get the wall state.
  template <int K>
  void evaluate_forces(const FieldSet<D, memory_space, K>& fields);
  // The particles' own field under the scene's body force.
  FieldSet<D, memory_space, 1> own_field() const { return {{p_}, {g_}}; }
  // The wall pass alone (dummy walls with solids; otherwise nothing).
  void evaluate_wall_state();
  // Bins (and, when enabled, reorders) the particles.
  void rebuild_neighbors();
  // advance() stopped at a neighbour rebuild (return_at_rebuild) and has
  // taken no step since: the state a checkpoint of moving particles needs.
  bool just_rebuilt() const { return just_rebuilt_; }

  // The restartable state under "solver.*": every particle field, the step
  // state and the counters.
  void save(Archive& a) const;
  // Restores a state saved by a solver of the same scene: the particles as
  // saved, the neighbour structures rebuilt on them (the cell order comes
  // out the same: the binning is deterministic), then the step state.
  // Throws ArchiveError when the particles are not this scene's.
  void restore(const Archive& a);

 private:
  // Calls f with the view of the scene's neighbour search.
  template <class F>
  void with_neighbors(F&& f);
  // The pair kernels; a closed gate (a step not taken) makes them return.
  template <class Neighbors, int K>
  void evaluate_forces(const Neighbors& nbrs, const StepGate<memory_space>& gate,
                       const FieldSet<D, memory_space, K>& fields);
  template <class Neighbors, int K>
  void evaluate_wall_state(const Neighbors& nbrs, const StepGate<memory_space>& gate,
                           const FieldSet<D, memory_space, K>& fields);
  // Queues one step on the device; it does nothing once the state is no
  // longer Running.
  void enqueue_step(double t_stop);
  // Steps worth queueing before the next read-back.
  long batch_size(double t_stop) const;
  // Reads the step state back (the one host-device transfer of a batch).
  void sync();
  [[noreturn]] void fail(StepStatus status) const;

  Scene scene_;
  ExecSpace space_;
  SphModel<D, Kernel> model_;
  Vec<D> g_;  // the scene's body force per unit mass [m/s^2]
  particles_type p_;
  std::unique_ptr<CellList<D, ExecSpace>> cells_;
  VerletList<D, ExecSpace> verlet_;
  // The scene's analytic solids when the guard or exact walls need them.
  Kokkos::View<Shape<D>*, memory_space> shapes_;
  bool guarded_ = false;  // moving particles among analytic solids
  Kokkos::View<StepState, memory_space> state_;
  Kokkos::View<StepState, Kokkos::HostSpace> host_state_;
  Kokkos::View<StepStats, memory_space> stats_;
  Kokkos::View<int, memory_space> inside_;
  int nfluid_ = 0, nsolid_ = 0;
  long rebuilds_ = 0;
  long wall_launches_ = 0;
  long enqueued_ = 0;
  long syncs_ = 0;
  bool just_rebuilt_ = false;
  double skin_ = 0.0;
};

}  // namespace poresph
