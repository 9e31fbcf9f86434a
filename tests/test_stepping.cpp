// Batched stepping on the device: a batch gives bit for bit the trajectory of
// single steps (rebuilds included), lands on its stop time, reads the step
// state back once per batch, stops at the very step a guard trips, and makes
// progress when one step would spend the whole neighbour skin.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "flows.hpp"
#include "solver/solver_impl.hpp"

using namespace poresph;
using namespace poresph::testing;

using Solver2 = Solver<2, WendlandC2<2>>;

TEST(Stepping, BatchMatchesSingleStepsBitwise) {
  for (const Scene& s : {rebuilding_channel_2d(), fixed_grain_2d()}) {
    Solver2 single(s), batched(s);
    const long n = 600;
    for (long k = 0; k < n; ++k) single.step();
    batched.advance(1e300, n);
    std::printf("[stepping] %s particles: %ld steps, %ld rebuilds; read-backs %ld single, %ld batched\n",
                to_string(s.particles), n, batched.rebuilds(), single.syncs(), batched.syncs());
    expect_same_state(single, batched);
    EXPECT_GE(single.syncs(), n);
    // One per batch of at most 512 steps, plus two around each rebuild.
    EXPECT_LE(batched.syncs(), (n + 511) / 512 + 2 * batched.rebuilds());
    if (s.particles == ParticleMotion::Moving) {
      EXPECT_GT(batched.rebuilds(), 3);
    }
  }
}

TEST(Stepping, AdvanceLandsOnStopTime) {
  Solver2 solver(fixed_grain_2d());
  solver.step();
  const double limited_dt = solver.last_step().dt;
  const DtLimiter limiter = solver.last_step().limiter;
  const double t_stop = 250.5 * limited_dt;
  solver.advance(t_stop);
  EXPECT_NEAR(solver.time(), t_stop, 1e-12 * t_stop);
  // The last step is clipped to land on t_stop; it reports the limit that
  // bound the steps before it, not the clip.
  EXPECT_LT(solver.last_step().dt, limited_dt);
  EXPECT_EQ(solver.last_step().limiter, limiter);
  std::printf("[stepping] %ld steps to t = %.6g s in %ld read-backs\n", solver.steps(), t_stop, solver.syncs());
  // The constructor's state, the first step, then one batch and at most a
  // second for a step lost to a shrinking dt.
  EXPECT_LE(solver.syncs(), 3);
  const long steps = solver.steps();
  solver.advance(t_stop);  // already there: nothing to do
  EXPECT_EQ(solver.steps(), steps);
}

TEST(Stepping, GuardStopsInsideABatchAtTheFailingStep) {
  // The density deviation of a grain driven from rest, step by step.
  Scene s = fixed_grain_2d();
  Solver2 probe(s);
  std::vector<double> deviation;
  for (int k = 0; k < 300; ++k) {
    probe.step();
    deviation.push_back(probe.last_step().density_deviation);
  }
  s.density_bound = 0.5 * *std::max_element(deviation.begin(), deviation.end());
  const long failing = 1 +
                       std::find_if(deviation.begin(), deviation.end(), [&](double d) { return d > s.density_bound; }) -
                       deviation.begin();
  ASSERT_GT(failing, 5);
  Solver2 batched(s);
  try {
    batched.advance(1e300, 300);
    FAIL() << "the density bound " << s.density_bound << " went unnoticed";
  } catch (const InstabilityError& e) {
    const std::string what = e.what();
    std::printf("[stepping] %s\n", what.c_str());
    EXPECT_NE(what.find("stopped at step " + std::to_string(failing) + ","), std::string::npos);
    EXPECT_NE(what.find("exceeds the bound density_bound"), std::string::npos);
  }
  EXPECT_EQ(batched.steps(), failing);
  EXPECT_LE(batched.syncs(), 2);
}

TEST(Stepping, StepLongerThanTheSkinIsCapped) {
  // A skin so thin that every step of the moving channel would spend it: the
  // step is capped at the skin and the lists are rebuilt each step, where a
  // step the fresh lists cannot take used to make advance() rebuild forever.
  Scene s = rebuilding_channel_2d();
  s.skin = 1e-6;
  Solver2 solver(s);
  const long n = 20;
  solver.advance(1e300, n);
  std::printf("[stepping] skin 1e-6 of the support: %ld steps, %ld rebuilds, dt %.3g s (%s)\n", solver.steps(),
              solver.rebuilds(), solver.last_step().dt, to_string(solver.last_step().limiter));
  EXPECT_EQ(solver.steps(), n);
  EXPECT_EQ(solver.last_step().limiter, DtLimiter::Skin);
  EXPECT_GE(solver.rebuilds(), n - 2);
}
