// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two self-intersection searches, both with the one triangle-pair
// predicate of internal/triangle_pair_intersection.h (the semantics of
// CGAL::Polygon_mesh_processing::self_intersections()):
//
// - count_self_intersections(), of a triangle mesh, for the mesh checks: a
//   degenerate (collinear) face counts once and takes no further part.
//   Faster than the global box intersection on contoured meshes: the face
//   boxes go into a uniform grid (a pair is tested in the one cell holding
//   the minimum corner of the intersection of its boxes, so once), tested by
//   several threads on large meshes (the count is the same). A grid that
//   would be unbalanced (very unequal face sizes) falls back to
//   PMP::self_intersections().
// - mark_intersecting_triangles(), of a triangle soup, for the constraints
//   of the tetrahedralization: CGAL's box intersection, then the predicate.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SELF_INTERSECTIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SELF_INTERSECTIONS_H

#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/shapes/internal/triangle_pair_intersection.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <functional>
#include <system_error>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Threads for the pair tests: one for small meshes, else the hardware's
// (at most 8); TOPOSIMP_THREADS=N in the environment sets the number.
inline std::size_t self_intersection_threads(std::uint64_t pairs_bound)
{
  if(thread_setting() != 0)
    return thread_setting();
  if(pairs_bound < 200000)
    return 1;
  const unsigned h = std::thread::hardware_concurrency();
  return h == 0 ? 1 : std::min<std::size_t>(h, 8);
}

// Statistics of one run, for the benchmarks and the tests.
struct Self_intersection_statistics
{
  std::size_t degenerate_faces = 0; // collinear vertices
  std::size_t candidate_pairs = 0; // pairs with overlapping boxes
  std::size_t exact_pairs = 0;     // of which no certificate settled
  bool fallback = false;           // PMP::self_intersections() was used
};

// The grid search of count_self_intersections(), in steps: the faces and
// their boxes, the grid's size, its cells' members, the pairs of every cell.
template <class Point>
class Mesh_self_intersections
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using F = typename Mesh::Face_index;
  using H = typename Mesh::Halfedge_index;
  using V = typename Mesh::Vertex_index;

  struct Face
  {
    std::uint32_t face;
    std::array<std::uint32_t, 3> v;
    std::array<float, 6> box;                // min x, y, z, max x, y, z, rounded outwards
    std::array<std::uint32_t, 3> first_cell; // grid cell of the box's minimum corner, per axis
  };
  // What one thread found in its range of cells.
  struct Counts
  {
    std::size_t found = 0, candidates = 0, exact = 0;
    std::exception_ptr error;
  };

public:
  Mesh_self_intersections(const Mesh& mesh, bool stop_at_first, Self_intersection_statistics& statistics)
    : mesh_(mesh), stop_at_first_(stop_at_first), st_(statistics)
  {}

  std::size_t operator()(std::size_t threads)
  {
    std::size_t found = 0;
    if(!collect_faces(found))
      return 1;
    if(faces_.size() < 2)
      return found;
    if(!choose_grid() || !fill_grid())
      return fall_back(); // counts the degenerate faces too
    found += test_cells(threads == 0 ? self_intersection_threads(pairs_bound_) : threads);
    if(stop_at_first_ && found > 0)
      return 1;
    return found;
  }

private:
  // The non-degenerate faces in the order of PMP (the vertices of face f are
  // target(h), target(next(h)), source(h) with h = halfedge(f)), their boxes
  // those of PMP rounded outwards to floats: a superset of its candidate
  // pairs. Counts the degenerate ones in `found`; false when stopping there.
  bool collect_faces(std::size_t& found)
  {
    auto down = [](double x) {
      float f = float(x);
      return double(f) > x ? std::nextafter(f, -HUGE_VALF) : f;
    };
    auto up = [](double x) {
      float f = float(x);
      return double(f) < x ? std::nextafter(f, HUGE_VALF) : f;
    };
    faces_.reserve(mesh_.number_of_faces());
    for(F f : mesh_.faces()) {
      const H h = mesh_.halfedge(f);
      const std::array<std::uint32_t, 3> v{
        {std::uint32_t(mesh_.target(h)), std::uint32_t(mesh_.target(mesh_.next(h))), std::uint32_t(mesh_.source(h))}};
      const Point &a = point(v[0]), &b = point(v[1]), &c = point(v[2]);
      if(CGAL::collinear(a, b, c)) {
        ++found;
        ++st_.degenerate_faces;
        if(stop_at_first_)
          return false;
        continue;
      }
      const CGAL::Bbox_3 bb = a.bbox() + b.bbox() + c.bbox();
      faces_.push_back(
        {std::uint32_t(f),
         v,
         {{down(bb.xmin()), down(bb.ymin()), down(bb.zmin()), up(bb.xmax()), up(bb.ymax()), up(bb.zmax())}},
         {{0, 0, 0}}});
    }
    return true;
  }

  std::size_t fall_back()
  {
    namespace PMP = CGAL::Polygon_mesh_processing;
    st_.fallback = true;
    if(stop_at_first_)
      return std::size_t(PMP::does_self_intersect(mesh_) ? 1 : 0);
    std::vector<std::pair<F, F>> pairs;
    PMP::self_intersections(mesh_, std::back_inserter(pairs));
    return pairs.size();
  }

  // Cells about as wide as the mean face box, at most ~4 per face; false
  // where the certificates cannot be used (they need the coordinates as
  // they are, double) or the boxes are not finite.
  bool choose_grid()
  {
    using K = typename CGAL::Kernel_traits<Point>::Kernel;
    std::array<double, 3> hi{{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
    lo_ = {{HUGE_VAL, HUGE_VAL, HUGE_VAL}};
    double mean_extent = 0;
    for(const Face& f : faces_) {
      double e = 0;
      for(std::size_t k = 0; k < 3; ++k) {
        lo_[k] = std::min(lo_[k], double(f.box[k]));
        hi[k] = std::max(hi[k], double(f.box[k + 3]));
        e = std::max(e, double(f.box[k + 3]) - double(f.box[k]));
      }
      mean_extent += e;
    }
    mean_extent /= double(faces_.size());
    bool usable = std::is_same<typename K::FT, double>::value && std::isfinite(mean_extent);
    for(std::size_t k = 0; k < 3; ++k)
      usable = usable && std::isfinite(lo_[k]) && std::isfinite(hi[k]);
    if(!usable)
      return false;
    double h = mean_extent > 0 ? mean_extent : 1;
    for(;;) {
      std::uint64_t total = 1;
      for(std::size_t k = 0; k < 3; ++k) {
        const double c = std::floor((hi[k] - lo_[k]) / h) + 1;
        g_[k] = c < 1e6 ? std::uint64_t(c) : std::uint64_t(1000000);
        total *= g_[k];
      }
      if(total <= 4 * std::uint64_t(faces_.size()) + 64)
        break;
      h *= 1.25;
    }
    inv_h_ = 1 / h;
    cells_ = g_[0] * g_[1] * g_[2];
    return true;
  }

  // Monotone in x, so a box spans the cells from cell(min) to cell(max).
  std::uint64_t cell(double x, std::size_t k) const
  {
    const double c = (x - lo_[k]) * inv_h_;
    return c > 0 ? (c < double(g_[k] - 1) ? std::uint64_t(c) : g_[k] - 1) : std::uint64_t(0);
  }

  template <class Visit>
  void for_cells(const Face& f, Visit&& visit) const
  {
    const std::uint64_t i0 = cell(f.box[0], 0), i1 = cell(f.box[3], 0), j0 = cell(f.box[1], 1),
                        j1 = cell(f.box[4], 1), k0 = cell(f.box[2], 2), k1 = cell(f.box[5], 2);
    for(std::uint64_t k = k0; k <= k1; ++k)
      for(std::uint64_t j = j0; j <= j1; ++j)
        for(std::uint64_t i = i0; i <= i1; ++i)
          visit(std::size_t(i + g_[0] * (j + g_[1] * k)));
  }

  // The members of every cell (CSR: start_, members_); false when the grid
  // would be unbalanced: faces of very unequal sizes, or crowded cells.
  bool fill_grid()
  {
    const std::size_t n = faces_.size();
    start_.assign(std::size_t(cells_) + 1, 0);
    std::uint64_t entries = 0;
    for(Face& f : faces_) {
      for(std::size_t k = 0; k < 3; ++k)
        f.first_cell[k] = std::uint32_t(cell(f.box[k], k));
      const std::uint64_t span = (cell(f.box[3], 0) - cell(f.box[0], 0) + 1) *
                                 (cell(f.box[4], 1) - cell(f.box[1], 1) + 1) *
                                 (cell(f.box[5], 2) - cell(f.box[2], 2) + 1);
      entries += span;
      if(entries > 16 * std::uint64_t(n) + 65536)
        return false;
      for_cells(f, [&](std::size_t c) { ++start_[c + 1]; });
    }
    pairs_bound_ = 0;
    for(std::size_t c = 0; c < cells_; ++c) {
      const std::uint64_t m = start_[c + 1];
      pairs_bound_ += m * (m - 1) / 2;
      start_[c + 1] += start_[c];
    }
    if(pairs_bound_ > 64 * std::uint64_t(n) + 65536)
      return false;
    members_.assign(static_cast<std::size_t>(entries), 0);
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for(std::size_t i = 0; i < n; ++i)
      for_cells(faces_[i], [&](std::size_t c) { members_[fill[c]++] = std::uint32_t(i); });
    return true;
  }

  const Point& point(std::uint32_t v) const { return mesh_.point(V(v)); }

  // Faces that share two vertices share an edge when adjacent across it.
  bool intersect(const Face& x, const Face& y, std::size_t& exact_pairs) const
  {
    auto adjacent = [&]() {
      H h = mesh_.halfedge(F(x.face));
      for(std::size_t i = 0; i < 3; ++i, h = mesh_.next(h))
        if(mesh_.face(mesh_.opposite(h)) == F(y.face))
          return true;
      return false;
    };
    return triangles_meet_improperly(
      x.v, y.v, [this](std::uint32_t v) -> const Point& { return point(v); }, adjacent, exact_pairs);
  }

  // The pairs of the cells [c_begin, c_end).
  void run_cells(std::size_t c_begin, std::size_t c_end, Counts& out)
  {
    try {
      for(std::size_t c = c_begin; c < c_end && !stop_.load(std::memory_order_relaxed); ++c) {
        const std::array<std::uint32_t, 3> here{
          {std::uint32_t(c % g_[0]), std::uint32_t((c / g_[0]) % g_[1]), std::uint32_t(c / (g_[0] * g_[1]))}};
        for(std::uint32_t a = start_[c]; a < start_[c + 1]; ++a) {
          const Face& x = faces_[members_[a]];
          for(std::uint32_t b = a + 1; b < start_[c + 1]; ++b) {
            const Face& y = faces_[members_[b]];
            // Count the pair in the cell of the minimum corner of the common
            // box only: cell() is monotone, so that cell's index on an axis
            // is the larger of the two faces' first cells.
            bool home = true;
            for(std::size_t k = 0; k < 3 && home; ++k)
              home = std::max(x.first_cell[k], y.first_cell[k]) == here[k];
            if(!home)
              continue;
            bool overlap = true;
            for(std::size_t k = 0; k < 3 && overlap; ++k)
              overlap = x.box[k] <= y.box[k + 3] && y.box[k] <= x.box[k + 3];
            if(!overlap)
              continue;
            ++out.candidates;
            if(intersect(x, y, out.exact)) {
              ++out.found;
              if(stop_at_first_) {
                stop_ = true;
                return;
              }
            }
          }
        }
      }
    } catch(...) {
      out.error = std::current_exception();
      stop_ = true;
    }
  }

  // The cells are independent: contiguous ranges of about equal work, one
  // per thread, each with its own counters, so that the counts do not
  // depend on the number of threads. Returns the pairs found.
  std::size_t test_cells(std::size_t threads)
  {
    std::vector<Counts> counts(threads);
    if(threads == 1) {
      run_cells(0, std::size_t(cells_), counts[0]);
    } else {
      std::vector<std::size_t> bounds{0};
      std::uint64_t work = 0;
      for(std::size_t c = 0; c < cells_ && bounds.size() < threads; ++c) {
        const std::uint64_t m = start_[c + 1] - start_[c];
        work += m * (m - 1) / 2;
        if(work * threads >= pairs_bound_ * bounds.size())
          bounds.push_back(c + 1);
      }
      while(bounds.size() <= threads)
        bounds.push_back(std::size_t(cells_));
      bounds.back() = std::size_t(cells_);
      std::vector<std::thread> pool;
      for(std::size_t t = 1; t < threads; ++t) {
        try {
          pool.emplace_back(&Mesh_self_intersections::run_cells, this, bounds[t], bounds[t + 1], std::ref(counts[t]));
        } catch(const std::system_error&) { // no thread to be had: this one does the range
          run_cells(bounds[t], bounds[t + 1], counts[t]);
        }
      }
      run_cells(bounds[0], bounds[1], counts[0]);
      for(auto& th : pool)
        th.join();
    }
    std::size_t found = 0;
    for(const Counts& k : counts) {
      if(k.error)
        std::rethrow_exception(k.error);
      found += k.found;
      st_.candidate_pairs += k.candidates;
      st_.exact_pairs += k.exact;
    }
    return found;
  }

  const Mesh& mesh_;
  const bool stop_at_first_;
  Self_intersection_statistics& st_;
  std::vector<Face> faces_;
  std::array<double, 3> lo_{{0, 0, 0}};
  std::array<std::uint64_t, 3> g_{{1, 1, 1}};
  double inv_h_ = 1;
  std::uint64_t cells_ = 1;
  std::vector<std::uint32_t> start_, members_; // the faces of cell c: members_[start_[c] .. start_[c + 1])
  std::uint64_t pairs_bound_ = 0;              // pairs within cells, counted in every cell they share
  std::atomic<bool> stop_{false};
};

// The number of degenerate faces plus intersecting face pairs (as
// PMP::self_intersections() counts them); with stop_at_first, 0 or 1.
// `threads`: how many test the pairs, 0 for self_intersection_threads().
template <class Point>
std::size_t count_self_intersections(const CGAL::Surface_mesh<Point>& mesh, bool stop_at_first,
                                     Self_intersection_statistics* statistics = nullptr, std::size_t threads = 0)
{
  Self_intersection_statistics local;
  return Mesh_self_intersections<Point>(mesh, stop_at_first, statistics ? *statistics : local)(threads);
}

// Marks the triangles of a soup (non-degenerate, vertex ids into `points`,
// equal points welded) that meet another one other than in a shared edge or
// vertex, and returns the number of such pairs: bounding boxes first, then
// the predicate. A triangle repeated (same three vertices) counts as a pair,
// of which only the later one is marked.
template <class K>
std::size_t mark_intersecting_triangles(const std::vector<typename K::Point_3>& points,
                                        const std::vector<std::array<std::uint32_t, 3>>& triangles,
                                        std::vector<char>& marked)
{
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  using Point = typename K::Point_3;
  marked.assign(triangles.size(), 0);
  std::vector<Box> boxes;
  boxes.reserve(triangles.size());
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& T = triangles[t];
    boxes.emplace_back(points[T[0]].bbox() + points[T[1]].bbox() + points[T[2]].bbox(), t);
  }
  std::size_t pairs = 0, exact_tests = 0;
  auto point = [&points](std::uint32_t v) -> const Point& { return points[v]; };
  auto test = [&](const Box& A, const Box& B) {
    std::size_t a = A.info(), b = B.info();
    if(a > b)
      std::swap(a, b);
    const auto &S = triangles[a], &T = triangles[b];
    if(!triangles_meet_improperly(S, T, point, []() { return true; }, exact_tests))
      return;
    ++pairs;
    const bool repeated = std::is_permutation(S.begin(), S.end(), T.begin());
    marked[b] = 1; // of a repeated triangle, one copy stays a constraint
    if(!repeated)
      marked[a] = 1;
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), test);
  return pairs;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SELF_INTERSECTIONS_H
