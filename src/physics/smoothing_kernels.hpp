#pragma once
// Smoothing kernels W(r, h) in 2D and 3D. Each provides
//   value(r)       = W(r)
//   grad_factor(r) = (dW/dr) / r, so that grad_a W_ab = r_ab * grad_factor(|r_ab|)
// and is written as a polynomial in q = r/h, so grad_factor has no 1/r
// singularity. Normalisations from Monaghan (2005) and Dehnen & Aly (2012).
#include "core/compat.hpp"
#include "core/options.hpp"

namespace poresph {

template <int D>
KOKKOS_INLINE_FUNCTION double hpow(double h) {
  return D == 2 ? h * h : h * h * h;
}

// Cubic B-spline (Monaghan & Lattanzio 1985), support 2h: the paper's C2 spline.
template <int D>
struct CubicSpline {
  static constexpr double support_ratio = kernel_support_ratio(KernelType::CubicSpline);
  double h, inv_h, w_norm, f_norm;
  explicit CubicSpline(double h_) : h(h_), inv_h(1.0 / h_) {
    const double sigma = D == 2 ? 10.0 / (7.0 * compat::pi) : 1.0 / compat::pi;
    w_norm = sigma / hpow<D>(h);
    f_norm = w_norm / (h * h);
  }
  KOKKOS_INLINE_FUNCTION double value(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return w_norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return w_norm * 0.25 * t * t * t;
    }
    return 0.0;
  }
  KOKKOS_FORCEINLINE_FUNCTION double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return f_norm * (-3.0 + 2.25 * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -f_norm * 0.75 * t * t / q;
    }
    return 0.0;
  }
};

// Wendland C2 (Wendland 1995) in the support-2h convention.
template <int D>
struct WendlandC2 {
  static constexpr double support_ratio = kernel_support_ratio(KernelType::WendlandC2);
  double h, inv_h, w_norm, f_norm;
  explicit WendlandC2(double h_) : h(h_), inv_h(1.0 / h_) {
    const double sigma = D == 2 ? 7.0 / (4.0 * compat::pi) : 21.0 / (16.0 * compat::pi);
    w_norm = sigma / hpow<D>(h);
    f_norm = w_norm / (h * h);
  }
  KOKKOS_INLINE_FUNCTION double value(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return w_norm * t * t * t * t * (2.0 * q + 1.0);
  }
  KOKKOS_FORCEINLINE_FUNCTION double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * f_norm * t * t * t;
  }
};

// Quintic spline (Morris 1997), support 3h.
template <int D>
struct Quintic {
  static constexpr double support_ratio = kernel_support_ratio(KernelType::Quintic);
  double h, inv_h, w_norm, f_norm;
  explicit Quintic(double h_) : h(h_), inv_h(1.0 / h_) {
    const double sigma = D == 2 ? 7.0 / (478.0 * compat::pi) : 1.0 / (120.0 * compat::pi);
    w_norm = sigma / hpow<D>(h);
    f_norm = w_norm / (h * h);
  }
  KOKKOS_INLINE_FUNCTION static double p5(double t) { return t > 0.0 ? t * t * t * t * t : 0.0; }
  KOKKOS_INLINE_FUNCTION static double p4(double t) { return t > 0.0 ? t * t * t * t : 0.0; }
  KOKKOS_INLINE_FUNCTION double value(double r) const {
    const double q = r * inv_h;
    return w_norm * (p5(3.0 - q) - 6.0 * p5(2.0 - q) + 15.0 * p5(1.0 - q));
  }
  KOKKOS_FORCEINLINE_FUNCTION double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 3.0) return 0.0;
    // For q < 1 the bracket vanishes at q = 0 like q; expand to avoid 0/0.
    if (q < 1.0) return f_norm * (-120.0 + 120.0 * q * q - 50.0 * q * q * q);
    return f_norm * (-5.0 * p4(3.0 - q) + 30.0 * p4(2.0 - q)) / q;
  }
};

}  // namespace poresph
