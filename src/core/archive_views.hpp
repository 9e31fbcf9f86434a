#pragma once
// Kokkos Views in and out of an Archive: rank 1 or 2, flattened in index
// order, floating-point values as reals and the others as integers.
#include <Kokkos_Core.hpp>
#include <type_traits>

#include "core/archive.hpp"

namespace poresph {

namespace detail {

template <class H>
auto& element(const H& h, std::size_t i, std::size_t j) {
  if constexpr (H::rank > 1)
    return h(i, j);
  else
    return (void)j, h(i);
}

template <class Values, class View>
void copy_into(const std::string& name, const Values& in, const View& v) {
  using T = typename View::non_const_value_type;
  auto h = Kokkos::create_mirror_view(v);
  const std::size_t cols = View::rank > 1 ? h.extent(1) : 1;
  if (in.size() != h.extent(0) * cols)
    throw ArchiveError("'" + name + "' holds " + std::to_string(in.size()) + " values, this run has " +
                       std::to_string(h.extent(0) * cols));
  for (std::size_t i = 0; i < h.extent(0); ++i)
    for (std::size_t j = 0; j < cols; ++j) element(h, i, j) = static_cast<T>(in[i * cols + j]);
  Kokkos::deep_copy(v, h);
}

}  // namespace detail

template <class View>
void put_view(Archive& a, const std::string& name, const View& v) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  using T = typename View::non_const_value_type;
  const std::size_t cols = View::rank > 1 ? h.extent(1) : 1;
  auto fill = [&](auto& out) {
    out.clear();
    out.reserve(h.extent(0) * cols);
    for (std::size_t i = 0; i < h.extent(0); ++i)
      for (std::size_t j = 0; j < cols; ++j) out.push_back(detail::element(h, i, j));
  };
  if constexpr (std::is_floating_point<T>::value)
    fill(a.reals[name]);
  else
    fill(a.integers[name]);
}

template <class View>
void get_view(const Archive& a, const std::string& name, const View& v) {
  using T = typename View::non_const_value_type;
  if constexpr (std::is_floating_point<T>::value)
    detail::copy_into(name, a.real_array(name), v);
  else
    detail::copy_into(name, a.integer_array(name), v);
}

}  // namespace poresph
