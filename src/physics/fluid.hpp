#pragma once
// The fluid models as small device structs, kept apart from the loops.
#include "core/options.hpp"
#include "core/vec.hpp"

namespace poresph {

// Tait equation of state (paper eq 5), gamma = 7, with P0 = rho0 c^2 / gamma so
// that c is the sound speed at rho0 (the paper's eq 7 is garbled in print).
struct TaitEOS {
  double rho0, p0, inv_rho0;
  TaitEOS(double rho0_, double c) : rho0(rho0_), p0(rho0_ * c * c / 7.0), inv_rho0(1.0 / rho0_) {}
  KOKKOS_INLINE_FUNCTION double pressure(double rho) const {
    const double s = rho * inv_rho0;
    const double s2 = s * s;
    return p0 * (s2 * s2 * s2 * s - 1.0);
  }
  KOKKOS_INLINE_FUNCTION double density(double p) const {
    const double s = p / p0 + 1.0;
    return s > 0.0 ? rho0 * compat::pow(s, 1.0 / 7.0) : 0.0;
  }
};

// Viscous acceleration on a from b, for a uniform dynamic viscosity mu.
//  Cleary (paper eq 6): m_b xi 4 mu_a mu_b / (rho_a rho_b (mu_a + mu_b))
//                       (v_ab . r_ab) / (r_ab^2 + eta^2) grad_a W_ab.
//    Its continuum limit is xi / (d + 2) (mu / rho) [lap v + 2 grad div v]
//    (docs/method.md), so xi = d + 2 gives the viscous Laplacian.
//  Morris (1997): m_b (mu_a + mu_b) / (rho_a rho_b) v_ab r_ab . grad_a W_ab / (r_ab^2 + eta^2).
// With one fluid mu_a = mu_b = mu, so no per-pair viscosity average is formed.
template <int D>
struct Viscosity {
  ViscosityForm form;
  double coeff;  // Cleary: 2 xi mu; Morris: 2 mu
  double eta2;   // eta^2 [m^2]
  KOKKOS_FORCEINLINE_FUNCTION Vec<D> accel(double m_b, double inv_rho_a, double inv_rho_b, const Vec<D>& v_ab,
                                           const Vec<D>& r_ab, double r2, double grad_factor) const {
    const double s = m_b * coeff * inv_rho_a * inv_rho_b / (r2 + eta2) * grad_factor;
    if (form == ViscosityForm::Cleary) return (s * dot(v_ab, r_ab)) * r_ab;
    return (s * r2) * v_ab;
  }
};

// The paper's boundary force: a Lennard-Jones-type repulsion along the line
// of centres (Monaghan 1994), f = D [(r0/r)^12 - (r0/r)^4] r_ab / r^2 for r < r0,
// per unit mass of the fluid particle.
template <int D>
struct RepulsiveWall {
  double strength;  // D [m^2/s^2]
  double r0;        // cut-off, the particle spacing [m]
  KOKKOS_FORCEINLINE_FUNCTION Vec<D> accel(const Vec<D>& r_ab, double r2) const {
    if (r2 >= r0 * r0) return Vec<D>::zero();
    const double s2 = r0 * r0 / r2;
    const double s4 = s2 * s2;
    const double s12 = s4 * s4 * s4;
    return (strength * (s12 - s4) / r2) * r_ab;
  }
};

}  // namespace poresph
