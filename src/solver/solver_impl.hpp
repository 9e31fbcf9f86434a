#pragma once
// Definitions of Solver's members; included only by the files that
// instantiate it (solver/solver.cpp, tests, benchmarks).
#include <cmath>
#include <limits>
#include <sstream>

#include "scene/scene_file.hpp"
#include "solver/solver.hpp"
#include "solver/update_kernels.hpp"

namespace poresph {

// The constant that makes the discrete viscous sum exact for u_x = f(y) on a
// lattice of spacing dx: with v_ab,x = -r_y^2 f''/2 to second order,
//   Cleary: a_x = -xi nu f'' sum_b V r_x^2 r_y^2 F / (r^2 + eta^2)  ->  xi = -1 / sum(...)
//   Morris: a_x = -k nu f'' sum_b V r^2 r_y^2 F / (r^2 + eta^2)      ->  k = -1 / sum(...)
// In the continuum the sums are -1/(d+2) and -1.
template <int D, class Kernel>
double viscous_lattice_constant(const Kernel& kernel, double dx, ViscosityForm form, double eta2) {
  const double support = Kernel::support_ratio * kernel.h;
  const int reach = static_cast<int>(std::ceil(support / dx));
  const double volume = std::pow(dx, D);
  double sum = 0.0;
  int idx[3] = {-reach, -reach, -reach};
  while (idx[D - 1] <= reach) {
    double r[3] = {0, 0, 0}, r2 = 0.0;
    for (int d = 0; d < D; ++d) r[d] = idx[d] * dx, r2 += r[d] * r[d];
    if (r2 > 0.0 && r2 < support * support) {
      const double f = kernel.grad_factor(std::sqrt(r2)) / (r2 + eta2);
      sum += volume * (form == ViscosityForm::Cleary ? r[0] * r[0] : r2) * r[1] * r[1] * f;
    }
    for (int d = 0; d < D; ++d) {
      if (++idx[d] <= reach || d == D - 1) break;
      idx[d] = -reach;
    }
  }
  return -1.0 / sum;
}

template <int D, class Kernel, class ExecSpace>
Solver<D, Kernel, ExecSpace>::Solver(const Scene& scene, const ExecSpace& space)
    : Solver(scene, build_geometry(scene, kernel_support(scene)), space) {}

template <int D, class Kernel, class ExecSpace>
Solver<D, Kernel, ExecSpace>::Solver(const Scene& scene, const Geometry& geometry, const ExecSpace& space)
    : scene_(scene),
      space_(space),
      model_{make_box<D>(scene),
             Kernel(scene.h_over_dx * scene.dx),
             TaitEOS(scene.rho0, scene.c),
             Viscosity<D>{},
             RepulsiveWall<D>{},
             scene.wall_model,
             0.0,
             0.0,
             scene.particles == ParticleMotion::Eulerian,
             scene.dx,
             continued_continuity(scene),
             scene.mu / scene.rho0} {
  const double h = model_.kernel.h;
  const double eta2 = scene.eta2_over_h2 * h * h;
  // Viscous constant: xi for the Cleary form, a unit factor for Morris. By
  // default it is calibrated on the particle lattice (docs/method.md) so that a
  // shear flow u_x(y) feels exactly mu u'' on the initial lattice; the
  // continuum values are xi = d + 2 and 1.
  const double visc_factor = scene.viscous_constant > 0.0
                                 ? scene.viscous_constant
                                 : viscous_lattice_constant<D>(model_.kernel, scene.dx, scene.viscosity, eta2);
  model_.viscosity = {scene.viscosity, 2.0 * visc_factor * scene.mu, eta2};
  model_.repulsion = {scene.repulsion_strength > 0.0 ? scene.repulsion_strength : scene.c * scene.c, scene.dx};
  model_.mass = scene.rho0 * std::pow(scene.dx, D);
  model_.support2 = support() * support();
  for (int d = 0; d < D; ++d) g_[d] = scene.body_force[d];

  const Lattice<D> lat = lattice_particles<D>(geometry.grid, scene);
  nfluid_ = lat.fluid;
  nsolid_ = lat.solid;
  const int n = nfluid_ + nsolid_;
  p_ = particles_type(n);
  auto x = Kokkos::create_mirror_view(p_.x);
  auto v = Kokkos::create_mirror_view(p_.v);
  auto vs = Kokkos::create_mirror_view(p_.v_start);
  auto rho = Kokkos::create_mirror_view(p_.rho);
  auto pr = Kokkos::create_mirror_view(p_.p);
  auto type = Kokkos::create_mirror_view(p_.type);
  auto id = Kokkos::create_mirror_view(p_.id);
  auto owner = Kokkos::create_mirror_view(p_.owner);
  // The scene's analytic solids: the guard against fluid inside them
  // (moving particles) and the true surfaces of exact walls.
  std::vector<Shape<D>> solids;
  if (!scene.image)
    for (const auto& sp : scene.solids) solids.push_back(make_shape<D>(sp));
  const bool exact = exact_walls(scene);
  const bool taylor_green = scene.initial == InitialField::TaylorGreen;
  const double U = scene.initial_amplitude, k0 = 2.0 * compat::pi / scene.box[0], k1 = 2.0 * compat::pi / scene.box[1];
  for (int i = 0; i < n; ++i) {
    Vec<D> vi = lat.velocity[i];
    double pi = 0.0;
    if (taylor_green && lat.type[i] == Fluid) {
      const double X = lat.x[i][0], Y = lat.x[i][1];
      vi[0] = -U * std::cos(k0 * X) * std::sin(k1 * Y);
      vi[1] = U * std::sin(k0 * X) * std::cos(k1 * Y);
      pi = -0.25 * scene.rho0 * U * U * (std::cos(2 * k0 * X) + std::cos(2 * k1 * Y));
    }
    for (int d = 0; d < D; ++d) {
      x(i, d) = lat.x[i][d];
      v(i, d) = vi[d];
      vs(i, d) = vi[d];
    }
    rho(i) = lat.type[i] == Fluid ? model_.eos.density(pi) : scene.rho0;
    pr(i) = lat.type[i] == Fluid ? pi : 0.0;
    type(i) = lat.type[i];
    id(i) = i;
    // The solid a solid particle lies deepest in.
    owner(i) = -1;
    double deepest = 0.0;
    for (std::size_t k = 0; exact && lat.type[i] != Fluid && k < solids.size(); ++k) {
      const double sd = solids[k].signed_distance(lat.x[i], model_.box);
      if (owner(i) < 0 || sd < deepest) owner(i) = static_cast<int>(k), deepest = sd;
    }
  }
  Kokkos::deep_copy(p_.x, x);
  Kokkos::deep_copy(p_.v, v);
  Kokkos::deep_copy(p_.v_start, vs);
  Kokkos::deep_copy(p_.rho, rho);
  Kokkos::deep_copy(p_.rho_start, rho);
  Kokkos::deep_copy(p_.p, pr);
  Kokkos::deep_copy(p_.type, type);
  Kokkos::deep_copy(p_.id, id);
  Kokkos::deep_copy(p_.owner, owner);
  Kokkos::parallel_for("poresph::derive_state", Kokkos::RangePolicy<ExecSpace>(space_, 0, n),
                       DeriveState<D, memory_space>{p_});

  guarded_ = scene.particles == ParticleMotion::Moving && !solids.empty();
  const std::size_t held = guarded_ || exact ? solids.size() : 0;
  shapes_ = Kokkos::View<Shape<D>*, memory_space>("poresph::shapes", held);
  auto shapes = Kokkos::create_mirror_view(shapes_);
  for (std::size_t s = 0; s < held; ++s) shapes(s) = solids[s];
  Kokkos::deep_copy(shapes_, shapes);

  state_ = Kokkos::View<StepState, memory_space>("poresph::step_state");
  host_state_ = Kokkos::create_mirror_view(Kokkos::HostSpace(), state_);
  stats_ = Kokkos::View<StepStats, memory_space>("poresph::step_stats");
  inside_ = Kokkos::View<int, memory_space>("poresph::guard_inside");

  skin_ = scene.skin * support();
  cells_ = std::make_unique<CellList<D, ExecSpace>>(model_.box, support() + skin_);
  rebuild_neighbors();
  evaluate_forces();

  // Speeds and accelerations of the initial state set the first time step.
  double v2 = 0.0, a2 = 0.0;
  Kokkos::parallel_reduce("poresph::initial_state", Kokkos::RangePolicy<ExecSpace>(space_, 0, n),
                          SpeedAndAcceleration<D, memory_space>{p_}, Kokkos::Max<double>(v2), Kokkos::Max<double>(a2));
  StepState& s0 = host_state_();
  s0 = StepState{};
  s0.v2 = v2;
  s0.a2 = a2;
  s0.limiter = static_cast<int>(DtLimiter::Acoustic);
  s0.status = Running;
  Kokkos::deep_copy(state_, host_state_);
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::rebuild_neighbors() {
  cells_->build(space_, p_.x);
  if (scene_.reorder) {
    p_.permute(space_, cells_->particles());
    cells_->set_cell_ordered(space_);
  }
  if (scene_.neighbors == NeighborSearch::Verlet)
    verlet_.build(space_, *cells_, p_.x, model_.box, support() + skin_,
                  KeepPair<memory_space>{p_.type, model_.wall == WallModel::Dummy});
  if (state_.data() != nullptr)
    Kokkos::parallel_for("poresph::skin_restored", Kokkos::RangePolicy<ExecSpace>(space_, 0, 1),
                         SkinRestored<memory_space>{state_});
  ++rebuilds_;
}

template <int D, class Kernel, class ExecSpace>
template <class Neighbors, int K>
void Solver<D, Kernel, ExecSpace>::evaluate_wall_state(const Neighbors& nbrs, const StepGate<memory_space>& gate,
                                                       const FieldSet<D, memory_space, K>& fields) {
  if (nsolid_ == 0 || model_.wall != WallModel::Dummy) return;
  using Body = DummyWallState<D, Kernel, memory_space, Neighbors, K>;
  for_each_particle(space_, "poresph::dummy_wall_state", *cells_, scene_.traversal,
                    Gated<memory_space, Body>{gate, Body{model_, nbrs, p_, fields, shapes_}});
  ++wall_launches_;
}

template <int D, class Kernel, class ExecSpace>
template <class F>
void Solver<D, Kernel, ExecSpace>::with_neighbors(F&& f) {
  if (scene_.neighbors == NeighborSearch::Verlet)
    f(verlet_.view());
  else
    f(cells_->view());
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::evaluate_wall_state() {
  with_neighbors([this](const auto& nbrs) { evaluate_wall_state(nbrs, StepGate<memory_space>{}, own_field()); });
}

template <int D, class Kernel, class ExecSpace>
template <class Neighbors, int K>
void Solver<D, Kernel, ExecSpace>::evaluate_forces(const Neighbors& nbrs, const StepGate<memory_space>& gate,
                                                   const FieldSet<D, memory_space, K>& fields) {
  evaluate_wall_state(nbrs, gate, fields);
  using WithSolids = DensityMomentum<D, Kernel, memory_space, Neighbors, true, K>;
  using FluidOnly = DensityMomentum<D, Kernel, memory_space, Neighbors, false, K>;
  if (nsolid_ > 0)
    for_each_particle(space_, "poresph::density_momentum", *cells_, scene_.traversal,
                      Gated<memory_space, WithSolids>{gate, WithSolids{model_, nbrs, p_, fields}});
  else
    for_each_particle(space_, "poresph::density_momentum", *cells_, scene_.traversal,
                      Gated<memory_space, FluidOnly>{gate, FluidOnly{model_, nbrs, p_, fields}});
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::evaluate_forces() {
  evaluate_forces(own_field());
}

template <int D, class Kernel, class ExecSpace>
template <int K>
void Solver<D, Kernel, ExecSpace>::evaluate_forces(const FieldSet<D, memory_space, K>& fields) {
  with_neighbors([&](const auto& nbrs) { evaluate_forces(nbrs, StepGate<memory_space>{}, fields); });
}

template <int D, class Kernel, class ExecSpace>
std::size_t Solver<D, Kernel, ExecSpace>::memory_bytes() const {
  return p_.memory_bytes() + cells_->memory_bytes() + verlet_.memory_bytes();
}

template <int D, class Kernel, class ExecSpace>
TimeStepRule Solver<D, Kernel, ExecSpace>::time_step_rule() const {
  const double h = this->h();
  const double nu = scene_.mu / scene_.rho0;
  const double c2 = scene_.c * scene_.c;
  return {h,
          scene_.c,
          scene_.cfl,
          scene_.force_number,
          viscous_number() * h * h / nu,
          scene_.damping_number * std::cbrt(nu * h * h / (c2 * c2))};
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::enqueue_step(double t_stop) {
  using Range = Kokkos::RangePolicy<ExecSpace>;
  const bool moving = scene_.particles == ParticleMotion::Moving;
  Kokkos::parallel_for("poresph::begin_step", Range(space_, 0, 1),
                       BeginStep<memory_space>{state_, time_step_rule(), t_stop, 0.5 * skin_, moving});
  Kokkos::parallel_for("poresph::predict", compat::light_weight(Range(space_, 0, p_.n)),
                       PredictHalfStep<D, memory_space>{p_, model_.box, model_.eos, state_, moving});
  const StepGate<memory_space> gate{state_};
  with_neighbors([&](const auto& nbrs) { evaluate_forces(nbrs, gate, own_field()); });
  Kokkos::parallel_reduce("poresph::correct", compat::light_weight(Range(space_, 0, p_.n)),
                          FinishStep<D, memory_space>{p_, model_.box, model_.eos, state_, moving},
                          StepStatsMax<memory_space>{stats_});
  ++enqueued_;
  // A fluid particle deeper than half a spacing has crossed the first solid layer.
  if (guarded_ && scene_.guard_interval > 0 && enqueued_ % scene_.guard_interval == 0)
    Kokkos::parallel_reduce("poresph::penetration_guard", compat::light_weight(Range(space_, 0, p_.n)),
                            PenetrationCount<D, memory_space>{p_, shapes_, model_.box, -0.5 * scene_.dx, gate},
                            Kokkos::Sum<int, memory_space>(inside_));
  Kokkos::parallel_for("poresph::end_step", Range(space_, 0, 1),
                       EndStep<memory_space>{state_, stats_, inside_, scene_.density_bound, moving});
}

template <int D, class Kernel, class ExecSpace>
long Solver<D, Kernel, ExecSpace>::batch_size(double t_stop) const {
  // Long batches cost nothing on the device but delay progress output and
  // the diagnosis of a failure.
  constexpr double longest = 512;
  const StepState& s = host_state_();
  const double v_max = std::sqrt(s.v2);
  int limiter = 0;
  const double dt = time_step_rule()(v_max, std::sqrt(s.a2), limiter);
  // One spare step for a shrinking dt: a step past t_stop is an empty launch.
  double n = std::ceil((t_stop - s.time) / dt) + 1;
  // Each step drifts by at most dt v_max: stop near the rebuild.
  if (scene_.particles == ParticleMotion::Moving && v_max > 0.0)
    n = std::min(n, std::ceil((0.5 * skin_ - s.drift) / (dt * v_max)) + 1);
  return static_cast<long>(std::max(1.0, std::min(n, longest)));
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::sync() {
  Kokkos::deep_copy(space_, host_state_, state_);
  space_.fence();
  ++syncs_;
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::advance(double t_stop, long max_steps, bool return_at_rebuild) {
  const long start = steps();
  for (;;) {
    const int status = host_state_().status;
    if (status >= NonFinite) fail(static_cast<StepStatus>(status));
    if (status == NeedsRebuild) {
      rebuild_neighbors();
      if (return_at_rebuild) {
        // The host copy catches up with the device's (SkinRestored).
        host_state_().status = Running;
        host_state_().drift = 0.0;
        just_rebuilt_ = true;
        return;
      }
    } else if (time() >= t_stop * (1 - 1e-12)) {
      return;
    }
    just_rebuilt_ = false;
    long n = batch_size(t_stop);
    if (max_steps > 0) {
      if (steps() - start >= max_steps) return;
      n = std::min(n, max_steps - (steps() - start));
    }
    for (long k = 0; k < n; ++k) enqueue_step(t_stop);
    sync();
  }
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::save(Archive& a) const {
  put_view(a, "solver.x", p_.x);
  put_view(a, "solver.v", p_.v);
  put_view(a, "solver.a", p_.a);
  put_view(a, "solver.rho", p_.rho);
  put_view(a, "solver.drho", p_.drho);
  put_view(a, "solver.p", p_.p);
  put_view(a, "solver.inv_rho", p_.inv_rho);
  put_view(a, "solver.p_over_rho2", p_.p_over_rho2);
  put_view(a, "solver.v_start", p_.v_start);
  put_view(a, "solver.rho_start", p_.rho_start);
  put_view(a, "solver.type", p_.type);
  put_view(a, "solver.id", p_.id);
  put_view(a, "solver.owner", p_.owner);
  const StepState& s = host_state_();
  a.reals["solver.step_state"] = {s.time, s.dt, s.v2, s.a2, s.density_deviation, s.drift};
  a.integers["solver.step_state"] = {s.steps, s.limiter, s.status};
  a.integers["solver.counters"] = {rebuilds_, wall_launches_, enqueued_, syncs_};
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::restore(const Archive& a) {
  // The same lattice: each particle (by its creation index) of the same type.
  auto fresh_type = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.type);
  auto fresh_id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.id);
  const auto& type = a.integer_array("solver.type");
  const auto& id = a.integer_array("solver.id");
  if (static_cast<int>(type.size()) != p_.n || id.size() != type.size())
    throw ArchiveError("the checkpoint holds " + std::to_string(type.size()) + " particles, this scene " +
                       std::to_string(p_.n));
  std::vector<int> type_of(p_.n);
  for (int i = 0; i < p_.n; ++i) type_of[fresh_id(i)] = fresh_type(i);
  for (std::size_t i = 0; i < type.size(); ++i)
    if (id[i] < 0 || id[i] >= p_.n || type_of[id[i]] != type[i])
      throw ArchiveError(
          "the checkpoint's solid particles differ from this scene's geometry (an image or grain "
          "file changed?)");
  get_view(a, "solver.x", p_.x);
  get_view(a, "solver.v", p_.v);
  get_view(a, "solver.a", p_.a);
  get_view(a, "solver.rho", p_.rho);
  get_view(a, "solver.drho", p_.drho);
  get_view(a, "solver.p", p_.p);
  get_view(a, "solver.inv_rho", p_.inv_rho);
  get_view(a, "solver.p_over_rho2", p_.p_over_rho2);
  get_view(a, "solver.v_start", p_.v_start);
  get_view(a, "solver.rho_start", p_.rho_start);
  get_view(a, "solver.type", p_.type);
  get_view(a, "solver.id", p_.id);
  get_view(a, "solver.owner", p_.owner);
  rebuild_neighbors();
  const auto& r = a.real_array("solver.step_state");
  const auto& n = a.integer_array("solver.step_state");
  const auto& c = a.integer_array("solver.counters");
  if (r.size() != 6 || n.size() != 3 || c.size() != 4) throw ArchiveError("'solver.step_state' is malformed");
  StepState& s = host_state_();
  s.time = r[0], s.dt = r[1], s.v2 = r[2], s.a2 = r[3], s.density_deviation = r[4], s.drift = r[5];
  s.steps = n[0], s.limiter = static_cast<int>(n[1]), s.status = static_cast<int>(n[2]);
  Kokkos::deep_copy(state_, host_state_);
  rebuilds_ = c[0], wall_launches_ = c[1], enqueued_ = c[2], syncs_ = c[3];
}

template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::step(double dt_cap) {
  advance(dt_cap < 1e300 ? time() + dt_cap : 1e300, 1);
}

// Diagnosis: the worst particle for the failed criterion, with its state and
// nearest solid.
template <int D, class Kernel, class ExecSpace>
void Solver<D, Kernel, ExecSpace>::fail(StepStatus status) const {
  std::string what;
  if (status == NonFinite) {
    what = "non-finite velocity, acceleration or density";
  } else if (status == DensityBound) {
    what = "density deviation " + format_number(host_state_().density_deviation) +
           " exceeds the bound density_bound = " + format_number(scene_.density_bound) +
           sound_speed_hint(scene_, std::sqrt(host_state_().v2), host_state_().density_deviation);
  } else {
    auto inside = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), inside_);
    what = std::to_string(inside()) + " fluid particle(s) inside a solid";
  }
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.v);
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.rho);
  auto type = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.type);
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.id);
  std::vector<Shape<D>> shapes;
  for (const auto& s : scene_.solids) shapes.push_back(make_shape<D>(s));
  auto nearest = [&](int i, int& which) {
    double best = std::numeric_limits<double>::infinity();
    which = -1;
    for (std::size_t s = 0; s < shapes.size(); ++s) {
      const double sd = shapes[s].signed_distance(load<D>(x, i), model_.box);
      if (sd < best) best = sd, which = static_cast<int>(s);
    }
    return best;
  };
  int worst = -1;
  double score = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < p_.n; ++i) {
    if (type(i) != Fluid) continue;
    double s = 0.0;
    int which = -1;
    if (status == NonFinite) {
      s = std::isfinite(rho(i)) && std::isfinite(norm2(load<D>(v, i))) ? 0.0 : 1.0;
    } else if (status == DensityBound) {
      s = std::abs(rho(i) / scene_.rho0 - 1.0);
    } else {
      s = -nearest(i, which);
    }
    if (s > score) score = s, worst = i;
  }
  std::ostringstream msg;
  msg.precision(6);
  msg << "unstable run stopped at step " << steps() << ", t = " << time() << " s, dt = " << last_step().dt
      << " s (limited by " << to_string(last_step().limiter) << "): " << what;
  if (worst >= 0) {
    msg << "; particle " << id(worst) << " (fluid) at (";
    for (int d = 0; d < D; ++d) msg << (d ? ", " : "") << x(worst, d);
    msg << ") m, density " << rho(worst) << " kg/m^3, velocity (";
    for (int d = 0; d < D; ++d) msg << (d ? ", " : "") << v(worst, d);
    msg << ") m/s";
    int which = -1;
    const double sd = nearest(worst, which);
    if (which >= 0) msg << ", nearest solid #" << which << " at signed distance " << sd << " m";
  }
  throw InstabilityError(msg.str());
}

}  // namespace poresph
