// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The gap refinement of `tetrahedralize_mesh()` (see
// `Tetrahedralization_options::refine_gaps`): simplices whose vertices are
// all inside but that pass outside the solid are star-subdivided from an
// outside point. Which side a simplex is on comes, where possible, from the
// regions of the constrained tetrahedralization (internal/tetrahedron_sides.h);
// then only the samples of simplices found outside need distance queries.
// Elsewhere every sample not settled otherwise goes to the inside test.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_GAP_REFINEMENT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_GAP_REFINEMENT_H

#include <CGAL/Topological_simplification/complexes/internal/simplicial_structure.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/shapes/internal/surface_distance.h>
#include <CGAL/Topological_simplification/shapes/internal/tetrahedron_sides.h>

#include <CGAL/Kernel/global_functions.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The steps of refine_gaps() (below), for every dimension d and round:
// the candidates, their samples, the inside verdicts of the samples, and
// the splits.
template <class Point, class InsideTest, class Distance, class SegmentTest, class Statistics>
class Gap_refiner
{
  using Key = std::array<std::uint32_t, 4>;  // sorted vertices, padded with `none`
  using Cell = std::pair<Key, std::uint32_t>; // a candidate simplex and a tetrahedron containing it
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

  // The samples of one round in the order of their cells.
  struct Sample_list
  {
    std::vector<Point> points;
    std::vector<double> distance;
    std::vector<std::uint32_t> owner;
    std::vector<char> known_outside;
    std::size_t by_segments = 0; // samples whose side a segment gave
  };

public:
  Gap_refiner(std::vector<Point>& vertices, std::vector<double>& values, std::vector<std::uint32_t>& tets,
              std::vector<signed char>& tet_side, const std::vector<Vertex_triple>& surface, InsideTest& inside,
              const Distance& distance, bool segments_decide, const SegmentTest& misses_soup, double delta,
              double epsilon, double epsilon_known, int max_rounds, Statistics& stats, const std::string& who)
    : vertices_(vertices), values_(values), tets_(tets), tet_side_(tet_side), surface_(surface), inside_(inside),
      distance_(distance), segments_decide_(segments_decide), misses_soup_(misses_soup), delta_(delta),
      epsilon_(epsilon), epsilon_known_(epsilon_known), max_rounds_(max_rounds), stats_(stats), who_(who),
      sides_(!tet_side.empty()), nv0_(vertices.size())
  {
    // Tetrahedra around every vertex.
    around_.resize(vertices_.size());
    for(std::size_t t = 0; t < tets_.size(); t += 4)
      for(std::size_t q = 0; q < 4; ++q)
        around_[tets_[t + q]].push_back(std::uint32_t(t / 4));
    if(sides_) {
      for(const auto& t : surface_) {
        surface_edges_.emplace_back(t[0], t[1]);
        surface_edges_.emplace_back(t[0], t[2]);
        surface_edges_.emplace_back(t[1], t[2]);
      }
      std::sort(surface_edges_.begin(), surface_edges_.end());
      surface_edges_.erase(std::unique(surface_edges_.begin(), surface_edges_.end()), surface_edges_.end());
    }
    // The soup triangles at each vertex (those of `surface`): a sample that
    // one of them brings within the threshold of the soup is not split, which
    // settles most samples near the surface without a distance query (the
    // query's answer is at most that triangle's distance); otherwise the
    // nearest of them bounds the query.
    triangles_at_.assign(nv0_ + 1, 0);
    triangle_list_.resize(3 * surface_.size());
    for(const auto& t : surface_)
      for(std::uint32_t v : t)
        ++triangles_at_[v + 1];
    std::partial_sum(triangles_at_.begin(), triangles_at_.end(), triangles_at_.begin());
    std::vector<std::uint32_t> next(triangles_at_.begin(), triangles_at_.end() - 1);
    for(std::size_t i = 0; i < surface_.size(); ++i)
      for(std::uint32_t v : surface_[i])
        triangle_list_[next[v]++] = std::uint32_t(i);
  }

  void operator()()
  {
    for(int d = 1; d <= 3; ++d) {
      std::vector<Key> done; // sorted: simplices found inside, ambiguous or split
      for(int round = 0; round < max_rounds_; ++round) {
        const std::vector<Cell> cells = candidates(d, done);
        stats_.gap_candidates[std::size_t(d - 1)] += cells.size();
        if(cells.empty())
          break;
        const Sample_list samples = sample(cells, d);
        std::vector<Key> retry;
        const std::size_t splits = split(cells, d, samples, inside_verdicts(samples), retry);
        stats_.gap_splits[std::size_t(d - 1)].push_back(splits);
        stats_.gap_skipped[std::size_t(d - 1)] = retry.size();
        // Everything examined is done, except the skipped ones (retried).
        std::sort(retry.begin(), retry.end());
        std::vector<Key> examined;
        for(const auto& c : cells)
          if(!std::binary_search(retry.begin(), retry.end(), c.first))
            examined.push_back(c.first);
        std::vector<Key> merged;
        std::merge(done.begin(), done.end(), examined.begin(), examined.end(), std::back_inserter(merged));
        done.swap(merged);
        if(splits == 0)
          break;
      }
    }
  }

private:
  // The distance to the soup of an inside vertex.
  double radius(std::uint32_t v) const { return -(values_[v] + delta_); }

  // The squared distance from p to the nearest soup triangle at a vertex of
  // s (infinity if none), or a smaller one as soon as it is found below t2.
  double soup_triangles_near(const Key& s, std::size_t n, const double p[3], double t2) const
  {
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t q = 0; q < n; ++q) {
      if(s[q] >= nv0_)
        continue;
      for(std::uint32_t i = triangles_at_[s[q]]; i < triangles_at_[s[q] + 1]; ++i) {
        double x[3][3];
        for(int k = 0; k < 3; ++k)
          for(int a = 0; a < 3; ++a)
            x[k][a] = CGAL::to_double(vertices_[surface_[triangle_list_[i]][std::size_t(k)]][a]);
        nearest = std::min(nearest, point_triangle_squared_distance(p, x[0], x[1], x[2]));
        if(nearest <= t2)
          return nearest;
      }
    }
    return nearest;
  }

  bool on_surface(const Key& s, int d) const
  {
    if(d == 1)
      return std::binary_search(surface_edges_.begin(), surface_edges_.end(), std::make_pair(s[0], s[1]));
    if(d == 2)
      return std::binary_search(surface_.begin(), surface_.end(), Vertex_triple{{s[0], s[1], s[2]}});
    return false;
  }

  // The all-negative simplices of dimension d not examined yet, each with a
  // tetrahedron containing it. A tetrahedron known to be inside has none to
  // offer: its simplices are inside or on the surface. Candidates in
  // tetrahedron order, then a stable radix sort: of equal simplices the
  // first, which has the smallest tetrahedron, is kept.
  std::vector<Cell> candidates(int d, const std::vector<Key>& done)
  {
    const std::size_t n = std::size_t(d) + 1;
    std::vector<std::uint32_t> flat, flat_tet; // n vertex ids per candidate; its tetrahedron
    for(std::size_t t = 0; t < tets_.size(); t += 4) {
      if(sides_ && tet_side_[t / 4] == side_inside)
        continue;
      std::uint32_t neg[4];
      std::size_t k = 0;
      for(std::size_t q = 0; q < 4; ++q)
        if(values_[tets_[t + q]] < 0)
          neg[k++] = tets_[t + q];
      if(k < n)
        continue;
      for(std::size_t i = 1; i < k; ++i) // at most 4: insertion sort
        for(std::size_t j = i; j > 0 && neg[j - 1] > neg[j]; --j)
          std::swap(neg[j - 1], neg[j]);
      for(unsigned mask = 0; mask < (1u << k); ++mask) {
        std::size_t bits = 0;
        for(std::size_t q = 0; q < k; ++q)
          bits += mask >> q & 1u;
        if(bits != n)
          continue;
        for(std::size_t q = 0; q < k; ++q)
          if(mask >> q & 1u)
            flat.push_back(neg[q]);
        flat_tet.push_back(std::uint32_t(t / 4));
      }
    }
    std::vector<Cell> cells;
    std::vector<std::uint32_t> perm;
    sort_tuples(flat, flat_tet.size(), n, vertices_.size(), perm, sort_workspace_);
    for(std::size_t j = 0; j < perm.size(); ++j) {
      if(!sort_workspace_.first[j])
        continue;
      Key key{{none, none, none, none}};
      std::copy(flat.begin() + std::ptrdiff_t(std::size_t(perm[j]) * n),
                flat.begin() + std::ptrdiff_t(std::size_t(perm[j] + 1) * n), key.begin());
      cells.emplace_back(key, flat_tet[perm[j]]);
    }
    if(!done.empty())
      cells.erase(std::remove_if(cells.begin(), cells.end(),
                                 [&](const Cell& c) { return std::binary_search(done.begin(), done.end(), c.first); }),
                  cells.end());
    return cells;
  }

  // The samples of cells (barycentric weights all positive): edges 1/2,
  // 1/4, 3/4; triangles and tetrahedra the centroid (more samples there
  // tripled the cost and split almost nothing more on the benchmark meshes).
  // The cells in two halves on two threads when there are many (the
  // distance queries dominate); each half lists its samples in cell order
  // and the second is appended to the first, so the order is that of one
  // thread.
  Sample_list sample(const std::vector<Cell>& cells, int d)
  {
    Sample_list halves[2];
    for_two_halves(use_second_thread(cells.size(), 0, 4096), cells.size(), [&](std::size_t c0, std::size_t c1) {
      Sample_list& list = halves[c0 == 0 ? 0 : 1];
      for(std::size_t c = c0; c < c1; ++c)
        sample_cell(cells[c], std::uint32_t(c), d, list);
    });
    auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    append(halves[0].points, halves[1].points);
    append(halves[0].distance, halves[1].distance);
    append(halves[0].owner, halves[1].owner);
    append(halves[0].known_outside, halves[1].known_outside);
    stats_.gap_inside_by_segments += halves[0].by_segments + halves[1].by_segments;
    return std::move(halves[0]);
  }

  // A simplex on a known side: inside, nothing to do; outside, its samples
  // farther than epsilon are outside. Otherwise the samples inside a ball
  // around a vertex of radius its distance to the soup are inside, those on
  // the surface are ambiguous, without asking, and the rest are listed for
  // the inside test (unless a segment settles them).
  void sample_cell(const Cell& cell, std::uint32_t c, int d, Sample_list& list) const
  {
    const std::size_t n = std::size_t(d) + 1;
    const Key& s = cell.first;
    const signed char side = sides_ ? tet_side_[cell.second] : side_unknown;
    if(side == side_inside || (side == side_outside && on_surface(s, d)))
      return;
    double x[4][3];
    for(std::size_t q = 0; q < n; ++q)
      for(int a = 0; a < 3; ++a)
        x[q][a] = CGAL::to_double(vertices_[s[q]][a]);
    std::array<std::array<double, 4>, 3> weights;
    std::size_t nw = 1;
    if(d == 1) {
      weights = {{{{0.5, 0.5, 0, 0}}, {{0.75, 0.25, 0, 0}}, {{0.25, 0.75, 0, 0}}}};
      nw = 3;
    } else {
      for(std::size_t q = 0; q < 4; ++q)
        weights[0][q] = q < n ? 1.0 / double(n) : 0.0;
    }
    for(std::size_t w = 0; w < nw; ++w) {
      double p[3] = {0, 0, 0};
      for(std::size_t q = 0; q < n; ++q)
        for(int a = 0; a < 3; ++a)
          p[a] += weights[w][q] * x[q][a];
      if(side == side_unknown) {
        bool certain = false;
        for(std::size_t q = 0; q < n && !certain; ++q) {
          const double r = radius(s[q]);
          const double dx = p[0] - x[q][0], dy = p[1] - x[q][1], dz = p[2] - x[q][2];
          certain = r > 0 && dx * dx + dy * dy + dz * dz < 0.98 * r * r;
        }
        if(certain)
          continue;
      }
      // A sample on the surface (within epsilon) is never split at: the
      // distance query, cheaper than the inside test, settles it. On a known
      // side the only condition is a positive value for the new vertex
      // (epsilon_known, delta): a slot narrower than 2 delta is closed by the
      // offset anyway.
      const double threshold = side == side_outside ? epsilon_known_ : epsilon_;
      const double bound = soup_triangles_near(s, n, p, threshold * threshold);
      if(bound <= threshold * threshold)
        continue;
      const Point sp(p[0], p[1], p[2]);
      const double dist = distance_(sp, bound);
      if(!(dist > threshold))
        continue;
      const signed char joined = side == side_unknown && segments_decide_ ? side_by_segment(cell, sp) : side_unknown;
      if(joined == side_inside) {
        ++list.by_segments;
        continue;
      }
      if(joined == side_outside)
        ++list.by_segments;
      list.points.push_back(sp);
      list.distance.push_back(dist);
      list.owner.push_back(c);
      list.known_outside.push_back(side == side_outside || joined == side_outside ? 1 : 0);
    }
  }

  // A segment query costs a fraction of an inside test near the surface.
  // The vertices of the tetrahedron containing the simplex: an inside one
  // off the surface (negative value, positive radius) or an outside one
  // (positive value) joined to the sample by a segment missing the soup
  // gives its side.
  signed char side_by_segment(const Cell& cell, const Point& sp) const
  {
    const std::uint32_t* tv = &tets_[4 * std::size_t(cell.second)];
    for(std::size_t q = 0; q < 4; ++q) {
      const std::uint32_t v = tv[q];
      const signed char vs = values_[v] > 0 ? side_outside : radius(v) > 0 ? side_inside : side_unknown;
      if(vs != side_unknown && misses_soup_(vertices_[v], sp))
        return vs;
    }
    return side_unknown;
  }

  // Per sample, whether it is inside: the inside test, in one call, for
  // those not known to be outside.
  std::vector<char> inside_verdicts(const Sample_list& samples)
  {
    std::vector<Point> asked;
    std::vector<std::uint32_t> asked_sample;
    for(std::size_t i = 0; i < samples.points.size(); ++i)
      if(!samples.known_outside[i]) {
        asked.push_back(samples.points[i]);
        asked_sample.push_back(std::uint32_t(i));
      }
    stats_.gap_inside_queries += asked.size();
    std::vector<char> in(samples.points.size(), 0);
    if(!asked.empty()) {
      const std::vector<char> answers = ask_inside(inside_, asked, who_);
      for(std::size_t i = 0; i < asked.size(); ++i)
        in[asked_sample[i]] = answers[i];
    }
    return in;
  }

  // Splits every cell with an outside sample at the farthest of them for
  // which no new tetrahedron is flat or inverted; the cells where none is
  // go to `retry`. Returns the number of splits.
  std::size_t split(const std::vector<Cell>& cells, int d, const Sample_list& samples, const std::vector<char>& in,
                    std::vector<Key>& retry)
  {
    const std::size_t n = std::size_t(d) + 1;
    // Per cell, its outside samples far enough from the soup, farthest first.
    std::vector<std::vector<std::pair<double, std::uint32_t>>> outside(cells.size());
    for(std::size_t i = 0; i < samples.points.size(); ++i)
      if(!in[i])
        outside[samples.owner[i]].emplace_back(-samples.distance[i], std::uint32_t(i));
    std::size_t splits = 0;
    std::vector<std::uint32_t> star;
    for(std::size_t c = 0; c < cells.size(); ++c) {
      if(outside[c].empty())
        continue;
      std::sort(outside[c].begin(), outside[c].end());
      const Key& s = cells[c].first;
      star_of(s, n, star);
      const std::pair<double, std::uint32_t>* chosen = nullptr;
      for(const auto& o : outside[c])
        if(keeps_orientations(s, n, star, samples.points[o.second])) {
          chosen = &o;
          break;
        }
      if(!chosen) {
        retry.push_back(s);
        continue;
      }
      subdivide(s, n, star, samples.points[chosen->second], -chosen->first);
      ++splits;
    }
    return splits;
  }

  // The tetrahedra containing the simplex s (n vertices).
  void star_of(const Key& s, std::size_t n, std::vector<std::uint32_t>& star) const
  {
    star.clear();
    for(std::uint32_t t : around_[s[0]]) {
      std::size_t found = 0;
      for(std::size_t q = 0; q < n; ++q)
        for(std::size_t r = 0; r < 4; ++r)
          found += tets_[4 * std::size_t(t) + r] == s[q];
      if(found == n)
        star.push_back(t);
    }
  }

  bool in_simplex(const Key& s, std::size_t n, std::uint32_t v) const
  {
    return std::find(s.begin(), s.begin() + std::ptrdiff_t(n), v) != s.begin() + std::ptrdiff_t(n);
  }

  // Whether every tetrahedron that splitting s at p would make keeps the
  // orientation of the one it comes from (exact predicate).
  bool keeps_orientations(const Key& s, std::size_t n, const std::vector<std::uint32_t>& star, const Point& p) const
  {
    bool ok = !star.empty();
    for(std::size_t i = 0; i < star.size() && ok; ++i) {
      const std::uint32_t* T = &tets_[4 * std::size_t(star[i])];
      const CGAL::Orientation before =
        CGAL::orientation(vertices_[T[0]], vertices_[T[1]], vertices_[T[2]], vertices_[T[3]]);
      for(std::size_t r = 0; r < 4 && ok; ++r) {
        if(!in_simplex(s, n, T[r]))
          continue;
        const Point* P[4] = {&vertices_[T[0]], &vertices_[T[1]], &vertices_[T[2]], &vertices_[T[3]]};
        P[r] = &p;
        ok = before != CGAL::COPLANAR && CGAL::orientation(*P[0], *P[1], *P[2], *P[3]) == before;
      }
    }
    return ok;
  }

  // The star subdivision of s from the new vertex p (distance `dist` to the
  // soup): each tetrahedron of the star splits into one per vertex of s,
  // the first in its place, the others appended (with its side).
  void subdivide(const Key& s, std::size_t n, const std::vector<std::uint32_t>& star, const Point& p, double dist)
  {
    const std::uint32_t m = std::uint32_t(vertices_.size());
    if(vertices_.size() >= std::size_t(none) - 1)
      throw Invalid_input(who_ + "too many vertices after the gap refinement");
    vertices_.push_back(p);
    values_.push_back(dist - delta_);
    around_.emplace_back();
    for(std::uint32_t t : star) {
      std::array<std::uint32_t, 4> T;
      std::copy(tets_.begin() + 4 * std::ptrdiff_t(t), tets_.begin() + 4 * std::ptrdiff_t(t) + 4, T.begin());
      for(std::uint32_t w : T) {
        auto& A = around_[w];
        A.erase(std::find(A.begin(), A.end(), t));
      }
      bool first = true;
      for(std::size_t r = 0; r < 4; ++r) {
        if(!in_simplex(s, n, T[r]))
          continue;
        std::array<std::uint32_t, 4> U = T;
        U[r] = m;
        const std::uint32_t u = first ? t : std::uint32_t(tets_.size() / 4);
        if(first)
          std::copy(U.begin(), U.end(), tets_.begin() + 4 * std::ptrdiff_t(t));
        else {
          tets_.insert(tets_.end(), U.begin(), U.end());
          if(sides_)
            tet_side_.push_back(tet_side_[t]); // a part of t: the same region
        }
        first = false;
        for(std::uint32_t w : U)
          around_[w].push_back(u);
      }
    }
  }

  std::vector<Point>& vertices_;
  std::vector<double>& values_;
  std::vector<std::uint32_t>& tets_;
  std::vector<signed char>& tet_side_;
  const std::vector<Vertex_triple>& surface_;
  InsideTest& inside_;
  const Distance& distance_;
  const bool segments_decide_;
  const SegmentTest& misses_soup_;
  const double delta_, epsilon_, epsilon_known_;
  const int max_rounds_;
  Statistics& stats_;
  const std::string& who_;
  const bool sides_;     // tet_side_ knows the sides
  const std::size_t nv0_; // the vertices before the refinement
  std::vector<std::vector<std::uint32_t>> around_; // the tetrahedra at every vertex
  std::vector<std::pair<std::uint32_t, std::uint32_t>> surface_edges_; // sorted, with sides_
  // The surface triangles at v: triangle_list_[triangles_at_[v] .. triangles_at_[v + 1]).
  std::vector<std::uint32_t> triangles_at_, triangle_list_;
  Sort_workspace sort_workspace_;
};

// Gap refinement: the simplices of dimension d (1, 2, 3) whose vertices are
// all negative and that pass outside the solid are star-subdivided from an
// outside sample point farther than `epsilon` from the soup, which becomes a
// vertex with a positive value (farther than `epsilon_known` on a known
// side). Outside means: the side of a tetrahedron
// containing the simplex, when `tet_side` knows it (the simplex is then not
// on `surface`, sorted vertex triples, or one of their edges); otherwise
// the inside test at the sample points, except that, when
// `segments_decide`, a sample joined by a segment that misses the soup
// (`misses_soup(a, b)`) to a vertex of the tetrahedron whose side is clear
// (inside off the surface, or outside) is on that side without asking: the
// caller says the soup is a closed oriented surface, on whose complement the
// inside test is constant on components.
// Every simplex so
// created contains the new vertex, so no new all-negative simplex appears: a
// round only retries the simplices whose split was skipped (it would have
// made a flat or inverted tetrahedron). `tets` is the flat array, 4 per
// tetrahedron; `tet_side` (empty or one per tetrahedron) is kept in step.
// `distance(p, bound)` (the distance from p to the soup, given the squared
// distance `bound` to a point of it) and `misses_soup` are called from two
// threads at once on many samples.
template <class Point, class InsideTest, class Distance, class SegmentTest, class Statistics>
void refine_gaps(std::vector<Point>& vertices, std::vector<double>& values, std::vector<std::uint32_t>& tets,
                 std::vector<signed char>& tet_side, const std::vector<Vertex_triple>& surface, InsideTest& inside,
                 const Distance& distance, bool segments_decide, const SegmentTest& misses_soup,
                 double delta, double epsilon, double epsilon_known, int max_rounds, Statistics& stats,
                 const std::string& who)
{
  Gap_refiner<Point, InsideTest, Distance, SegmentTest, Statistics>(vertices, values, tets, tet_side, surface, inside,
                                                                   distance, segments_decide, misses_soup, delta,
                                                                   epsilon, epsilon_known, max_rounds, stats, who)();
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_GAP_REFINEMENT_H
