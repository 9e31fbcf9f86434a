#include "analysis/steady_state.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace poresph {

ExponentialFit fit_exponential(const std::vector<double>& t, const std::vector<double>& u) {
  ExponentialFit best;
  const int n = static_cast<int>(t.size());
  if (n < 6) return best;
  const double span = t.back() - t.front();
  if (!(span > 0)) return best;
  double best_rss = 1e300;
  // tau from span/50 to 5 span, geometric steps of 2 %.
  for (double tau = span / 50; tau < 5 * span; tau *= 1.02) {
    Eigen::MatrixXd A(n, 2);
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) {
      A(i, 0) = 1.0;
      A(i, 1) = -std::exp(-(t[i] - t.back()) / tau);  // scaled at the last sample: well conditioned
      b(i) = u[i];
    }
    const Eigen::Vector2d x = A.colPivHouseholderQr().solve(b);
    const double rss = (A * x - b).squaredNorm();
    if (rss < best_rss) {
      best_rss = rss;
      const Eigen::Matrix2d cov = (A.transpose() * A).inverse() * (rss / std::max(1, n - 3));
      best.valid = true;
      best.u_inf = x(0);
      best.amplitude = x(1) * std::exp(t.back() / tau);
      best.tau = tau;
      best.sigma = std::sqrt(std::max(0.0, cov(0, 0)));
    }
  }
  return best;
}

void SteadyState::add(double t, double u) {
  t_.push_back(t);
  u_.push_back(u);
}

double SteadyState::mean_between(double t0, double t1) const {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < t_.size(); ++i)
    if (t_[i] > t0 && t_[i] <= t1) sum += u_[i], ++n;
  return n ? sum / n : 0.0;
}

double SteadyState::window_mean() const { return t_.empty() ? 0.0 : mean_between(t_.back() - window_, t_.back()); }

bool SteadyState::plain_converged() const {
  if (t_.empty() || t_.back() < 2 * window_) return false;
  const double now = t_.back();
  const double recent = mean_between(now - window_, now), before = mean_between(now - 2 * window_, now - window_);
  return recent != 0.0 && std::abs(recent - before) < tol_ * std::abs(recent);
}

const ExponentialFit& SteadyState::refit() {
  // Fit the samples of the last four windows, skipping the start-up (t = 0).
  std::vector<double> t, u;
  for (std::size_t i = 0; i < t_.size(); ++i)
    if (t_[i] > 0 && t_[i] >= t_.back() - 4 * window_) t.push_back(t_[i]), u.push_back(u_[i]);
  fit_ = fit_exponential(t, u);
  if (adaptive_ && fit_.valid) window_ = std::max(window_, fit_.tau);
  const double scale = std::abs(fit_.u_inf);
  // Extrapolate only once a full time constant has been seen.
  fit_converged_ = fit_.valid && scale > 0 && fit_.sigma < tol_ * scale &&
                   std::abs(fit_.u_inf - previous_u_inf_) < tol_ * scale && t_.back() >= 2 * window_ &&
                   t_.back() >= fit_.tau;
  previous_u_inf_ = fit_.u_inf;
  return fit_;
}

void SteadyState::save(Archive& a, const std::string& prefix) const {
  a.reals[prefix + ".t"] = t_;
  a.reals[prefix + ".u"] = u_;
  a.reals[prefix + ".state"] = {window_, previous_u_inf_, fit_.u_inf, fit_.amplitude, fit_.tau, fit_.sigma};
  a.integers[prefix + ".flags"] = {fit_.valid, fit_converged_};
}

void SteadyState::restore(const Archive& a, const std::string& prefix) {
  t_ = a.real_array(prefix + ".t");
  u_ = a.real_array(prefix + ".u");
  const auto& s = a.real_array(prefix + ".state");
  const auto& f = a.integer_array(prefix + ".flags");
  if (s.size() != 6 || f.size() != 2 || t_.size() != u_.size()) throw ArchiveError("'" + prefix + ".*' is malformed");
  window_ = s[0], previous_u_inf_ = s[1];
  fit_.u_inf = s[2], fit_.amplitude = s[3], fit_.tau = s[4], fit_.sigma = s[5];
  fit_.valid = f[0] != 0, fit_converged_ = f[1] != 0;
}

}  // namespace poresph
