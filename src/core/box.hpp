#pragma once
// The periodic simulation cell [0, L_0) x ... x [0, L_{D-1}), periodic in every
// direction, of arbitrary (non-cubic) extents.
#include "core/vec.hpp"

namespace poresph {

template <int D>
struct PeriodicBox {
  Vec<D> length;

  // Maps any coordinate, however far outside, into [0, L).
  KOKKOS_INLINE_FUNCTION Vec<D> wrap(Vec<D> x) const {
    for (int d = 0; d < D; ++d) {
      const double L = length[d];
      x[d] -= L * compat::floor(x[d] / L);
      if (x[d] >= L) x[d] -= L;  // x just below 0 can round up to L
    }
    return x;
  }

  // Minimum-image separation a - b for positions already inside the box.
  KOKKOS_FORCEINLINE_FUNCTION Vec<D> separation(const Vec<D>& a, const Vec<D>& b) const {
    Vec<D> r;
    for (int d = 0; d < D; ++d) {
      const double L = length[d];
      double s = a[d] - b[d];
      if (s > 0.5 * L)
        s -= L;
      else if (s < -0.5 * L)
        s += L;
      r[d] = s;
    }
    return r;
  }

  KOKKOS_INLINE_FUNCTION double volume() const {
    double v = 1.0;
    for (int d = 0; d < D; ++d) v *= length[d];
    return v;
  }
};

}  // namespace poresph
