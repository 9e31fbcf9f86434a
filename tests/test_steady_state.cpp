// Steady-state detection and the exponential extrapolation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "analysis/steady_state.hpp"
#include "solver/steady_iteration.hpp"

using namespace poresph;

TEST(SteadyState, FitRecoversExponentialApproach) {
  std::vector<double> t, u;
  for (int i = 1; i <= 40; ++i) t.push_back(0.01 * i), u.push_back(0.1 - 0.07 * std::exp(-t.back() / 0.05));
  const ExponentialFit f = fit_exponential(t, u);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.u_inf, 0.1, 1e-4);
  EXPECT_NEAR(f.tau, 0.05, 0.002);
  EXPECT_NEAR(f.amplitude, 0.07, 0.005);
}

TEST(SteadyState, FitStopsEarlierThanPlainAtEqualError) {
  // u approaches 0.1 with tau = 0.05 s under 0.3 % ripple; tolerance 0.5 %.
  std::mt19937 gen(3);
  std::normal_distribution<double> ripple(0.0, 3e-4);
  SteadyState plain(5e-3, 0.05), fitted(5e-3, 0.05);
  double t_plain = -1, t_fit = -1, est_plain = 0, est_fit = 0;
  for (int i = 0; i <= 2000 && (t_plain < 0 || t_fit < 0); ++i) {
    const double t = 0.002 * i, u = 0.1 - 0.08 * std::exp(-t / 0.05) + ripple(gen);
    plain.add(t, u);
    fitted.add(t, u);
    if (t_plain < 0 && plain.plain_converged()) t_plain = t, est_plain = plain.window_mean();
    if (t_fit < 0 && i % 5 == 0 && fitted.refit().valid && fitted.fit_converged())
      t_fit = t, est_fit = fitted.fit().u_inf;
  }
  std::printf(
      "[steady state] plain: stop at t = %.3f s, estimate error %+.2f %%; fit: stop at t = %.3f s, error %+.2f %%\n",
      t_plain, 100 * (est_plain / 0.1 - 1), t_fit, 100 * (est_fit / 0.1 - 1));
  ASSERT_GT(t_plain, 0);
  ASSERT_GT(t_fit, 0);
  EXPECT_LT(t_fit, t_plain);
  EXPECT_LT(std::abs(est_fit / 0.1 - 1), 0.01);
  EXPECT_LT(std::abs(est_plain / 0.1 - 1), 0.01);
}

TEST(SteadyState, AdaptiveWindowFollowsTheTransient) {
  // An initial window ten times shorter than tau = 0.05 s: the adaptive
  // window grows to the fitted tau, and the run stops with a good estimate.
  SteadyState s(2e-3, 0.005, true);
  double t_stop = -1, estimate = 0;
  for (int i = 0; i <= 5000 && t_stop < 0; ++i) {
    const double t = 0.001 * i, u = 0.1 - 0.08 * std::exp(-t / 0.05);
    s.add(t, u);
    if (i % 5 == 0 && s.refit().valid && s.fit_converged()) t_stop = t, estimate = s.fit().u_inf;
  }
  std::printf("[steady state] adaptive window %.4f s (tau 0.05 s): stop at t = %.3f s, estimate error %+.3f %%\n",
              s.window(), t_stop, 100 * (estimate / 0.1 - 1));
  ASSERT_GT(t_stop, 0);
  EXPECT_GT(s.window(), 0.04);
  EXPECT_LT(s.window(), 0.06);
  EXPECT_LT(std::abs(estimate / 0.1 - 1), 2e-3);
}

TEST(SteadySolverStall, ConvergingHistoriesDoNotStall) {
  // Geometric decay, one ten times slower, and a decay with a 1500-iteration
  // plateau in it (Anderson's histories have such): never stalled.
  std::vector<double> fast, slow, plateau;
  for (long k = 0; k < 20000; ++k) {
    fast.push_back(std::pow(0.999, k));
    slow.push_back(std::pow(0.5, k / 5000.0));
    plateau.push_back(k < 2000 ? std::pow(0.999, k) : k < 3500 ? std::pow(0.999, 2000) : std::pow(0.999, k - 1500));
    EXPECT_FALSE(residual_stalled(fast)) << k;
    EXPECT_FALSE(residual_stalled(slow)) << k;
    EXPECT_FALSE(residual_stalled(plateau)) << k;
  }
}

TEST(SteadySolverStall, FlatResidualStallsAtTheFirstCheck) {
  // A residual that falls to 5e-3 in 300 iterations and then wanders by 10 %
  // around it (the continued pairing in a 3D gap, docs/walls.md).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(0.95, 1.05);
  std::vector<double> r;
  long stalled_at = -1;
  for (long k = 0; k < 20000 && stalled_at < 0; ++k) {
    r.push_back(std::max(std::pow(0.98, k), 5e-3) * noise(rng));
    if (residual_stalled(r)) stalled_at = k + 1;
  }
  EXPECT_EQ(stalled_at, stall_min_iterations);
}

// The steady solver's stop (estimate below half the tolerance) on synthetic
// histories: the first iterate at which it stops, and its actual error.
struct EstimateStop {
  long k = -1;
  double error = 0, estimate = 0;
};
template <class History>
EstimateStop stop_of(History history, double tolerance) {
  SteadyHistory h(32);
  for (long k = 0; k < 20000; ++k) {
    const auto [u, r] = history(double(k));
    const double e = h.push(u, r);
    if (e < 0.5 * tolerance * std::abs(u)) return {k, std::abs(u - 1.0), e};
  }
  return {};
}

TEST(SteadySolverEstimate, QueuesMatchAFullScanAcrossARestart) {
  // The last half's extremes from the monotone queues against a scan of the
  // whole history, on a slow damped oscillation of U_s with noise and repeated
  // values, and after restoring the samples into a fresh history halfway.
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> step(-3, 3);
  const std::size_t w = 8;
  SteadyHistory h(w);
  std::vector<SteadySample> scan;
  long swing_decided = 0;
  for (long k = 0; k < 800; ++k) {
    const double u =
        1.0 + 1e-3 * std::round(50 * std::exp(-double(k) / 400) * std::sin(2 * M_PI * double(k) / 300) + step(rng));
    const double r = std::exp(-0.03 * double(k)) * (1.0 + 0.01 * step(rng));
    if (k == 400) {
      SteadyHistory fresh(w);
      fresh.restore(h.samples());
      h = fresh;
    }
    const double e = h.push(u, r);
    double own = std::numeric_limits<double>::infinity();
    if (scan.size() >= w && r / scan[scan.size() - w].residual < 1.0) {
      const double rho = r / scan[scan.size() - w].residual;
      own = std::abs(u - scan[scan.size() - w].superficial) * rho / (1.0 - rho);
      for (std::size_t j = scan.size() - w; j < scan.size(); ++j)
        own = std::max(own, std::abs(scan[j].superficial - u));
    }
    scan.push_back({u, r, own});
    if (scan.size() < 2 * w) {
      ASSERT_TRUE(std::isinf(e)) << k;
      continue;
    }
    double window_part = 0.0;
    for (std::size_t j = scan.size() - w; j < scan.size(); ++j) window_part = std::max(window_part, scan[j].estimate);
    double expected = window_part;
    for (std::size_t j = scan.size() / 2; j < scan.size(); ++j)
      expected = std::max(expected, 0.5 * std::abs(scan[j].superficial - u));
    ASSERT_EQ(e, expected) << k;
    swing_decided += expected > window_part;
  }
  EXPECT_GT(swing_decided, 100);  // the half-history swing is tested, not only the window
}

TEST(SteadySolverEstimate, SlowOscillationOfUsIsWaitedOut) {
  // U_s = 1 swinging about its limit with a period of 700 iterations, 22
  // windows, while the residual falls at the swing's rate with a faster
  // ripple: the window alone reads a turning point as converged (it stopped
  // at k = 2473, 4.8e-3 off, with a tolerance of 2e-3).
  const EstimateStop s = stop_of(
      [](double k) {
        return std::pair{1.0 + 0.3 * std::exp(-k / 600) * std::cos(2 * M_PI * k / 700),
                         std::exp(-k / 600) * (1 + 0.3 * std::cos(2 * M_PI * k / 97))};
      },
      2e-3);
  std::printf("[steady estimate] oscillation: stop at %ld, error %.2e, estimate %.2e\n", s.k, s.error, s.estimate);
  ASSERT_GT(s.k, 0);
  EXPECT_LT(s.error, 2e-3);
}

TEST(SteadySolverEstimate, GeometricApproachStopsWithinTwiceTheIdealCount) {
  // U_s = 1 - 0.2 q^k at the residual's rate q: the error is first below half
  // the tolerance at k = 528, and the half-history swing holds the stop until
  // the error at k / 2 is about that.
  const double q = 0.99;
  const EstimateStop s = stop_of([q](double k) { return std::pair{1.0 - 0.2 * std::pow(q, k), std::pow(q, k)}; }, 2e-3);
  std::printf("[steady estimate] geometric: stop at %ld, error %.2e, estimate %.2e\n", s.k, s.error, s.estimate);
  ASSERT_GT(s.k, 0);
  EXPECT_LT(s.error, 1e-3);
  EXPECT_GE(s.estimate, s.error);
  EXPECT_LT(s.k, 2 * 528);
}
