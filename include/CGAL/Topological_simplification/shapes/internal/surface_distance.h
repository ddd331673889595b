// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The unsigned distance from points to a set of triangles, for the values
// and the gap samples of the tetrahedral path: CGAL's AABB tree of the
// triangles, traversed nearest box first (AABB_tree::traversal_with_priority)
// with the squared distances to boxes and triangles in plain double
// arithmetic. The tree's own closest-point query constructs each projection
// with the kernel, compares distances with a filtered predicate and rebuilds
// its search sphere at every node; on the benchmark meshes this traversal
// answers the same queries about twice as fast, to rounding (the kernel's
// projection is a double construction too). Queries from several threads
// at once are safe: they only read the tree, which is built here.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SURFACE_DISTANCE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SURFACE_DISTANCE_H

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Squared distance from p to the triangle (a, b, c): the closest point is
// found by the Voronoi region of p among the triangle's vertices, edges and
// face, read off the signs of dot products along the edges ab and ac. A
// triangle flat to rounding (the sine of its angle at a below 1e-12) is
// taken as its three edges, which moves the answer by at most its height:
// its regions would come from rounding noise.
inline double point_triangle_squared_distance(const double p[3], const double a[3], const double b[3],
                                              const double c[3])
{
  auto dot = [](const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  // Squared distance from p to o + s e.
  auto to_point_on = [p](const double* o, const double* e, double s) {
    double r = 0;
    for(int i = 0; i < 3; ++i) {
      const double x = p[i] - (o[i] + s * e[i]);
      r += x * x;
    }
    return r;
  };
  double ab[3], ac[3], ap[3], bp[3], cp[3], bc[3];
  for(int i = 0; i < 3; ++i) {
    ab[i] = b[i] - a[i];
    ac[i] = c[i] - a[i];
    bc[i] = c[i] - b[i];
    ap[i] = p[i] - a[i];
    bp[i] = p[i] - b[i];
    cp[i] = p[i] - c[i];
  }
  // The nearest of the three closed edges.
  auto to_segment = [&](const double* o, const double* e, const double* op) {
    const double ee = dot(e, e);
    const double s = ee > 0 ? std::min(1.0, std::max(0.0, dot(op, e) / ee)) : 0.0;
    return to_point_on(o, e, s);
  };
  auto to_edges = [&]() { return std::min({to_segment(a, ab, ap), to_segment(a, ac, ap), to_segment(b, bc, bp)}); };
  const double n[3] = {ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]};
  if(!(dot(n, n) > 1e-24 * dot(ab, ab) * dot(ac, ac)))
    return to_edges();
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if(d1 <= 0 && d2 <= 0)
    return dot(ap, ap); // vertex a
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if(d3 >= 0 && d4 <= d3)
    return dot(bp, bp); // vertex b
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if(d6 >= 0 && d5 <= d6)
    return dot(cp, cp); // vertex c
  // The barycentric coordinates of p's projection on the plane, of c, b and
  // a, times their common denominator |ab x ac|^2 (= va + vb + vc).
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if(vc <= 0 && d1 >= 0 && d3 <= 0 && d1 - d3 > 0)
    return to_point_on(a, ab, d1 / (d1 - d3)); // edge ab
  if(vb <= 0 && d2 >= 0 && d6 <= 0 && d2 - d6 > 0)
    return to_point_on(a, ac, d2 / (d2 - d6)); // edge ac
  const double e4 = d4 - d3, e5 = d5 - d6;
  if(va <= 0 && e4 >= 0 && e5 >= 0 && e4 + e5 > 0)
    return to_point_on(b, bc, e4 / (e4 + e5)); // edge bc
  const double sum = va + vb + vc;
  if(sum > 0 && va >= 0 && vb >= 0 && vc >= 0) { // the face
    const double v = vb / sum, w = vc / sum;
    double r = 0;
    for(int i = 0; i < 3; ++i) {
      const double x = p[i] - (a[i] + v * ab[i] + w * ac[i]);
      r += x * x;
    }
    return r;
  }
  return to_edges(); // rounding left every region undecided
}

template <class K>
class Surface_distance
{
public:
  using Point = typename K::Point_3;
  using Triangle = typename K::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<K, typename std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

  // `triangles` (not empty, none degenerate) must outlive this object.
  explicit Surface_distance(const std::vector<Triangle>& triangles) : tree_(triangles.cbegin(), triangles.cend())
  {
    tree_.build();
  }

  // `bound`: a squared distance from p to a point of the triangles, known
  // beforehand (boxes farther away are not entered), or infinity.
  double squared(const Point& p, double bound = std::numeric_limits<double>::infinity()) const
  {
    Nearest nearest{{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}, bound};
    tree_.traversal_with_priority(p, nearest);
    return nearest.best;
  }

  double operator()(const Point& p, double bound = std::numeric_limits<double>::infinity()) const
  {
    return std::sqrt(squared(p, bound));
  }

  // For the other queries (segments against the triangles).
  const Tree& tree() const { return tree_; }

private:
  // The traversal traits: a box is entered while it may hold a triangle
  // nearer than the best so far, the nearer of two boxes first.
  struct Nearest
  {
    using Priority = double;
    double q[3];
    double best;

    bool go_further() const { return true; }

    void intersection(const Point&, const Primitive& primitive)
    {
      const Triangle& t = primitive.datum();
      double v[3][3];
      for(int k = 0; k < 3; ++k)
        for(int i = 0; i < 3; ++i)
          v[k][i] = CGAL::to_double(t[k][i]);
      best = std::min(best, point_triangle_squared_distance(q, v[0], v[1], v[2]));
    }

    double to_box(const CGAL::Bbox_3& box) const
    {
      double r = 0;
      for(int i = 0; i < 3; ++i) {
        const double below = box.min(i) - q[i], above = q[i] - box.max(i);
        if(below > 0)
          r += below * below;
        else if(above > 0)
          r += above * above;
      }
      return r;
    }

    template <class Node>
    bool do_intersect(const Point&, const Node& node) const
    {
      return to_box(node.bbox()) < best;
    }

    template <class Node>
    std::pair<bool, Priority> do_intersect_with_priority(const Point&, const Node& node) const
    {
      const double d = to_box(node.bbox());
      return {d < best, -d};
    }
  };

  Tree tree_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SURFACE_DISTANCE_H
