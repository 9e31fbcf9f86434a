#pragma once
// What the steady solver (solver/steady_solver.hpp) measures of one iterate:
// a plain record, for the reports that need no Kokkos, the error estimate of
// U_s and the stall rule.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

namespace poresph {

struct SteadyIteration {
  long iteration = 0;
  long evaluations = 0;              // force evaluations so far
  double relative_residual = 0.0;    // rms |R(x_k)| over the fluid / |body force|
  double momentum_residual = 0.0;    // rms |a| / |body force|
  double continuity_residual = 0.0;  // rms c' |drho| / rho0 / |body force| = rms c' |div v| / |body force|
  double superficial = 0.0;          // U_s of x_k along the forcing [m/s]
  double error_estimate = 0.0;       // estimated |U_s(x_k) - U_s(exact)| [m/s]
  bool finite = true;
};

// One iterate's U_s [m/s] and relative residual, and its window estimate.
struct SteadySample {
  double superficial, residual, estimate;
};

// The iterates' U_s and residuals, and the estimated error of U_s [m/s].
// push(u, r) appends iterate k (U_s = u, relative residual r) and returns
// the estimate: over a window of W iterations, the change of U_s across it
// continued geometrically at the residual's rate across it,
// rho = r_k / r_{k-W}, so |U_k - U_{k-W}| rho / (1 - rho), and at least the
// largest swing of U_s within it (Krylov iterates are not monotone);
// reported as the largest such value over the last W iterations, since one
// window's rate can be far off, and at least half the largest swing of U_s
// over the last half of the iterations: U_s can approach its limit in an
// oscillation far slower than W, whose turning points the window alone
// reads as converged (docs/steady-solver.md). Infinite before 2 W
// iterations; zero once r is at round-off. The last half's extremes are
// kept in monotone queues, so a push costs O(W), not O(k).
class SteadyHistory {
 public:
  explicit SteadyHistory(std::size_t window) : window_(window) {}

  double push(double u, double r) {
    const std::vector<SteadySample>& h = samples_;
    const double inf = std::numeric_limits<double>::infinity();
    double own = inf;
    if (h.size() >= window_) {
      const SteadySample& then = h[h.size() - window_];
      const double rho = r / then.residual;
      if (rho < 1.0) {
        own = std::abs(u - then.superficial) * rho / (1.0 - rho);
        for (std::size_t j = h.size() - window_; j < h.size(); ++j) own = std::max(own, std::abs(h[j].superficial - u));
      }
    }
    append({u, r, own});
    if (r < 1e-12) return 0.0;
    if (h.size() < 2 * window_) return inf;
    double estimate = 0.0;
    for (std::size_t j = h.size() - window_; j < h.size(); ++j) estimate = std::max(estimate, h[j].estimate);
    const double high = h[high_.front()].superficial, low = h[low_.front()].superficial;
    return std::max(estimate, 0.5 * std::max(high - u, u - low));
  }

  const std::vector<SteadySample>& samples() const { return samples_; }
  // Replaces the history by saved samples (a restart).
  void restore(const std::vector<SteadySample>& s) {
    samples_.clear();
    high_.clear();
    low_.clear();
    for (const SteadySample& x : s) append(x);
  }

 private:
  // Appends x and keeps, for the last half [n/2, n) of the n samples, the
  // indices of U_s's decreasing maxima (high_) and increasing minima (low_).
  void append(const SteadySample& x) {
    samples_.push_back(x);
    const std::size_t n = samples_.size();
    while (!high_.empty() && samples_[high_.back()].superficial <= x.superficial) high_.pop_back();
    while (!low_.empty() && samples_[low_.back()].superficial >= x.superficial) low_.pop_back();
    high_.push_back(n - 1);
    low_.push_back(n - 1);
    while (high_.front() < n / 2) high_.pop_front();
    while (low_.front() < n / 2) low_.pop_front();
  }

  std::size_t window_;
  std::vector<SteadySample> samples_;
  std::deque<std::size_t> high_, low_;
};

// The stall rule (run.stop_on_stall): after k >= stall_min_iterations
// relative residuals r_0 .. r_{k-1}, checked every stall_check_interval,
// the smallest of the last k/2 is above stall_ratio times the smallest
// before them (the ratio measured on converged and stalled runs:
// docs/steady-solver.md).
constexpr long stall_min_iterations = 2000;
constexpr long stall_check_interval = 100;
constexpr double stall_ratio = 0.9;

inline bool residual_stalled(const std::vector<double>& r) {
  const long k = long(r.size());
  if (k < stall_min_iterations || k % stall_check_interval != 0) return false;
  const auto half = r.begin() + k / 2;
  return *std::min_element(half, r.end()) > stall_ratio * *std::min_element(r.begin(), half);
}

}  // namespace poresph
