// Cell-list neighbour search against an O(N^2) minimum-image search, particle
// reordering, and periodic wrapping.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <tuple>

#include "core/config.hpp"
#include "core/particles.hpp"
#include "neighbors/traversal.hpp"
#include "neighbors/verlet_list.hpp"

using namespace poresph;

namespace {

using Pair = std::tuple<int, int, double>;

template <int D>
std::set<Pair> brute_force(const std::vector<Vec<D>>& x, const PeriodicBox<D>& box, double r) {
  std::set<Pair> pairs;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (i == j) continue;
      const double r2 = norm2(box.separation(x[i], x[j]));
      if (r2 < r * r) pairs.emplace(int(i), int(j), r2);
    }
  return pairs;
}

template <int D>
Kokkos::View<double* [D], MemorySpace> device_positions(const std::vector<Vec<D>>& xs) {
  Kokkos::View<double* [D], MemorySpace> x("x", xs.size());
  auto xh = Kokkos::create_mirror_view(x);
  for (std::size_t i = 0; i < xs.size(); ++i)
    for (int d = 0; d < D; ++d) xh(i, d) = xs[i][d];
  Kokkos::deep_copy(x, xh);
  return x;
}

template <int D>
std::set<Pair> cell_search(const std::vector<Vec<D>>& xs, const PeriodicBox<D>& box, double r, double bin_radius,
                           Traversal traversal) {
  const int n = static_cast<int>(xs.size());
  const auto x = device_positions<D>(xs);
  CellList<D, ExecutionSpace> cells(box, bin_radius);
  cells.build(ExecutionSpace(), x);
  const int cap = n;
  Kokkos::View<int**, MemorySpace> found("found", n, cap);
  Kokkos::View<double**, MemorySpace> dist("dist", n, cap);
  Kokkos::View<int*, MemorySpace> count("count", n);
  const auto view = cells.view();
  for_each_particle(
      ExecutionSpace(), "test::pairs", cells, traversal, KOKKOS_LAMBDA(const int i, const int c) {
        const Vec<D> xi = load<D>(x, i);
        view.for_each_neighbor(c, [&](const int j) {
          if (j == i) return;
          const double r2 = norm2(box.separation(xi, load<D>(x, j)));
          if (r2 < r * r) {
            found(i, count(i)) = j;
            dist(i, count(i)) = r2;
            ++count(i);
          }
        });
      });
  auto fh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), found);
  auto dh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dist);
  auto ch = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), count);
  std::set<Pair> pairs;
  std::size_t total = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < ch(i); ++k, ++total) pairs.emplace(i, fh(i, k), dh(i, k));
  EXPECT_EQ(total, pairs.size()) << "a pair was visited twice";
  return pairs;
}

struct KeepAll {
  KOKKOS_INLINE_FUNCTION bool operator()(int, int) const { return true; }
};

// The same pairs from a Verlet list of radius r built on cells of bin_radius.
template <int D>
std::set<Pair> verlet_search(const std::vector<Vec<D>>& xs, const PeriodicBox<D>& box, double r, double bin_radius) {
  const int n = static_cast<int>(xs.size());
  const auto x = device_positions<D>(xs);
  CellList<D, ExecutionSpace> cells(box, bin_radius);
  cells.build(ExecutionSpace(), x);
  VerletList<D, ExecutionSpace> list;
  // Built twice: the first grows the rows from nothing, the second reuses them.
  for (int pass = 0; pass < 2; ++pass) list.build(ExecutionSpace(), cells, x, box, r, KeepAll{});
  const auto view = list.view();
  auto ch = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view.counts);
  auto nh = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view.neighbors);
  std::set<Pair> pairs;
  long total = 0;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < ch(i); ++k, ++total) pairs.emplace(i, nh(i, k), norm2(box.separation(xs[i], xs[nh(i, k)])));
  EXPECT_EQ(total, static_cast<long>(pairs.size())) << "a pair was listed twice";
  EXPECT_EQ(total, list.entries());
  return pairs;
}

template <int D>
void check_against_brute_force(const Vec<D>& lengths, int n, double r, double bin_radius, unsigned seed) {
  PeriodicBox<D> box{lengths};
  std::mt19937 gen(seed);
  std::vector<Vec<D>> x(n);
  for (auto& xi : x)
    for (int d = 0; d < D; ++d) xi[d] = std::uniform_real_distribution<double>(0.0, lengths[d])(gen);
  const auto expected = brute_force<D>(x, box, r);
  ASSERT_GT(expected.size(), 0u);
  for (Traversal t : {Traversal::Team, Traversal::Range}) {
    const auto got = cell_search<D>(x, box, r, bin_radius, t);
    EXPECT_EQ(got, expected) << "traversal " << (t == Traversal::Team ? "team" : "range") << ": " << got.size()
                             << " pairs, brute force " << expected.size();
  }
  const auto listed = verlet_search<D>(x, box, r, bin_radius);
  EXPECT_EQ(listed, expected) << "Verlet list: " << listed.size() << " pairs, brute force " << expected.size();
}

}  // namespace

TEST(Neighbors, Cubic3D) { check_against_brute_force<3>({{1.0, 1.0, 1.0}}, 600, 0.2, 0.2, 1); }
TEST(Neighbors, NonCubic3D) { check_against_brute_force<3>({{1.0, 0.6, 0.45}}, 600, 0.2, 0.2, 2); }
TEST(Neighbors, Cubic2D) { check_against_brute_force<2>({{1.0, 1.0}}, 800, 0.1, 0.1, 3); }
TEST(Neighbors, NonCubic2D) { check_against_brute_force<2>({{2.0, 0.7}}, 800, 0.13, 0.13, 4); }
// Three, two and one cells per direction (one when the skin makes the bin wider than L/2).
TEST(Neighbors, FewCells3D) { check_against_brute_force<3>({{0.9, 0.6, 0.5}}, 300, 0.24, 0.26, 5); }
TEST(Neighbors, FewCells2D) { check_against_brute_force<2>({{0.9, 0.6}}, 300, 0.24, 0.26, 6); }
// Support radius just under half the box: periodic images come close to repeating.
TEST(Neighbors, NearHalfBox3D) { check_against_brute_force<3>({{1.0, 1.0, 1.2}}, 250, 0.499, 0.499, 7); }
TEST(Neighbors, NearHalfBox2D) { check_against_brute_force<2>({{1.0, 1.5}}, 300, 0.499, 0.499, 8); }
TEST(Neighbors, EmptyCells3D) { check_against_brute_force<3>({{3.0, 3.0, 3.0}}, 40, 0.3, 0.3, 9); }

// Particles exactly on cell boundaries, on the periodic seam x = 0 and just
// below x = L, with pairs at exactly and just under the search radius: binned
// into the right cell, and every pair found.
TEST(Neighbors, ParticlesOnCellBoundariesAndSeam) {
  const double L = 1.0, r = 0.25;  // four cells of 0.25 per direction
  PeriodicBox<2> box{{{L, L}}};
  std::vector<Vec<2>> x;
  const double below_L = std::nextafter(L, 0.0);
  for (double a : {0.0, 0.25, 0.5, 0.75, below_L})
    for (double b : {0.0, 0.25, 0.75, below_L}) x.push_back({{a, b}});
  const auto expected = brute_force<2>(x, box, r);
  ASSERT_GT(expected.size(), 0u);
  EXPECT_EQ(cell_search<2>(x, box, r, r, Traversal::Range), expected);
  EXPECT_EQ(verlet_search<2>(x, box, r, r), expected);
}

TEST(Neighbors, WrapFarOutside) {
  PeriodicBox<3> box{{{1.0, 2.0, 0.5}}};
  const Vec<3> far{{1000.25, -7.5, -1e-18}};
  const Vec<3> w = box.wrap(far);
  EXPECT_NEAR(w[0], 0.25, 1e-12);
  EXPECT_NEAR(w[1], 0.5, 1e-12);
  for (int d = 0; d < 3; ++d) {
    EXPECT_GE(w[d], 0.0);
    EXPECT_LT(w[d], box.length[d]);
  }
}

// A scrambled but reproducible state: every field a function of the index.
static void fill_scrambled(const Particles<3, MemorySpace>& p, const PeriodicBox<3>& box) {
  constexpr int D = 3;
  Kokkos::parallel_for(
      "test::fill", Kokkos::RangePolicy<ExecutionSpace>(0, p.n), KOKKOS_LAMBDA(const int i) {
        // A scrambled but reproducible position per particle.
        const unsigned h = 2654435761u * static_cast<unsigned>(i + 1);
        for (int d = 0; d < D; ++d) p.x(i, d) = box.length[d] * ((h >> (8 * d)) % 1000) / 1000.0;
        for (int d = 0; d < D; ++d) {
          p.v(i, d) = i + 0.1 * d;
          p.v_start(i, d) = -i - 0.1 * d;
          p.a(i, d) = 2.0 * i + d;
        }
        p.rho(i) = 1000.0 + i;
        p.rho_start(i) = 2000.0 + i;
        p.drho(i) = 3.0 * i;
        p.p(i) = -1.0 * i;
        p.type(i) = i % 3 == 0 ? Solid : Fluid;
        p.id(i) = i;
      });
}

TEST(Neighbors, ReorderKeepsFieldsWithTheirParticle) {
  constexpr int D = 3;
  const int n = 2000;
  PeriodicBox<D> box{{{1.0, 0.8, 0.6}}};
  Particles<D, MemorySpace> p(n);
  fill_scrambled(p, box);
  auto x0 = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
  CellList<D, ExecutionSpace> cells(box, 0.1);
  cells.build(ExecutionSpace(), p.x);
  p.permute(ExecutionSpace(), cells.particles());
  cells.set_cell_ordered(ExecutionSpace());
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.x);
  auto v = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.v);
  auto vs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.v_start);
  auto a = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.a);
  auto rho = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.rho);
  auto rs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.rho_start);
  auto dr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.drho);
  auto pr = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.p);
  auto type = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.type);
  auto id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.id);
  auto cell_id = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), cells.cell_of_particle());
  std::vector<int> seen(n, 0);
  int moved = 0;
  const auto grid = cells.grid();
  for (int i = 0; i < n; ++i) {
    const int k = id(i);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, n);
    ++seen[k];
    moved += k != i;
    for (int d = 0; d < D; ++d) {
      EXPECT_EQ(x(i, d), x0(k, d));
      EXPECT_EQ(v(i, d), k + 0.1 * d);
      EXPECT_EQ(vs(i, d), -k - 0.1 * d);
      EXPECT_EQ(a(i, d), 2.0 * k + d);
    }
    EXPECT_EQ(rho(i), 1000.0 + k);
    EXPECT_EQ(rs(i), 2000.0 + k);
    EXPECT_EQ(dr(i), 3.0 * k);
    EXPECT_EQ(pr(i), -1.0 * k);
    EXPECT_EQ(type(i), k % 3 == 0 ? Solid : Fluid);
    EXPECT_EQ(cell_id(i), grid.cell_of(load<D>(x, i)));
    if (i > 0) {
      EXPECT_LE(cell_id(i - 1), cell_id(i)) << "not in cell order";
    }
  }
  for (int k = 0; k < n; ++k) EXPECT_EQ(seen[k], 1);
  EXPECT_GT(moved, n / 2);
}
