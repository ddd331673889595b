// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one triangle-pair predicate of the package: whether two triangles of
// a mesh or a soup meet other than in what they share, with the semantics of
// CGAL::Polygon_mesh_processing::self_intersections(): two triangles that
// share an edge intersect iff they are coplanar and fold onto each other;
// two that share one vertex iff the edge of one opposite the shared vertex
// meets the other; two without a common vertex iff they meet; two with the
// same three vertices always. Both self-intersection searches use it: the
// mesh checks (count_self_intersections()) and the constraints of the
// tetrahedralization (mark_intersecting_triangles()).
//
// Most pairs are settled by a certificate of disjointness evaluated in
// double precision with a proven error bound (a plane that strictly
// separates the two triangles, or for an edge-sharing pair the fourth
// vertex on the far side of the shared edge). Only what no certificate
// settles goes to the exact predicates of the kernel. The certificates only
// ever conclude "disjoint", and only when this is exactly true, so the
// answer is that of the exact predicates.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TRIANGLE_PAIR_INTERSECTION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TRIANGLE_PAIR_INTERSECTION_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <CGAL/Topological_simplification/shapes/internal/vec3.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Relative and absolute error margins of the double-precision evaluations
// below: far above the proven bounds (a few units in the last place times
// the sum of absolute values of the terms), and the absolute one above
// anything underflow can lose.
constexpr double certificate_relative_margin = 1e-12;
constexpr double certificate_absolute_margin = 1e-280;

inline double abs_dot3(const Vec3& a, const Vec3& b)
{
  return std::abs(a[0] * b[0]) + std::abs(a[1] * b[1]) + std::abs(a[2] * b[2]);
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

// Whether the triangles x and y (vertex ids, `point(v)` the point of v; no
// three collinear points in either) meet other than in what they share (see
// the top of this header). Two common vertices make a common edge where
// `shared_pair_is_edge()` says so (asked only then): in a soup always; in a
// halfedge mesh only where the two faces are adjacent across that edge.
// Otherwise (two edges of a non-manifold mesh joining the same vertices)
// the pair is tested as sharing only its first common vertex in x's order,
// as PMP does. `exact_tests` counts the pairs that needed the exact
// predicates (no certificate applies without double coordinates).
template <class PointOf, class SharedPairIsEdge>
bool triangles_meet_improperly(const std::array<std::uint32_t, 3>& x, const std::array<std::uint32_t, 3>& y,
                               const PointOf& point, SharedPairIsEdge&& shared_pair_is_edge, std::size_t& exact_tests)
{
  using Point = std::decay_t<decltype(point(x[0]))>;
  using K = typename CGAL::Kernel_traits<Point>::Kernel;
  constexpr bool certify = std::is_same<typename K::FT, double>::value;
  auto vec = [&](std::uint32_t v) -> Vec3 {
    const Point& p = point(v);
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  };
  typename K::Construct_triangle_3 triangle = K().construct_triangle_3_object();
  typename K::Construct_segment_3 segment = K().construct_segment_3_object();
  typename K::Do_intersect_3 do_intersect = K().do_intersect_3_object();
  int shared = 0, in_y[3] = {-1, -1, -1}; // in_y[i]: the position in y of x[i], or -1
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(x[std::size_t(i)] == y[std::size_t(j)]) {
        in_y[i] = j;
        ++shared;
      }
  if(shared == 3) { // the same triangle twice
    ++exact_tests;
    return true;
  }
  if(shared == 2 && shared_pair_is_edge()) {
    // Edge (p, q) in x's order after r, the vertex of x off it; s, that of y.
    std::size_t k = 0, m = 0;
    while(in_y[k] >= 0)
      ++k;
    while(int(m) == in_y[(k + 1) % 3] || int(m) == in_y[(k + 2) % 3])
      ++m;
    const std::uint32_t p = x[(k + 1) % 3], q = x[(k + 2) % 3], r = x[k], s = y[m];
    if(certify && certainly_unfolded(vec(p), vec(q), vec(r), vec(s)))
      return false;
    ++exact_tests;
    return CGAL::coplanar(point(q), point(r), point(p), point(s)) &&
           CGAL::coplanar_orientation(point(p), point(q), point(r), point(s)) == CGAL::POSITIVE;
  }
  if(shared >= 1) {
    // The edge of each opposite the first common vertex against the other.
    std::size_t i = 0;
    while(in_y[i] < 0)
      ++i;
    const std::size_t j = std::size_t(in_y[i]);
    const std::uint32_t b = x[(i + 1) % 3], c = x[(i + 2) % 3], d = y[(j + 1) % 3], e = y[(j + 2) % 3];
    if(certify && shared == 1 && certainly_only_vertex(vec(x[i]), vec(b), vec(c), vec(d), vec(e)))
      return false;
    ++exact_tests;
    const auto tx = triangle(point(x[0]), point(x[1]), point(x[2]));
    const auto ty = triangle(point(y[0]), point(y[1]), point(y[2]));
    return do_intersect(tx, segment(point(d), point(e))) || do_intersect(ty, segment(point(b), point(c)));
  }
  if(certify && certainly_disjoint({{vec(x[0]), vec(x[1]), vec(x[2])}}, {{vec(y[0]), vec(y[1]), vec(y[2])}}))
    return false;
  ++exact_tests;
  return do_intersect(triangle(point(x[0]), point(x[1]), point(x[2])), triangle(point(y[0]), point(y[1]), point(y[2])));
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TRIANGLE_PAIR_INTERSECTION_H
