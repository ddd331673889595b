// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The threaded paths on one input large enough to take them: the counting
// sort of the lower-star filtration, persistence (dimension 0 beside the
// middle reduction), the two skeleton collapses, the two compactions of a
// migration (through simplify()), the lines of the signed distance
// transform, the mesh checks (self-intersections beside the others), the
// self-intersection test's ranges of grid cells, and on the tetrahedral path
// the halves of the winding-number batches, of the octree's and the gap
// samples' distance queries and the co-facet transposes of the complex.
// Each must give the same result on one thread and on several (the
// tetrahedral path, which has no switch, against a serial evaluation of
// its winding numbers and twice the same complex). A small program of its own, without Catch2, so
// that CI can also build it with ThreadSanitizer in a minute.
// Usage: toposimp_thread_check [N]  (an N^3 volume, default 60); exit 0 when all agree.

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/filtration/signed_distance.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/internal/self_intersections.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
#include <CGAL/Topological_simplification/shapes/tetrahedralize_mesh.h>
#endif
#include <CGAL/Topological_simplification/shapes/winding_number.h>
#include <CGAL/Topological_simplification/simplification/internal/regions.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include "support/soup_fixtures.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace TS = CGAL::Topological_simplification;

namespace {

int failures = 0;

void expect(bool ok, const char* what)
{
  std::printf("%s: %s\n", ok ? "ok" : "FAILED", what);
  failures += ok ? 0 : 1;
}

// Sum of signed Gaussian bumps below a slightly negative level: handles and voids.
TS::Scalar_volume bumpy_volume(std::uint64_t N)
{
  TS::Scalar_volume v;
  v.size = {N, N, N};
  v.values.assign(N * N * N, 0.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, double(N));
  std::vector<std::array<double, 4>> bumps;
  for(int i = 0; i < int(N * N * N / 700); ++i)
    bumps.push_back({u(rng), u(rng), u(rng), i % 2 ? -1.0 : 0.5});
  for(std::uint64_t k = 0; k < N; ++k)
    for(std::uint64_t j = 0; j < N; ++j)
      for(std::uint64_t i = 0; i < N; ++i) {
        double s = 0;
        for(const auto& b : bumps) {
          const double d2 = (double(i) - b[0]) * (double(i) - b[0]) + (double(j) - b[1]) * (double(j) - b[1]) +
                            (double(k) - b[2]) * (double(k) - b[2]);
          if(d2 < 150)
            s += b[3] * std::exp(-d2 / 18.0);
        }
        v.values[v.index(i, j, k)] = s - 0.1;
      }
  return v;
}

template <class P>
bool same_persistence(const P& a, const P& b, int n)
{
  if(!(a.pairs() == b.pairs()))
    return false;
  for(int k = 0; k < n; ++k) {
    if(a.active_pairs(k) != b.active_pairs(k))
      return false;
    for(std::size_t i : a.active_pairs(k)) {
      const auto ga = a.generator(i), gb = b.generator(i);
      if(!std::equal(ga.begin(), ga.end(), gb.begin(), gb.end()))
        return false;
      if(!a.pairs()[i].is_essential()) {
        const auto ca = a.cogenerator(i), cb = b.cogenerator(i);
        if(!std::equal(ca.begin(), ca.end(), cb.begin(), cb.end()))
          return false;
      }
    }
  }
  return true;
}

// The signed distance of the volume's shape: the lines of each pass in two halves.
void check_signed_distance(const TS::Scalar_volume& volume, std::size_t N)
{
  std::vector<std::uint8_t> mask(volume.values.size());
  for(std::size_t v = 0; v < mask.size(); ++v)
    mask[v] = volume.values[v] < 0 ? 1 : 0;
  const std::array<std::size_t, 3> size{{N, N, N}};
  const std::array<double, 3> spacing{{1.0, 0.7, 1.3}};
  const auto one = TS::signed_distance_to_mask<3>(mask, size, spacing, 1);
  expect(one == TS::signed_distance_to_mask<3>(mask, size, spacing, 2),
         "signed distance of a mask: one and two threads give the same values");
}

} // namespace

int main(int argc, char** argv)
{
  const std::uint64_t N = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 60;
  if(N < 8 || N > 400) {
    std::fprintf(stderr, "toposimp_thread_check: N must be in [8, 400], got '%s'\n", argv[1]);
    return 2;
  }
  const TS::Scalar_volume volume = bumpy_volume(N);

  // Persistence and Algorithm 1 on the grid of the volume.
  const TS::Cubical_complex<3> K({N, N, N});
  const auto F = TS::make_lower_star_filtration(K, volume.values, 0.0);
  std::printf("%llu cells\n", (unsigned long long)F.size());
  {
    const auto R = TS::internal::make_lower_star_filtration_by_comparison_sort(K, volume.values, 0.0);
    bool same = R.size() == F.size();
    for(std::size_t p = 0; same && p < F.size(); ++p)
      same = R.cell(p) == F.cell(p) && R.time(R.cell(p)) == F.time(F.cell(p));
    expect(same, "lower-star filtration: the two-thread counting sort equals a comparison sort");
  }
  using P = TS::Persistence<TS::Cubical_complex<3>, std::uint32_t>;
  const P one(K, F, TS::Persistence_options{true, true, true, 1});
  const P two(K, F, TS::Persistence_options{true, true, true, 2});
  const auto b = one.betti_numbers();
  std::printf("shape Betti numbers %zu %zu %zu\n", b[0], b[1], b[2]);
  expect(b[1] > 1 && b[2] > 1, "the input has several handles and voids");
  expect(same_persistence(one, two, 3), "persistence: one and two threads give the same pairs and (co-)generators");

  const auto target = TS::Target::betti_numbers({1, 0, 0});
  const auto s1 = TS::simplify(K, F, target, CGAL::parameters::number_of_threads(1));
  const auto s2 = TS::simplify(K, F, target, CGAL::parameters::number_of_threads(2));
  bool same = s1.maximal && s2.maximal && s1.iterations.size() == s2.iterations.size() &&
              s1.cut_cells.size() == s2.cut_cells.size() && s1.filled_cells.size() == s2.filled_cells.size();
  for(std::size_t c = 0; same && c < F.size(); ++c)
    same = s1.filtration.position(c) == s2.filtration.position(c);
  expect(same, "simplify: one and two threads give the same filtration");
  {
    // Partial skeletons (the later iterations): both sides collapsed in
    // regions, side by side, twice over, equal one side after the other.
    using Skeleton = TS::internal::Skeleton_for<TS::Cubical_complex<3>, std::uint32_t>;
    std::vector<std::size_t> seeds;
    for(std::size_t i = 1; i <= 16; ++i)
      seeds.push_back(F.cell(i * (F.size() - 1) / 17));
    TS::internal::Cell_marker marker(F.size());
    std::vector<std::uint32_t> shape_region, background_region, none;
    TS::internal::cells_near<TS::internal::Shape_side>(K, F, seeds, 24, F.size(), marker, shape_region);
    TS::internal::cells_near<TS::internal::Background_side>(K, F, seeds, 24, F.size(), marker, background_region);
    Skeleton serial(F), parallel(F);
    for(int round = 0; round < 2; ++round) {
      serial.collapse_both_in_regions(K, F, none, none, shape_region, background_region, false);
      parallel.collapse_both_in_regions(K, F, none, none, shape_region, background_region, true);
      TS::internal::cells_near<TS::internal::Shape_side>(K, F, seeds, 48, F.size(), marker, shape_region);
      TS::internal::cells_near<TS::internal::Background_side>(K, F, seeds, 48, F.size(), marker, background_region);
    }
    bool same_partial = serial.number_of_removed_pairs() == parallel.number_of_removed_pairs() &&
                        serial.number_of_removed_pairs() > 0;
    for(std::size_t c = 0; same_partial && c < F.size(); ++c)
      same_partial = serial.is_alive(c) == parallel.is_alive(c) && serial.partner(c) == parallel.partner(c);
    std::printf("partial skeletons: %zu + %zu region cells, %zu pairs removed\n", shape_region.size(),
                background_region.size(), parallel.number_of_removed_pairs());
    expect(same_partial, "partial skeletons: both sides on two threads equal one thread");
  }

  check_signed_distance(volume, N);

  // The whole pipeline (default threads) and its mesh's self-intersection test.
  TS::Shape_simplification_options options;
  options.target = target;
  const auto r = TS::simplify_volume(volume, TS::Level_set{}, options);
  std::printf("mesh of %zu faces\n", std::size_t(r.mesh.number_of_faces()));
  expect(r.success(), "simplify_volume reaches (1, 0, 0) with a checked mesh");
  expect(r.mesh.number_of_faces() >= 100000, "the mesh is large enough for the checks' second thread");
  std::size_t counts[2];
  int i = 0;
  for(std::size_t threads : {1, 3}) {
    TS::internal::Self_intersection_statistics st;
    counts[i++] = TS::internal::count_self_intersections(r.mesh, false, &st, threads);
  }
  expect(counts[0] == 0 && counts[1] == 0, "self-intersections: none, on one thread and on three");

  // The winding numbers, and the tetrahedral path (with TetGen), on a torus soup.
  {
    const TS::Triangle_soup soup = fixtures::torus_soup(2, 0.6, 96, 48);
    const TS::Fast_winding_number winding(soup);
    std::vector<TS::Triangle_soup::Point> probes;
    for(int q = 0; q < 5000; ++q)
      probes.emplace_back(-3 + 6e-4 * q, 0.5 * std::sin(q), 0.3 * std::cos(0.7 * q));
    const std::vector<double> batch = winding(probes); // two halves on two threads
    bool same_winding = batch.size() == probes.size();
    for(std::size_t q = 0; same_winding && q < probes.size(); ++q)
      same_winding = batch[q] == winding(probes[q]);
    expect(same_winding, "winding numbers: the two-thread batch equals the point by point evaluation");
    {
      // A finer torus (73 728 triangles): its expansions are computed on two threads.
      const TS::Triangle_soup fine = fixtures::torus_soup(2, 0.6, 256, 144);
      const TS::Fast_winding_number w1(fine), w2(fine);
      bool same = true;
      for(std::size_t q = 0; same && q < probes.size(); q += 7)
        same = w1(probes[q]) == w2(probes[q]);
      expect(same, "winding numbers: two hierarchies built on two threads are identical");
    }
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
    auto inside = [&winding](const std::vector<TS::Triangle_soup::Point>& q) {
      const std::vector<double> w = winding(q);
      std::vector<char> in(q.size());
      for(std::size_t i = 0; i < q.size(); ++i)
        in[i] = w[i] >= 0.5;
      return in;
    };
    TS::Tetrahedralization_options o;
    o.resolution = 40;
    const TS::Tetrahedral_shape a = TS::tetrahedralize_mesh(soup, inside, o);
    const TS::Tetrahedral_shape b = TS::tetrahedralize_mesh(soup, inside, o);
    std::printf("tetrahedral path: %zu tetrahedra, %zu Steiner points, %zu gap vertices\n", a.statistics.tetrahedra,
                a.statistics.steiner_points, a.statistics.gap_vertices);
    bool same_shape = a.values == b.values && a.complex.number_of_cells() == b.complex.number_of_cells() &&
                      a.complex.euler_characteristic() == 1;
    for(std::uint64_t c = 0; same_shape && c < a.complex.number_of_cells(); ++c) {
      std::vector<std::uint64_t> fa, fb;
      a.complex.for_each_cofacet(c, [&](std::uint64_t f) { fa.push_back(f); });
      b.complex.for_each_cofacet(c, [&](std::uint64_t f) { fb.push_back(f); });
      same_shape = fa == fb;
    }
    expect(same_shape, "tetrahedralize_mesh: the same complex and values twice, a ball");
#endif
  }
  return failures == 0 ? 0 : 1;
}
