#pragma once
// Steady-state detection on a sampled signal u(t) (the superficial velocity
// along the forcing).
//  * plain: the means of u over the last two windows differ by less than tol
//    (relative), so acoustic ripple averages out;
//  * fit: u(t) = u_inf - A exp(-t / tau) fitted to the samples of the last
//    `span` seconds (tau scanned, u_inf and A by linear least squares); it is
//    converged when the standard error of u_inf and its change between
//    successive fits are both below tol |u_inf|, so a run can stop before the
//    transient has died out.
#include <string>
#include <vector>

#include "core/archive.hpp"

namespace poresph {

struct ExponentialFit {
  bool valid = false;
  double u_inf = 0.0, amplitude = 0.0, tau = 0.0;  // [m/s], [m/s], [s]
  double sigma = 0.0;                              // standard error of u_inf [m/s]
};

class SteadyState {
 public:
  // adaptive: the window grows to the fitted time constant tau once a fit is
  // valid, so it follows the transient rather than the run's end time.
  SteadyState(double tolerance, double window, bool adaptive = false)
      : tol_(tolerance), window_(window), adaptive_(adaptive) {}
  double window() const { return window_; }
  void add(double t, double u);
  bool plain_converged() const;
  // Refits on the current samples; converged() then tells whether to stop.
  const ExponentialFit& refit();
  bool fit_converged() const { return fit_converged_; }
  const ExponentialFit& fit() const { return fit_; }
  // The mean over the last window (the plain estimate of the steady value).
  double window_mean() const;
  // Its samples, window and fit, for a checkpoint ("<prefix>.*").
  void save(Archive& a, const std::string& prefix) const;
  void restore(const Archive& a, const std::string& prefix);

 private:
  double mean_between(double t0, double t1) const;
  double tol_, window_;
  bool adaptive_;
  std::vector<double> t_, u_;
  ExponentialFit fit_;
  double previous_u_inf_ = 0.0;
  bool fit_converged_ = false;
};

// Fits u = u_inf - A exp(-t / tau) to (t, u); exposed for tests.
ExponentialFit fit_exponential(const std::vector<double>& t, const std::vector<double>& u);

}  // namespace poresph
