// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Exact self-intersection test of a triangle mesh with the semantics of
// CGAL::Polygon_mesh_processing::self_intersections(): a degenerate
// (collinear) face counts once and takes no further part; two faces that
// share an edge intersect iff they are coplanar and fold onto each other;
// two that share a vertex iff the edge of one opposite the shared vertex
// meets the other; others iff the triangles meet.
//
// Faster than the global box intersection on contoured meshes: the face
// boxes go into a uniform grid (a pair is tested in the one cell holding
// the minimum corner of the intersection of its boxes, so once), and most
// pairs are settled by a certificate of disjointness evaluated in double
// precision with a proven error bound (a plane that strictly separates
// the two triangles, or for an edge-sharing pair the fourth vertex on the
// far side of the shared edge). Only what no certificate settles goes to
// the exact predicates of the kernel. The certificates only ever conclude
// "disjoint", and only when this is exactly true, so the count is that of
// the exact predicates. A grid that would be unbalanced (very unequal face
// sizes) falls back to PMP::self_intersections(). The grid cells are
// tested by several threads on large meshes; the count is the same.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SELF_INTERSECTIONS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SELF_INTERSECTIONS_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/intersections.h>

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

// Relative and absolute error margins of the double-precision evaluations
// below: far above the proven bounds (a few units in the last place times
// the sum of absolute values of the terms), and the absolute one above
// anything underflow can lose.
constexpr double certificate_relative_margin = 1e-12;
constexpr double certificate_absolute_margin = 1e-280;

using Vec3 = std::array<double, 3>;

inline Vec3 sub3(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline double dot3(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double abs_dot3(const Vec3& a, const Vec3& b)
{
  return std::abs(a[0] * b[0]) + std::abs(a[1] * b[1]) + std::abs(a[2] * b[2]);
}
inline Vec3 cross3(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// Whether the plane through o with normal w (any double vector) certainly
// has every point of A strictly on one side and every point of B strictly
// on the other; A and B may contain o itself, which is exactly on it.
template <std::size_t NA, std::size_t NB>
bool certainly_separates(const Vec3& w, const Vec3& o, const std::array<const Vec3*, NA>& A,
                         const std::array<const Vec3*, NB>& B, bool a_may_touch)
{
  double lo_a = HUGE_VAL, hi_a = -HUGE_VAL, lo_b = HUGE_VAL, hi_b = -HUGE_VAL;
  auto eval = [&](const Vec3& x, double& lo, double& hi) {
    const Vec3 d = sub3(x, o);
    const double v = dot3(w, d), e = certificate_relative_margin * abs_dot3(w, d) + certificate_absolute_margin;
    if(!std::isfinite(v) || !std::isfinite(e)) {
      lo = -HUGE_VAL; // undecided
      hi = HUGE_VAL;
      return;
    }
    lo = std::min(lo, v - e);
    hi = std::max(hi, v + e);
  };
  for(const Vec3* x : A)
    eval(*x, lo_a, hi_a);
  for(const Vec3* x : B)
    eval(*x, lo_b, hi_b);
  // a_may_touch: o is a common vertex, value exactly 0 on both sides.
  if(a_may_touch)
    return (lo_a > 0 && hi_b < 0) || (hi_a < 0 && lo_b > 0);
  return hi_a < lo_b || hi_b < lo_a;
}

inline Vec3 unit_or_zero(const Vec3& v)
{
  const double n = std::sqrt(dot3(v, v));
  return n > 0 && std::isfinite(n) ? Vec3{{v[0] / n, v[1] / n, v[2] / n}} : Vec3{{0, 0, 0}};
}

// Triangles p (p0 p1 p2) and q without a common vertex: whether some plane
// certainly separates them (tried: the line of centroids, the two normals,
// and the in-plane normals of the six edges, which separate coplanar ones).
inline bool certainly_disjoint(const std::array<Vec3, 3>& p, const std::array<Vec3, 3>& q)
{
  const std::array<const Vec3*, 3> A{{&p[0], &p[1], &p[2]}}, B{{&q[0], &q[1], &q[2]}};
  const Vec3& o = p[0];
  Vec3 c;
  for(int k = 0; k < 3; ++k)
    c[std::size_t(k)] = (q[0][std::size_t(k)] + q[1][std::size_t(k)] + q[2][std::size_t(k)]) -
                        (p[0][std::size_t(k)] + p[1][std::size_t(k)] + p[2][std::size_t(k)]);
  if(certainly_separates(c, o, A, B, false))
    return true;
  const Vec3 np = cross3(sub3(p[1], p[0]), sub3(p[2], p[0])), nq = cross3(sub3(q[1], q[0]), sub3(q[2], q[0]));
  if(certainly_separates(np, o, A, B, false) || certainly_separates(nq, o, A, B, false))
    return true;
  for(int i = 0; i < 3; ++i) {
    if(certainly_separates(cross3(np, sub3(p[std::size_t((i + 1) % 3)], p[std::size_t(i)])), o, A, B, false))
      return true;
    if(certainly_separates(cross3(nq, sub3(q[std::size_t((i + 1) % 3)], q[std::size_t(i)])), o, A, B, false))
      return true;
  }
  return false;
}

// Triangles (a, b, c) and (a, d, e) with only a in common: whether a plane
// through a certainly has b, c strictly on one side and d, e on the other
// (then the opposite edges miss the other triangle).
inline bool certainly_only_vertex(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, const Vec3& e)
{
  // First without normalizing: enough when the four edges have similar
  // lengths (contoured meshes), and free of square roots.
  const Vec3 w0{{b[0] + c[0] - d[0] - e[0], b[1] + c[1] - d[1] - e[1], b[2] + c[2] - d[2] - e[2]}};
  if(certainly_separates(w0, a, std::array<const Vec3*, 2>{{&b, &c}}, std::array<const Vec3*, 2>{{&d, &e}}, true))
    return true;
  const Vec3 ub = unit_or_zero(sub3(b, a)), uc = unit_or_zero(sub3(c, a)), ud = unit_or_zero(sub3(d, a)),
             ue = unit_or_zero(sub3(e, a));
  const Vec3 w{{ub[0] + uc[0] - ud[0] - ue[0], ub[1] + uc[1] - ud[1] - ue[1], ub[2] + uc[2] - ud[2] - ue[2]}};
  return certainly_separates(w, a, std::array<const Vec3*, 2>{{&b, &c}}, std::array<const Vec3*, 2>{{&d, &e}}, true);
}

// Triangles (p, q, r) and (q, p, s) sharing the edge pq: whether s is
// certainly strictly on the other side of the line pq than r, in the sense
// of the sign of D = (g.f)(e.e) - (g.e)(e.f), e = q-p, f = r-p, g = s-p
// (the component of g along the in-plane normal (e x f) x e of pq, whose
// product with f is |e x f|^2 > 0). Then the faces do not overlap, whether
// or not they are coplanar.
inline bool certainly_unfolded(const Vec3& p, const Vec3& q, const Vec3& r, const Vec3& s)
{
  const Vec3 e = sub3(q, p), f = sub3(r, p), g = sub3(s, p);
  const double d = dot3(g, f) * dot3(e, e) - dot3(g, e) * dot3(e, f);
  const double m = abs_dot3(g, f) * dot3(e, e) + abs_dot3(g, e) * abs_dot3(e, f);
  const double bound = certificate_relative_margin * m + certificate_absolute_margin;
  return std::isfinite(d) && std::isfinite(bound) && d < -bound;
}

// Threads for the pair tests: one for small meshes, else the hardware's
// (at most 8); TOPOSIMP_THREADS=N in the environment sets the number.
inline std::size_t self_intersection_threads(std::uint64_t pairs_bound)
{
  if(const char* v = std::getenv("TOPOSIMP_THREADS")) {
    const long n = std::strtol(v, nullptr, 10);
    if(n >= 1)
      return std::size_t(std::min(n, 64L));
  }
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

// The number of degenerate faces plus intersecting face pairs (as
// PMP::self_intersections() counts them); with stop_at_first, 0 or 1.
// `threads`: how many test the pairs, 0 for self_intersection_threads().
template <class Point>
std::size_t count_self_intersections(const CGAL::Surface_mesh<Point>& mesh, bool stop_at_first,
                                     Self_intersection_statistics* statistics = nullptr, std::size_t threads = 0)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = CGAL::Surface_mesh<Point>;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  using F = typename Mesh::Face_index;
  using H = typename Mesh::Halfedge_index;
  Self_intersection_statistics local;
  Self_intersection_statistics& st = statistics ? *statistics : local;

  // Faces in the order of PMP: the vertices of face f are target(h),
  // target(next(h)), source(h) with h = halfedge(f).
  struct Face
  {
    std::uint32_t face;
    std::array<std::uint32_t, 3> v;
    std::array<float, 6> box; // min x, y, z, max x, y, z, rounded outwards
    std::array<std::uint32_t, 3> first_cell; // grid cell of the box's minimum corner, per axis
  };
  auto down = [](double x) {
    float f = float(x);
    return double(f) > x ? std::nextafter(f, -HUGE_VALF) : f;
  };
  auto up = [](double x) {
    float f = float(x);
    return double(f) < x ? std::nextafter(f, HUGE_VALF) : f;
  };
  std::vector<Face> faces;
  faces.reserve(mesh.number_of_faces());
  std::size_t found = 0;
  for(F f : mesh.faces()) {
    const H h = mesh.halfedge(f);
    const std::array<std::uint32_t, 3> v{
      {std::uint32_t(mesh.target(h)), std::uint32_t(mesh.target(mesh.next(h))), std::uint32_t(mesh.source(h))}};
    const Point &a = mesh.point(typename Mesh::Vertex_index(v[0])), &b = mesh.point(typename Mesh::Vertex_index(v[1])),
                &c = mesh.point(typename Mesh::Vertex_index(v[2]));
    if(CGAL::collinear(a, b, c)) {
      ++found;
      ++st.degenerate_faces;
      if(stop_at_first)
        return 1;
      continue;
    }
    const CGAL::Bbox_3 bb = a.bbox() + b.bbox() + c.bbox();
    faces.push_back({std::uint32_t(f),
                     v,
                     {{down(bb.xmin()), down(bb.ymin()), down(bb.zmin()), up(bb.xmax()), up(bb.ymax()), up(bb.zmax())}},
                     {{0, 0, 0}}});
  }
  const std::size_t n = faces.size();
  if(n < 2)
    return found;

  auto fall_back = [&]() -> std::size_t {
    st.fallback = true;
    if(stop_at_first)
      return std::size_t(PMP::does_self_intersect(mesh) ? 1 : 0);
    std::vector<std::pair<F, F>> pairs;
    PMP::self_intersections(mesh, std::back_inserter(pairs));
    return pairs.size();
  };

  // Grid: cells about as wide as the mean face box, at most ~4 per face.
  // The boxes are those of PMP rounded outwards to floats: a superset of
  // its candidate pairs, which are tested with the same predicates.
  std::array<double, 3> lo{{HUGE_VAL, HUGE_VAL, HUGE_VAL}}, hi{{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL}};
  double mean_extent = 0;
  for(const Face& f : faces) {
    double e = 0;
    for(std::size_t k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], double(f.box[k]));
      hi[k] = std::max(hi[k], double(f.box[k + 3]));
      e = std::max(e, double(f.box[k + 3]) - double(f.box[k]));
    }
    mean_extent += e;
  }
  mean_extent /= double(n);
  // The certificates need the coordinates as they are (double).
  bool usable = std::is_same<typename K::FT, double>::value && std::isfinite(mean_extent);
  for(std::size_t k = 0; k < 3; ++k)
    usable = usable && std::isfinite(lo[k]) && std::isfinite(hi[k]);
  if(!usable)
    return fall_back(); // counts the degenerate faces too
  double h = mean_extent > 0 ? mean_extent : 1;
  std::array<std::uint64_t, 3> g;
  for(;;) {
    std::uint64_t total = 1;
    for(std::size_t k = 0; k < 3; ++k) {
      const double c = std::floor((hi[k] - lo[k]) / h) + 1;
      g[k] = c < 1e6 ? std::uint64_t(c) : std::uint64_t(1000000);
      total *= g[k];
    }
    if(total <= 4 * std::uint64_t(n) + 64)
      break;
    h *= 1.25;
  }
  const double inv_h = 1 / h;
  // Monotone in x, so a box spans the cells from cell(min) to cell(max).
  auto cell = [&](double x, std::size_t k) {
    const double c = (x - lo[k]) * inv_h;
    return c > 0 ? (c < double(g[k] - 1) ? std::uint64_t(c) : g[k] - 1) : std::uint64_t(0);
  };
  const std::uint64_t cells = g[0] * g[1] * g[2];
  std::vector<std::uint32_t> start(std::size_t(cells) + 1, 0);
  std::uint64_t entries = 0;
  auto for_cells = [&](const Face& f, auto&& visit) {
    const std::uint64_t i0 = cell(f.box[0], 0), i1 = cell(f.box[3], 0), j0 = cell(f.box[1], 1),
                        j1 = cell(f.box[4], 1), k0 = cell(f.box[2], 2), k1 = cell(f.box[5], 2);
    for(std::uint64_t k = k0; k <= k1; ++k)
      for(std::uint64_t j = j0; j <= j1; ++j)
        for(std::uint64_t i = i0; i <= i1; ++i)
          visit(std::size_t(i + g[0] * (j + g[1] * k)));
  };
  for(Face& f : faces) {
    for(std::size_t k = 0; k < 3; ++k)
      f.first_cell[k] = std::uint32_t(cell(f.box[k], k));
    const std::uint64_t span = (cell(f.box[3], 0) - cell(f.box[0], 0) + 1) * (cell(f.box[4], 1) - cell(f.box[1], 1) + 1) *
                               (cell(f.box[5], 2) - cell(f.box[2], 2) + 1);
    entries += span;
    if(entries > 16 * std::uint64_t(n) + 65536)
      return fall_back(); // faces of very unequal sizes (PMP counts the degenerate ones too)
    for_cells(f, [&](std::size_t c) { ++start[c + 1]; });
  }
  std::uint64_t pairs_bound = 0;
  for(std::size_t c = 0; c < cells; ++c) {
    const std::uint64_t m = start[c + 1];
    pairs_bound += m * (m - 1) / 2;
    start[c + 1] += start[c];
  }
  if(pairs_bound > 64 * std::uint64_t(n) + 65536)
    return fall_back(); // crowded cells
  std::vector<std::uint32_t> members(static_cast<std::size_t>(entries));
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for(std::size_t i = 0; i < n; ++i)
      for_cells(faces[i], [&](std::size_t c) { members[fill[c]++] = std::uint32_t(i); });
  }

  auto point = [&](std::uint32_t v) -> const Point& { return mesh.point(typename Mesh::Vertex_index(v)); };
  auto vec = [&](std::uint32_t v) -> Vec3 {
    const Point& p = point(v);
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  };
  typename K::Construct_triangle_3 triangle = K().construct_triangle_3_object();
  typename K::Construct_segment_3 segment = K().construct_segment_3_object();
  typename K::Do_intersect_3 do_intersect = K().do_intersect_3_object();

  // The semantics of PMP (see the top of this header) for faces x, y.
  auto intersect = [&](const Face& x, const Face& y, std::size_t& exact_pairs) -> bool {
    const std::array<std::uint32_t, 3>& hv = x.v;
    const std::array<std::uint32_t, 3>& gv = y.v;
    int shared = 0;
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        shared += hv[std::size_t(i)] == gv[std::size_t(j)];
    if(shared >= 2) {
      // A common edge: the first halfedge of x whose opposite is in y.
      H h = mesh.halfedge(F(x.face));
      for(std::size_t i = 0; i < 3; ++i, h = mesh.next(h)) {
        const H o = mesh.opposite(h);
        if(mesh.face(o) != F(y.face))
          continue;
        // Edge (hv[i+2], hv[i]), opposite vertices hv[i+1] and s.
        const std::uint32_t p = hv[(i + 2) % 3], q = hv[i], r = hv[(i + 1) % 3],
                            s = std::uint32_t(mesh.target(mesh.next(o)));
        if(certainly_unfolded(vec(p), vec(q), vec(r), vec(s)))
          return false;
        ++exact_pairs;
        return CGAL::coplanar(point(q), point(r), point(p), point(s)) &&
               CGAL::coplanar_orientation(point(p), point(q), point(r), point(s)) == CGAL::POSITIVE;
      }
    }
    if(shared >= 1) {
      std::size_t i = 0, j = 0;
      for(i = 0; i < 3; ++i) {
        for(j = 0; j < 3 && hv[i] != gv[j]; ++j) {
        }
        if(j < 3)
          break;
      }
      const std::uint32_t b = hv[(i + 1) % 3], c = hv[(i + 2) % 3], d = gv[(j + 1) % 3], e = gv[(j + 2) % 3];
      if(shared == 1 && certainly_only_vertex(vec(hv[i]), vec(b), vec(c), vec(d), vec(e)))
        return false;
      ++exact_pairs;
      const auto t1 = triangle(point(hv[0]), point(hv[1]), point(hv[2]));
      const auto t2 = triangle(point(gv[0]), point(gv[1]), point(gv[2]));
      return do_intersect(t1, segment(point(d), point(e))) || do_intersect(t2, segment(point(b), point(c)));
    }
    if(certainly_disjoint({{vec(hv[0]), vec(hv[1]), vec(hv[2])}}, {{vec(gv[0]), vec(gv[1]), vec(gv[2])}}))
      return false;
    ++exact_pairs;
    return do_intersect(triangle(point(hv[0]), point(hv[1]), point(hv[2])),
                        triangle(point(gv[0]), point(gv[1]), point(gv[2])));
  };

  // The cells are independent: contiguous ranges of about equal work, one
  // per thread, each with its own counters, so that the counts do not
  // depend on the number of threads.
  struct Counts
  {
    std::size_t found = 0, candidates = 0, exact = 0;
    std::exception_ptr error;
  };
  std::atomic<bool> stop{false};
  auto run_cells = [&](std::size_t c_begin, std::size_t c_end, Counts& out) {
    try {
      for(std::size_t c = c_begin; c < c_end && !stop.load(std::memory_order_relaxed); ++c) {
        const std::array<std::uint32_t, 3> here{
          {std::uint32_t(c % g[0]), std::uint32_t((c / g[0]) % g[1]), std::uint32_t(c / (g[0] * g[1]))}};
        for(std::uint32_t a = start[c]; a < start[c + 1]; ++a) {
          const Face& x = faces[members[a]];
          for(std::uint32_t b = a + 1; b < start[c + 1]; ++b) {
            const Face& y = faces[members[b]];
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
              if(stop_at_first) {
                stop = true;
                return;
              }
            }
          }
        }
      }
    } catch(...) {
      out.error = std::current_exception();
      stop = true;
    }
  };
  if(threads == 0)
    threads = self_intersection_threads(pairs_bound);
  std::vector<Counts> counts(threads);
  if(threads == 1) {
    run_cells(0, std::size_t(cells), counts[0]);
  } else {
    std::vector<std::size_t> bounds{0};
    std::uint64_t work = 0;
    for(std::size_t c = 0; c < cells && bounds.size() < threads; ++c) {
      const std::uint64_t m = start[c + 1] - start[c];
      work += m * (m - 1) / 2;
      if(work * threads >= pairs_bound * bounds.size())
        bounds.push_back(c + 1);
    }
    while(bounds.size() <= threads)
      bounds.push_back(std::size_t(cells));
    bounds.back() = std::size_t(cells);
    std::vector<std::thread> pool;
    for(std::size_t t = 1; t < threads; ++t) {
      try {
        pool.emplace_back(run_cells, bounds[t], bounds[t + 1], std::ref(counts[t]));
      } catch(const std::system_error&) { // no thread to be had: this one does the range
        run_cells(bounds[t], bounds[t + 1], counts[t]);
      }
    }
    run_cells(bounds[0], bounds[1], counts[0]);
    for(auto& th : pool)
      th.join();
  }
  for(const Counts& k : counts) {
    if(k.error)
      std::rethrow_exception(k.error);
    found += k.found;
    st.candidate_pairs += k.candidates;
    st.exact_pairs += k.exact;
  }
  if(stop_at_first && found > 0)
    return 1;
  return found;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SELF_INTERSECTIONS_H
