#pragma once
// A small fixed-size vector usable in device code (no std:: dependencies).
// Everything is forced inline: it sits in the pair loops, where GCC's
// inlining budget otherwise leaves some of it as calls.
#include "core/compat.hpp"

namespace poresph {

template <int D>
struct Vec {
  double c[D];

  KOKKOS_FORCEINLINE_FUNCTION double& operator[](int i) { return c[i]; }
  KOKKOS_FORCEINLINE_FUNCTION const double& operator[](int i) const { return c[i]; }

  KOKKOS_FORCEINLINE_FUNCTION static Vec zero() {
    Vec v;
    for (int d = 0; d < D; ++d) v.c[d] = 0.0;
    return v;
  }
  KOKKOS_FORCEINLINE_FUNCTION Vec& operator+=(const Vec& o) {
    for (int d = 0; d < D; ++d) c[d] += o.c[d];
    return *this;
  }
  KOKKOS_FORCEINLINE_FUNCTION Vec& operator-=(const Vec& o) {
    for (int d = 0; d < D; ++d) c[d] -= o.c[d];
    return *this;
  }
  KOKKOS_FORCEINLINE_FUNCTION Vec& operator*=(double s) {
    for (int d = 0; d < D; ++d) c[d] *= s;
    return *this;
  }
};

template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator+(Vec<D> a, const Vec<D>& b) {
  return a += b;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator-(Vec<D> a, const Vec<D>& b) {
  return a -= b;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> operator*(double s, Vec<D> a) {
  return a *= s;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int d = 0; d < D; ++d) s += a.c[d] * b.c[d];
  return s;
}
template <int D>
KOKKOS_FORCEINLINE_FUNCTION double norm2(const Vec<D>& a) {
  return dot(a, a);
}

// Row i of an (n x D) View as a Vec, and back.
template <int D, class View>
KOKKOS_FORCEINLINE_FUNCTION Vec<D> load(const View& view, int i) {
  Vec<D> r;
  for (int d = 0; d < D; ++d) r[d] = view(i, d);
  return r;
}
template <int D, class View>
KOKKOS_FORCEINLINE_FUNCTION void store(const View& view, int i, const Vec<D>& r) {
  for (int d = 0; d < D; ++d) view(i, d) = r[d];
}

}  // namespace poresph
