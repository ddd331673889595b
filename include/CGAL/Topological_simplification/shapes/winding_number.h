// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Generalized winding numbers of a triangle soup (Jacobson, Kavan and
// Sorkine-Hornung 2013), evaluated fast as in Barill, Dickson, Schmidt, Levin
// and Jacobson 2018 ("Fast winding numbers for soups and clouds").
//
// w(q) = (1 / 4 pi) sum over triangles of the signed solid angle the triangle
// subtends at q. It is 1 inside and 0 outside a closed outward-oriented
// surface, and degrades gracefully on open, self-intersecting or non-manifold
// soups, so {w >= 1/2} is a sensible solid for any of them (ray parity is not).
//
// A bounding volume hierarchy (median splits) stores per node the area
// weighted centre p of its triangles, the radius r of a ball about p holding
// them, and the first two terms of the Taylor expansion of the solid-angle
// kernel about p (Barill et al.'s order 2): the dipole N = sum a_i n_i, the
// 3x3 moment M = sum a_i n_i (c_i - p)^T (a_i n_i: area-weighted normal, c_i:
// centroid) and the 3x3x3 moment T = sum n_i (x) integral (x - p)(x - p)^T
// (exact over each triangle). With f(x) = (x - q) / |x - q|^3 the kernel,
// a node seen from q at distance d = |p - q| > beta r contributes
//   (1 / 4 pi) [ N.f(p) + Df(p) : M + (1/2) D^2 f(p) : T ],
// others are opened; the triangles of near leaves use the exact solid angle
// of Van Oosterom and Strackee (1983).
//
// A triangle much longer than the soup's typical edge (CAD files fan-
// triangulate flat faces into long slivers) would give its leaf a radius
// that opens the leaf for every query near the sliver: such triangles are
// bisected for the hierarchy (solid angles are additive, so w is the same
// up to rounding), into at most 4 times the triangles so that the build
// stays cheap. On noisy/cycloidal.ply queries near the surface are 2.4
// times faster.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_WINDING_NUMBER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_WINDING_NUMBER_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// The signed solid angle of triangle (a, b, c) seen from the origin (a, b, c
// given relative to the query point), Van Oosterom and Strackee:
// tan(omega / 2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (b.c)|a| + (c.a)|b|).
// Positive when the triangle is counterclockwise seen from the origin's side
// opposite to its normal, i.e. the origin is behind it (inside).
inline double triangle_solid_angle(const double* a, const double* b, const double* c)
{
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  const double lc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                     a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const double bc = b[0] * c[0] + b[1] * c[1] + b[2] * c[2];
  const double ca = c[0] * a[0] + c[1] * a[1] + c[2] * a[2];
  const double den = la * lb * lc + ab * lc + bc * la + ca * lb;
  return 2 * std::atan2(det, den);
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// The generalized winding number of a triangle soup, evaluated with a hierarchy whose far
/// nodes use a Taylor expansion (dipole and two corrections, Barill et al.'s order 2) of the
/// solid-angle kernel and whose near triangles use exact solid angles (Barill et al. 2018).
/// Build once, query many points; queries are `const` and may run concurrently.
class Fast_winding_number
{
public:
  /// The point type: EPICK points.
  using Point = Triangle_soup::Point;

  /// Builds the hierarchy of `soup`. A node is approximated for queries farther from its
  /// centre than `beta` times its radius: larger is more accurate and slower (`beta = 2`
  /// gives errors around 1e-4 on typical meshes).
  /// \throws Invalid_input when `beta` is not finite and positive or an index is out of range.
  explicit Fast_winding_number(const Triangle_soup& soup, double beta = 2.0) : beta_(beta)
  {
    if(!(beta > 0) || !std::isfinite(beta))
      throw Invalid_input("Fast_winding_number: beta must be finite and positive");
    for(const auto& t : soup.triangles)
      for(std::uint32_t v : t)
        if(v >= soup.points.size())
          throw Invalid_input("Fast_winding_number: triangle index " + std::to_string(v) + " out of range");
    const std::vector<double> pieces = subdivided_triangles(soup);
    const std::size_t nt = pieces.size() / 9;
    std::vector<std::uint32_t> order(nt);
    std::iota(order.begin(), order.end(), std::uint32_t(0));
    std::vector<double> centroid(3 * nt);
    for(std::size_t t = 0; t < nt; ++t)
      for(std::size_t a = 0; a < 3; ++a)
        centroid[3 * t + a] = (pieces[9 * t + a] + pieces[9 * t + 3 + a] + pieces[9 * t + 6 + a]) / 3;
    nodes_.reserve(2 * (nt / leaf_size + 1));
    if(nt > 0) {
      nodes_.emplace_back();
      build(0, order, 0, nt, centroid);
    }
    // Triangles in leaf order, flattened.
    tri_.resize(9 * nt);
    for(std::size_t i = 0; i < nt; ++i)
      std::copy_n(pieces.begin() + std::ptrdiff_t(9 * std::size_t(order[i])), 9,
                  tri_.begin() + std::ptrdiff_t(9 * i));
    // Expansions: each node from its own triangles, so in any order; on two
    // threads, split where half of the work (triangles over all nodes) is done.
    std::size_t work = 0;
    for(const Node& n : nodes_)
      work += n.tri_end - n.tri_begin;
    std::size_t split = 0;
    for(std::size_t done = 0; split < nodes_.size() && 2 * done < work; ++split)
      done += nodes_[split].tri_end - nodes_[split].tri_begin;
    internal::run_side_by_side(
      internal::use_second_thread(work, 0, std::size_t(1) << 18),
      [&]() {
        for(std::size_t n = 0; n < split; ++n)
          expand(nodes_[n]);
      },
      [&]() {
        for(std::size_t n = split; n < nodes_.size(); ++n)
          expand(nodes_[n]);
      });
  }

  /// The winding number at `q`.
  double operator()(const Point& q) const
  {
    if(nodes_.empty())
      return 0;
    const double qx = q.x(), qy = q.y(), qz = q.z();
    double sum = 0;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while(top > 0) {
      const Node& n = nodes_[stack[--top]];
      const double rx = n.p[0] - qx, ry = n.p[1] - qy, rz = n.p[2] - qz;
      const double d2 = rx * rx + ry * ry + rz * rz;
      if(d2 > beta_ * beta_ * n.r2) {
        const double inv = 1 / std::sqrt(d2);
        const double inv3 = inv * inv * inv;
        const double* M = n.M;
        const double rMr = rx * (M[0] * rx + M[1] * ry + M[2] * rz) + ry * (M[3] * rx + M[4] * ry + M[5] * rz) +
                           rz * (M[6] * rx + M[7] * ry + M[8] * rz);
        // Second order: T[j] is the symmetric 3x3 (xx, xy, xz, yy, yz, zz) of component j.
        const double r[3] = {rx, ry, rz};
        double trr = 0, kkl = 0, jtr = 0;
        for(int j = 0; j < 3; ++j) {
          const double* S = n.T + 6 * j;
          const double Sr[3] = {S[0] * rx + S[1] * ry + S[2] * rz, S[1] * rx + S[3] * ry + S[4] * rz,
                                S[2] * rx + S[4] * ry + S[5] * rz};
          trr += r[j] * (Sr[0] * rx + Sr[1] * ry + Sr[2] * rz); // T(r, r, r)
          kkl += Sr[j];                                          // sum_kl T_kkl r_l
          jtr += r[j] * (S[0] + S[3] + S[5]);                    // sum_j r_j sum_k T_jkk
        }
        const double inv5 = inv3 * inv * inv;
        sum += (n.N[0] * rx + n.N[1] * ry + n.N[2] * rz + M[0] + M[4] + M[8]) * inv3 - 3 * rMr * inv5 +
               0.5 * (-3 * inv5 * (2 * kkl + jtr) + 15 * inv5 * inv * inv * trr);
        continue;
      }
      if(n.leaf) {
        for(std::uint32_t t = n.begin; t < n.end; ++t) {
          const double* c = &tri_[9 * std::size_t(t)];
          const double a[3] = {c[0] - qx, c[1] - qy, c[2] - qz};
          const double b[3] = {c[3] - qx, c[4] - qy, c[5] - qz};
          const double e[3] = {c[6] - qx, c[7] - qy, c[8] - qz};
          sum += internal::triangle_solid_angle(a, b, e);
        }
        continue;
      }
      stack[top++] = n.begin;
      stack[top++] = n.begin + 1;
    }
    return sum / (4 * 3.14159265358979323846);
  }

  /// The winding numbers at `points`, in order; on two threads when there are many points
  /// and two cores (each point is independent, so the values do not depend on it).
  std::vector<double> operator()(const std::vector<Point>& points) const
  {
    std::vector<double> w(points.size());
    internal::for_two_halves(internal::use_second_thread(points.size(), 0, 2048), points.size(),
                             [&](std::size_t begin, std::size_t end) {
                               for(std::size_t i = begin; i < end; ++i)
                                 w[i] = (*this)(points[i]);
                             });
    return w;
  }

  /// True when `q` is inside the soup's solid: winding number at least 1/2.
  bool inside(const Point& q) const { return (*this)(q) >= 0.5; }

  /// Number of nodes of the hierarchy.
  std::size_t number_of_nodes() const { return nodes_.size(); }
  /// Number of triangles of the hierarchy: the soup's, with those much longer than its
  /// median edge bisected.
  std::size_t number_of_triangles() const { return tri_.size() / 9; }

private:
  static constexpr std::size_t leaf_size = 8;

  struct Node
  {
    bool leaf = false;
    std::uint32_t begin = 0, end = 0; // leaf: triangle range; inner: first child (second is begin + 1)
    double p[3] = {0, 0, 0};          // expansion centre
    double r2 = 0;                    // squared radius about p
    double N[3] = {0, 0, 0};          // sum of area-weighted normals
    double M[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0}; // sum a_i n_i (c_i - p)^T, row-major
    double T[18] = {};                         // sum n_i (x) integral of (x - p)(x - p)^T, per normal component
    std::uint32_t tri_begin = 0, tri_end = 0;  // triangles below the node
  };

  static double coordinate(const Point& p, int a) { return a == 0 ? p.x() : a == 1 ? p.y() : p.z(); }

  // The soup's triangles, 9 coordinates each, those with an edge longer than
  // twice the median edge bisected across their longest edge until none is.
  // At most 4 times the triangles (plus 4096), so that the hierarchy stays
  // cheap to build: the length allowed doubles until an estimate of the
  // pieces (twice the area ratio of each long triangle) fits, and again if
  // the subdivision overruns.
  static std::vector<double> subdivided_triangles(const Triangle_soup& soup)
  {
    using Corners = std::array<double, 9>;
    auto squared_edge = [](const Corners& x, int k) {
      double d2 = 0;
      for(int a = 0; a < 3; ++a) {
        const double d = x[std::size_t(3 * k + a)] - x[std::size_t(3 * ((k + 1) % 3) + a)];
        d2 += d * d;
      }
      return d2;
    };
    auto corners = [&soup](std::size_t t) {
      Corners x;
      for(int k = 0; k < 3; ++k)
        for(int a = 0; a < 3; ++a)
          x[std::size_t(3 * k + a)] = coordinate(soup.points[soup.triangles[t][std::size_t(k)]], a);
      return x;
    };
    const std::size_t nt = soup.triangles.size();
    std::vector<double> out;
    if(nt == 0)
      return out;
    std::vector<double> longest(nt); // squared longest edge per triangle
    double allowed2;                 // squared length allowed: (2 median)^2
    {
      std::vector<double> edges(3 * nt);
      for(std::size_t t = 0; t < nt; ++t) {
        const Corners x = corners(t);
        for(int k = 0; k < 3; ++k)
          edges[3 * t + std::size_t(k)] = squared_edge(x, k);
        longest[t] = std::max({edges[3 * t], edges[3 * t + 1], edges[3 * t + 2]});
      }
      std::nth_element(edges.begin(), edges.begin() + std::ptrdiff_t(edges.size() / 2), edges.end());
      allowed2 = 4 * edges[edges.size() / 2];
    }
    // A median of 0 (mostly degenerate triangles) or NaN: nothing to compare
    // with, and doubling 0 would never end the search below.
    if(!(allowed2 > 0))
      allowed2 = std::numeric_limits<double>::infinity();
    const std::size_t cap = 4 * nt + 4096;
    auto splits = [&](double l2) { return l2 > allowed2 && std::isfinite(l2); };
    auto estimate = [&]() {
      double pieces = 0;
      for(double l2 : longest)
        pieces += splits(l2) ? 2 * l2 / allowed2 : 1.0;
      return pieces;
    };
    while(estimate() > double(cap))
      allowed2 *= 4;
    out.reserve(9 * nt);
    std::vector<Corners> stack;
    for(;;) {
      out.clear();
      bool over = false;
      for(std::size_t t = 0; t < nt && !over; ++t) {
        const Corners x0 = corners(t);
        if(!splits(longest[t])) {
          out.insert(out.end(), x0.begin(), x0.end());
          continue;
        }
        stack.assign(1, x0);
        while(!stack.empty() && !over) {
          const Corners x = stack.back();
          stack.pop_back();
          int e = 0;
          double e2 = squared_edge(x, 0);
          for(int k = 1; k < 3; ++k)
            if(squared_edge(x, k) > e2) {
              e = k;
              e2 = squared_edge(x, k);
            }
          if(e2 > allowed2) {
            // Halves sharing the midpoint of edge (e, e + 1), same orientation.
            const std::size_t i = std::size_t(3 * e), j = std::size_t(3 * ((e + 1) % 3));
            Corners y = x, z = x;
            for(std::size_t a = 0; a < 3; ++a)
              y[j + a] = z[i + a] = 0.5 * (x[i + a] + x[j + a]);
            stack.push_back(y);
            stack.push_back(z);
          } else {
            out.insert(out.end(), x.begin(), x.end());
            over = out.size() / 9 > cap;
          }
        }
      }
      if(!over)
        return out;
      allowed2 *= 4;
    }
  }

  void build(std::size_t node, std::vector<std::uint32_t>& order, std::size_t b, std::size_t e,
             const std::vector<double>& centroid)
  {
    nodes_[node].tri_begin = std::uint32_t(b);
    nodes_[node].tri_end = std::uint32_t(e);
    if(e - b <= leaf_size) {
      nodes_[node].leaf = true;
      nodes_[node].begin = std::uint32_t(b);
      nodes_[node].end = std::uint32_t(e);
      return;
    }
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for(std::size_t i = b; i < e; ++i)
      for(int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], centroid[3 * order[i] + std::size_t(a)]);
        hi[a] = std::max(hi[a], centroid[3 * order[i] + std::size_t(a)]);
      }
    int axis = 0;
    for(int a = 1; a < 3; ++a)
      if(hi[a] - lo[a] > hi[axis] - lo[axis])
        axis = a;
    const std::size_t mid = b + (e - b) / 2;
    std::nth_element(order.begin() + std::ptrdiff_t(b), order.begin() + std::ptrdiff_t(mid),
                     order.begin() + std::ptrdiff_t(e), [&](std::uint32_t s, std::uint32_t t) {
                       return centroid[3 * s + std::size_t(axis)] < centroid[3 * t + std::size_t(axis)];
                     });
    const std::size_t child = nodes_.size();
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[node].begin = std::uint32_t(child);
    build(child, order, b, mid, centroid);
    build(child + 1, order, mid, e, centroid);
  }

  void expand(Node& n)
  {
    double area = 0, cp[3] = {0, 0, 0};
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for(std::uint32_t t = n.tri_begin; t < n.tri_end; ++t) {
      const double* c = &tri_[9 * std::size_t(t)];
      double an[3];
      area_normal(c, an);
      const double a = std::sqrt(an[0] * an[0] + an[1] * an[1] + an[2] * an[2]);
      area += a;
      for(int k = 0; k < 3; ++k) {
        cp[k] += a * (c[k] + c[3 + k] + c[6 + k]) / 3;
        for(int v = 0; v < 3; ++v) {
          lo[k] = std::min(lo[k], c[3 * v + k]);
          hi[k] = std::max(hi[k], c[3 * v + k]);
        }
      }
    }
    for(int k = 0; k < 3; ++k)
      n.p[k] = area > 0 ? cp[k] / area : (lo[k] + hi[k]) / 2;
    n.r2 = 0;
    for(std::uint32_t t = n.tri_begin; t < n.tri_end; ++t) {
      const double* c = &tri_[9 * std::size_t(t)];
      double an[3];
      area_normal(c, an);
      for(int v = 0; v < 3; ++v) {
        double d2 = 0;
        for(int k = 0; k < 3; ++k)
          d2 += (c[3 * v + k] - n.p[k]) * (c[3 * v + k] - n.p[k]);
        n.r2 = std::max(n.r2, d2);
      }
      // Integral over the triangle of (x - p)(x - p)^T: (A / 12) (sum v v^T + s s^T),
      // v the corners relative to p and s their sum; times the unit normal gives an / 12.
      double v[3][3], sv[3] = {0, 0, 0};
      for(int w = 0; w < 3; ++w)
        for(int k = 0; k < 3; ++k) {
          v[w][k] = c[3 * w + k] - n.p[k];
          sv[k] += v[w][k];
        }
      static const int kk[6] = {0, 0, 0, 1, 1, 2}, ll[6] = {0, 1, 2, 1, 2, 2};
      for(int j = 0; j < 3; ++j) {
        n.N[j] += an[j];
        for(int k = 0; k < 3; ++k)
          n.M[3 * j + k] += an[j] * sv[k] / 3;
        for(int e = 0; e < 6; ++e) {
          const int k = kk[e], l = ll[e];
          n.T[6 * j + e] += an[j] / 12 * (v[0][k] * v[0][l] + v[1][k] * v[1][l] + v[2][k] * v[2][l] + sv[k] * sv[l]);
        }
      }
    }
  }

  static void area_normal(const double* c, double* an)
  {
    const double u[3] = {c[3] - c[0], c[4] - c[1], c[5] - c[2]};
    const double v[3] = {c[6] - c[0], c[7] - c[1], c[8] - c[2]};
    an[0] = 0.5 * (u[1] * v[2] - u[2] * v[1]);
    an[1] = 0.5 * (u[2] * v[0] - u[0] * v[2]);
    an[2] = 0.5 * (u[0] * v[1] - u[1] * v[0]);
  }

  double beta_;
  std::vector<Node> nodes_;
  std::vector<double> tri_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_WINDING_NUMBER_H
