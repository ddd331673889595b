// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 for simplicial complexes in 3D (Section 6.2 of the paper): a
// closed, manifold, outward-oriented triangle mesh bounding a solid with
// exactly the homology of the shape complex S = {cells with negative time}
// of a triangulated 3-ball (TetGen output, a Delaunay triangulation, ...)
// given as any model of EmbeddedCellComplex whose cells are simplices: the
// contourer sees it through the concept only (cell ids, dimensions, facets,
// co-facets, vertices, points).
//
// Method: localized refinement, then Marching Tetrahedra.
//
//  * A cell is nontrivial when it is positive although all its vertices are
//    negative. From low to high dimension, an edge is subdivided when it is
//    nontrivial, a triangle when it is nontrivial or has a subdivided edge, a
//    tetrahedron when it is nontrivial or has a subdivided triangle.
//    Subdividing a cell adds a vertex at its barycentre and cones the pieces
//    of its boundary to it (a star subdivision). Every subdivided cell is
//    positive (a cell of S has all its faces in S), so every new vertex is an
//    outside vertex, and afterwards a simplex of the refined complex R is
//    inside exactly when all its vertices are; the inside simplices of R are
//    exactly the cells of S (none of them was subdivided).
//  * Marching Tetrahedra on R: in every tetrahedron the surface separates
//    its inside vertices from its outside ones (a triangle or a quadrilateral
//    split along its shorter diagonal), with one mesh vertex per crossed edge
//    of R, shared by all tetrahedra around the edge. This is the zero set of
//    the piecewise-linear interpolation of vertex values whose signs are the
//    sides of the vertices, so the solid (the sublevel set) deformation
//    retracts onto the full subcomplex of R on its inside vertices, which is
//    S: the same Betti numbers, exactly. No vertex value is zero, so zero is
//    a regular value and, in a 3-manifold, the zero set is a closed surface:
//    every mesh vertex lies on an edge of R whose star is a disk (interior
//    edge) and the polygons around it close up, so the mesh is edge- and
//    vertex-manifold by construction (the non-manifold configurations of
//    Marching Cubes cannot occur in tetrahedra).
//  * Orientation: each tetrahedron of R inherits the orientation sign of its
//    tetrahedron of the complex (exact predicate), and each polygon is
//    oriented from the sign and the vertex configuration, so that normals
//    point from inside to outside.
//  * Border of the complex: a shape touching the border of the ball (a
//    negative vertex on a border triangle, which happens only when a fill
//    reaches it) is closed by coning every such border triangle to a virtual
//    outside vertex beyond the border; its crossings lie a quarter of the
//    shortest edge of the triangle outside, away from the centre of the
//    complex's bounding box (exact for a convex ball, such as a box).
//
// Geometry: crossings on edges of the complex are at the zero of the linear
// interpolation of the vertex values (clamped into [e, 1 - e] along the
// edge); where a vertex's side differs from the sign of its value (it was cut
// or filled) the crossing is halfway; crossings towards a barycentre lie at
// `refined_crossing` of the way from the inside vertex.
//
// Cost: two passes over the cells for the checks (purity, simplices, the
// border) and one over the tetrahedra reading one byte per vertex; facet
// look-ups only in tetrahedra with an inside vertex, filtration look-ups only
// for cells whose vertices are all inside. Memory: a byte per vertex, flat
// hash maps for the crossed edges, the labelled tetrahedra, the (few)
// barycentres and their crossings, and the output.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOUR_SIMPLICIAL_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOUR_SIMPLICIAL_SHAPE_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/Shape_cells.h>
#include <CGAL/Topological_simplification/shapes/Contouring_options.h>
#include <CGAL/Topological_simplification/shapes/internal/flat_hash_map.h>
#include <CGAL/Topological_simplification/shapes/internal/labelled_mesh_output.h>
#include <CGAL/Topological_simplification/shapes/internal/point_coordinates.h>
#include <CGAL/Topological_simplification/shapes/internal/track_recorder.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// What `contour_simplicial_shape()` did: the counts of every contouring
/// (top cells are tetrahedra), and those of the refinement of simplices.
struct Simplicial_contouring_statistics : Contouring_statistics
{
  std::size_t subdivided_edges = 0;       ///< edges that were subdivided (all nontrivial)
  std::size_t subdivided_triangles = 0;   ///< triangles that were subdivided (nontrivial or with a subdivided edge)
  std::size_t border_triangles = 0;       ///< border triangles of the complex coned to the outside (0 unless the shape touches the border)
};

namespace internal {

// `Shape` is a Filtration (its negative cells) or Shape_cells.
template <class Complex, class Shape, class Point>
class Simplicial_contourer
{
  using Cell = typename Complex::Cell;
  using Mesh = CGAL::Surface_mesh<Point>;
  using P3 = std::array<double, 3>;
  using EPoint = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint32_t apex = none - 1; // the virtual vertex beyond the border

public:
  Simplicial_contourer(const Complex& K, const Shape& F, const std::vector<double>& values,
                       const Contouring_options& options, Contour_tracks* tracks)
    : K_(K), F_(F), values_(values), opt_(options), tracks_(tracks)
  {
    const std::string who = "contour_simplicial_shape: ";
    if(std::is_same<Shape, Shape_cells>::value && values.empty())
      throw Invalid_input(who + "the shape's cells need vertex values (they have no times)");
    if(K.dimension() != 3)
      throw Invalid_input(who + "the complex has dimension " + std::to_string(K.dimension()) + ", not 3");
    if(std::uint64_t(F.size()) != std::uint64_t(K.number_of_cells()))
      throw Invalid_input(who + "the filtration has " + std::to_string(F.size()) + " cells but the complex has " +
                          std::to_string(K.number_of_cells()));
    if(!values.empty() && std::uint64_t(values.size()) != std::uint64_t(K.number_of_vertices()))
      throw Invalid_input(who + std::to_string(values.size()) + " vertex values given for a complex of " +
                          std::to_string(K.number_of_vertices()) +
                          " vertices (give none to use the filtration's vertex times)");
    if(!(opt_.refined_crossing > 0 && opt_.refined_crossing < 1))
      throw Invalid_input(who + "refined_crossing must lie in (0, 1)");
    if(!(opt_.minimum_edge_fraction > 0 && opt_.minimum_edge_fraction < 0.5))
      throw Invalid_input(who + "minimum_edge_fraction must lie in (0, 0.5)");
    if(K.number_of_vertices() >= Cell(apex))
      throw Invalid_input(who + "too many vertices for 32-bit mesh indices");
    nv_ = std::uint32_t(K.number_of_vertices());
    inside_.resize(nv_);
    for(std::uint32_t v = 0; v < nv_; ++v)
      inside_[v] = F.is_negative(std::size_t(K.vertex_cell(Cell(v)))) ? 1 : 0;
    check_triangles_and_find_border();
    check_simplices_and_purity();
    build_labels();
    if(!border_.empty()) {
      for(int a = 0; a < 3; ++a) {
        lo_[a] = std::numeric_limits<double>::infinity();
        hi_[a] = -lo_[a];
      }
      for(std::uint32_t v = 0; v < nv_; ++v) {
        const P3 p = kpoint(v);
        for(int a = 0; a < 3; ++a) {
          lo_[a] = std::min(lo_[a], p[a]);
          hi_[a] = std::max(hi_[a], p[a]);
        }
      }
    }
  }

  Simplicial_contouring_statistics run(Mesh& out)
  {
    for(Cell c = 0; c < K_.number_of_cells(); ++c)
      if(K_.cell_dimension(c) == 3)
        process_tetrahedron(c);
    // The offset of the border crossings: a quarter of the shortest edge of a coned border triangle.
    double shortest = std::numeric_limits<double>::infinity();
    for(const auto& b : border_) {
      std::uint32_t v[3];
      int n = 0;
      K_.for_each_vertex(b.first, [&](Cell u) { v[n++] = std::uint32_t(u); });
      for(int a = 0; a < 3; ++a)
        shortest = std::min(shortest, dist2(kpoint(v[a]), kpoint(v[(a + 1) % 3])));
    }
    apex_offset_ = 0.25 * std::sqrt(shortest);
    for(const auto& b : border_)
      process_border(b.first, b.second);
    stats_.table_cells = stats_.cells_visited - stats_.refined_cells;
    write_labelled_triangles(points_, triangles_, out, stats_);
    tracks_.finish(stats_.rejected_faces);
    return stats_;
  }

private:
  // Every triangle lies in one or two tetrahedra (a 3-manifold with
  // border); those in one with an inside vertex are the border to close.
  void check_triangles_and_find_border()
  {
    const std::string who = "contour_simplicial_shape: ";
    for(Cell t = 0; t < K_.number_of_cells(); ++t) {
      if(K_.cell_dimension(t) != 2)
        continue;
      int n = 0;
      Cell tet = 0;
      K_.for_each_cofacet(t, [&](Cell c) {
        ++n;
        tet = c;
      });
      if(n == 0 || n > 2)
        throw Invalid_input(who + "triangle " + std::to_string(t) + " lies in " + std::to_string(n) +
                            " tetrahedra; the complex must be a triangulated 3-ball (1 or 2)");
      if(n == 1) {
        bool any_in = false;
        K_.for_each_vertex(t, [&](Cell v) { any_in = any_in || inside_[std::size_t(v)]; });
        if(any_in)
          border_.push_back({t, tet});
      }
    }
  }

  // Every cell is a simplex (k + 1 vertices: the contourer reads tetrahedra
  // as four vertices), and every vertex and edge lies in a higher simplex.
  void check_simplices_and_purity() const
  {
    const std::string who = "contour_simplicial_shape: ";
    for(Cell c = 0; c < K_.number_of_cells(); ++c) {
      const int k = K_.cell_dimension(c);
      int vertices = 0;
      K_.for_each_vertex(c, [&](Cell) { ++vertices; });
      if(vertices != k + 1)
        throw Invalid_input(who + "cell " + std::to_string(c) + " of dimension " + std::to_string(k) + " has " +
                            std::to_string(vertices) + " vertices; the complex must be simplicial");
      if(k >= 2)
        continue;
      bool has = false;
      K_.for_each_cofacet(c, [&](Cell) { has = true; });
      if(!has)
        throw Invalid_input(who + "cell " + std::to_string(c) + " of dimension " + std::to_string(k) +
                            " is in no higher simplex; the complex must be pure (a triangulated 3-ball)");
    }
  }

  struct Triangle
  {
    std::uint32_t v[3];
    std::uint8_t label;
  };

  // The tetrahedron being processed: its vertices (increasing), the cell ids
  // of its edges by local vertex indices, and which faces are subdivided.
  struct Context
  {
    std::uint32_t v[4];
    Cell edge[4][4];
    Cell triangle[4]; // omitting local vertex i
    bool edge_sub[4][4];
    bool triangle_sub[4];
    std::uint8_t label;
    std::uint64_t cell; // the tetrahedron, or Contour_tracks::virtual_cell beyond the border
  };

  P3 kpoint(std::uint32_t v) const
  {
    return coordinates_3(K_.point(Cell(v)));
  }

  P3 position(std::uint32_t r) const { return r < nv_ ? kpoint(r) : centres_[r - nv_]; }

  bool is_in(std::uint32_t r) const { return r < nv_ && inside_[r]; }

  double value(std::uint32_t v) const
  {
    if constexpr(std::is_same<Shape, Shape_cells>::value)
      return values_[v];
    else
      return values_.empty() ? F_.time(std::size_t(K_.vertex_cell(Cell(v)))) : values_[v];
  }

  static P3 lerp(const P3& a, const P3& b, double t)
  {
    return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
  }

  static double dist2(const P3& a, const P3& b)
  {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  }

  // A vertex at t of the way along the edge of R from inside point a to
  // outside point b (its track; `kind` fixed beyond the border).
  std::uint32_t new_vertex(const P3& a, const P3& b, double t, Vertex_track kind = Vertex_track::on_segment)
  {
    points_.push_back(lerp(a, b, t));
    tracks_.vertex(points_.size() - 1, a, b, kind);
    return std::uint32_t(points_.size() - 1);
  }

  std::uint32_t new_centre(const P3& p)
  {
    centres_.push_back(p);
    return nv_ + std::uint32_t(centres_.size() - 1);
  }

  static int local(const Context& x, std::uint32_t v)
  {
    for(int i = 0; i < 4; ++i)
      if(x.v[i] == v)
        return i;
    return -1;
  }

  // The mesh vertex where the surface crosses the edge of R from inside
  // vertex a to outside vertex b.
  std::uint32_t crossing(const Context& x, std::uint32_t a, std::uint32_t b)
  {
    if(b < nv_) { // an edge of the complex
      const Cell e = x.edge[local(x, a)][local(x, b)];
      if(const std::uint32_t* known = edge_crossing_.find(std::uint64_t(e)))
        return *known;
      double t = 0.5;
      const double fa = value(a), fb = value(b);
      if(fa < 0 && fb >= 0) {
        t = fa / (fa - fb);
        const double m = opt_.minimum_edge_fraction;
        t = std::isfinite(t) ? std::min(std::max(t, m), 1.0 - m) : 0.5;
      }
      const std::uint32_t v = new_vertex(kpoint(a), kpoint(b), t);
      edge_crossing_.insert(std::uint64_t(e), v);
      return v;
    }
    const std::uint64_t key = (std::uint64_t(b) << 32) | a;
    auto it = centre_crossing_.find(key);
    if(it != centre_crossing_.end())
      return it->second;
    P3 p;
    const P3 pa = kpoint(a);
    std::uint32_t v;
    if(b == apex) {
      P3 u;
      double n = 0;
      for(int k = 0; k < 3; ++k) {
        u[k] = pa[k] - 0.5 * (lo_[k] + hi_[k]);
        n += u[k] * u[k];
      }
      n = std::sqrt(n);
      for(int k = 0; k < 3; ++k)
        p[k] = pa[k] + (n > 0 ? apex_offset_ * u[k] / n : (k == 0 ? apex_offset_ : 0.0));
      v = new_vertex(pa, p, 1.0, Vertex_track::fixed);
    } else {
      v = new_vertex(pa, centres_[b - nv_], opt_.refined_crossing);
    }
    centre_crossing_.emplace(key, v);
    return v;
  }

  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Context& x)
  {
    triangles_.push_back(Triangle{{a, b, c}, x.label});
    tracks_.triangle(triangles_.size() - 1, x.cell);
  }

  // Marching Tetrahedra in the tetrahedron r of R whose orientation sign is
  // `sign` (+1: positively oriented in the order given).
  void march(const Context& x, const std::uint32_t* r, int sign)
  {
    int in[4], out[4], ni = 0, no = 0;
    for(int i = 0; i < 4; ++i)
      (is_in(r[i]) ? in[ni++] : out[no++]) = i;
    if(ni == 0 || ni == 4)
      return;
    // Even permutations of (0,1,2,3) starting with each index.
    static const int even[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 0, 1, 3}, {3, 0, 2, 1}};
    auto X = [&](int i, int o) { return crossing(x, r[i], r[o]); };
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if(sign > 0)
        add_triangle(a, b, c, x);
      else
        add_triangle(a, c, b, x);
    };
    if(ni == 1) {
      const int* p = even[in[0]];
      emit(X(p[0], p[1]), X(p[0], p[2]), X(p[0], p[3]));
    } else if(ni == 3) {
      const int* p = even[out[0]];
      emit(X(p[1], p[0]), X(p[3], p[0]), X(p[2], p[0]));
    } else {
      int a = in[0], b = in[1], c = out[0], d = out[1];
      if(parity(a, b, c, d))
        std::swap(c, d);
      const std::uint32_t q[4] = {X(a, c), X(a, d), X(b, d), X(b, c)};
      if(dist2(points_[q[0]], points_[q[2]]) <= dist2(points_[q[1]], points_[q[3]])) {
        emit(q[0], q[1], q[2]);
        emit(q[0], q[2], q[3]);
      } else {
        emit(q[1], q[2], q[3]);
        emit(q[1], q[3], q[0]);
      }
    }
  }

  // 1 when (a,b,c,d) is an odd permutation of (0,1,2,3).
  static int parity(int a, int b, int c, int d)
  {
    const int p[4] = {a, b, c, d};
    int inversions = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i + 1; j < 4; ++j)
        inversions += p[i] > p[j];
    return inversions & 1;
  }

  std::uint32_t centre_of(std::unordered_map<Cell, std::uint32_t>& map, Cell c, std::size_t& counter, bool nontrivial)
  {
    auto it = map.find(c);
    if(it != map.end())
      return it->second;
    P3 p{0, 0, 0};
    int n = 0;
    K_.for_each_vertex(c, [&](Cell v) {
      const P3 q = kpoint(std::uint32_t(v));
      for(int k = 0; k < 3; ++k)
        p[k] += q[k];
      ++n;
    });
    for(int k = 0; k < 3; ++k)
      p[k] /= n;
    const std::uint32_t id = new_centre(p);
    map.emplace(c, id);
    ++counter;
    stats_.nontrivial_cells += nontrivial;
    return id;
  }

  // The pieces of the triangle with local vertices (a, b, c) of the context,
  // coned to the positive vertex X; (a, b, c, X) has orientation `sign`.
  void cone_triangle(const Context& x, int i, const int* abc, std::uint32_t X, int sign)
  {
    if(!x.triangle_sub[i]) {
      const std::uint32_t r[4] = {x.v[abc[0]], x.v[abc[1]], x.v[abc[2]], X};
      march(x, r, sign);
      return;
    }
    bool all_in = true;
    for(int q = 0; q < 3; ++q)
      all_in = all_in && inside_[x.v[abc[q]]];
    const std::uint32_t Ct = centre_of(triangle_centre_, x.triangle[i], stats_.subdivided_triangles,
                                       all_in && !F_.is_negative(std::size_t(x.triangle[i])));
    for(int q = 0; q < 3; ++q) { // cyclic: (a,b), (b,c), (c,a) keep the sign
      const int s = abc[q], t = abc[(q + 1) % 3];
      if(!x.edge_sub[s][t]) {
        const std::uint32_t r[4] = {x.v[s], x.v[t], Ct, X};
        march(x, r, sign);
      } else {
        const std::uint32_t Ce = centre_of(edge_centre_, x.edge[s][t], stats_.subdivided_edges, true);
        const std::uint32_t r1[4] = {x.v[s], Ce, Ct, X}, r2[4] = {Ce, x.v[t], Ct, X};
        march(x, r1, sign);
        march(x, r2, sign);
      }
    }
  }

  // Fills the context of tetrahedron c; returns its orientation sign. Its
  // faces are named by the local indices of their vertices, so any order
  // of the model's facets will do.
  int load(Cell c, Context& x)
  {
    int n = 0;
    K_.for_each_vertex(c, [&](Cell v) { x.v[n++] = std::uint32_t(v); });
    // The local vertices of a face of c, as bits.
    auto local_bits = [&](Cell face) {
      unsigned bits = 0;
      K_.for_each_vertex(face, [&](Cell v) { bits |= 1u << local(x, std::uint32_t(v)); });
      return bits;
    };
    K_.for_each_facet(c, [&](Cell t) {
      const unsigned in_t = local_bits(t);
      int omitted = 0;
      while(in_t & (1u << omitted))
        ++omitted;
      x.triangle[omitted] = t;
      K_.for_each_facet(t, [&](Cell e) {
        const unsigned ends = local_bits(e);
        int a = 0;
        while(!(ends & (1u << a)))
          ++a;
        int b = a + 1;
        while(!(ends & (1u << b)))
          ++b;
        x.edge[a][b] = x.edge[b][a] = e;
      });
    });
    for(int a = 0; a < 4; ++a)
      for(int b = 0; b < 4; ++b)
        x.edge_sub[a][b] = a != b && inside_[x.v[a]] && inside_[x.v[b]] && !F_.is_negative(std::size_t(x.edge[a][b]));
    const std::uint8_t* bits = label_.find(std::uint64_t(c));
    x.cell = std::uint64_t(c);
    x.label = !bits ? 0
              : (*bits & 2) ? std::uint8_t(Change_label::filled)
              : (*bits & 1) ? std::uint8_t(Change_label::cut)
                            : 0;
    const CGAL::Orientation o =
      CGAL::orientation(epoint(x.v[0]), epoint(x.v[1]), epoint(x.v[2]), epoint(x.v[3]));
    if(o == CGAL::COPLANAR)
      throw Invalid_input("contour_simplicial_shape: tetrahedron " + std::to_string(c) + " is flat");
    return o == CGAL::POSITIVE ? 1 : -1;
  }

  EPoint epoint(std::uint32_t v) const
  {
    const P3 p = kpoint(v);
    return EPoint(p[0], p[1], p[2]);
  }

  void process_tetrahedron(Cell c)
  {
    std::uint32_t v[4];
    int n = 0, ni = 0;
    K_.for_each_vertex(c, [&](Cell u) {
      v[n++] = std::uint32_t(u);
      ni += inside_[std::size_t(u)];
    });
    if(ni == 0)
      return;
    ++stats_.cells_visited;
    Context x;
    const int sign = load(c, x);
    bool sub = false;
    for(int i = 0; i < 4; ++i) {
      bool all_in = true, edge_sub = false;
      for(int a = 0; a < 4; ++a) {
        if(a == i)
          continue;
        all_in = all_in && inside_[x.v[a]];
        for(int b = a + 1; b < 4; ++b)
          if(b != i)
            edge_sub = edge_sub || x.edge_sub[a][b];
      }
      x.triangle_sub[i] = edge_sub || (all_in && !F_.is_negative(std::size_t(x.triangle[i])));
      sub = sub || x.triangle_sub[i];
    }
    const bool nontrivial = ni == 4 && !F_.is_negative(std::size_t(c));
    if(!sub && !nontrivial) {
      march(x, x.v, sign);
      return;
    }
    ++stats_.refined_cells;
    stats_.nontrivial_cells += nontrivial;
    P3 p{0, 0, 0};
    for(int i = 0; i < 4; ++i) {
      const P3 q = kpoint(x.v[i]);
      for(int k = 0; k < 3; ++k)
        p[k] += q[k] / 4;
    }
    const std::uint32_t C = new_centre(p);
    for(int i = 0; i < 4; ++i) {
      int abc[3], m = 0;
      for(int j = 0; j < 4; ++j)
        if(j != i)
          abc[m++] = j;
      // (abc, i) against (0,1,2,3): C replaces vertex i on the same side.
      cone_triangle(x, i, abc, C, parity(abc[0], abc[1], abc[2], i) ? -sign : sign);
    }
  }

  // A border triangle t of tetrahedron c with an inside vertex: coned to the
  // virtual outside vertex beyond the border.
  void process_border(Cell t, Cell c)
  {
    ++stats_.border_triangles;
    Context x;
    const int sign = load(c, x);
    int i = 0;
    while(x.triangle[i] != t)
      ++i;
    bool edge_sub = false, all_in = true;
    int abc[3], m = 0;
    for(int j = 0; j < 4; ++j)
      if(j != i) {
        abc[m++] = j;
        all_in = all_in && inside_[x.v[j]];
      }
    for(int a = 0; a < 3; ++a)
      edge_sub = edge_sub || x.edge_sub[abc[a]][abc[(a + 1) % 3]];
    x.triangle_sub[i] = edge_sub || (all_in && !F_.is_negative(std::size_t(t)));
    x.cell = Contour_tracks::virtual_cell;
    // The apex is on the other side of t than vertex i.
    cone_triangle(x, i, abc, apex, parity(abc[0], abc[1], abc[2], i) ? sign : -sign);
  }

  void build_labels()
  {
    if(opt_.cut_cells.empty() && opt_.filled_cells.empty())
      return;
    std::vector<Cell> stack;
    auto mark = [&](const std::vector<std::uint64_t>& cells, std::uint8_t bit, const char* what) {
      for(std::uint64_t c : cells) {
        if(c >= K_.number_of_cells())
          throw Invalid_input(std::string("contour_simplicial_shape: ") + what + " cell " + std::to_string(c) +
                              " is out of range");
        stack.assign(1, Cell(c));
        while(!stack.empty()) {
          const Cell s = stack.back();
          stack.pop_back();
          if(K_.cell_dimension(s) == 3)
            label_[std::uint64_t(s)] |= bit;
          else
            K_.for_each_cofacet(s, [&](Cell u) { stack.push_back(u); });
        }
      }
    };
    mark(opt_.cut_cells, 1, "cut");
    mark(opt_.filled_cells, 2, "filled");
  }

  const Complex& K_;
  const Shape& F_;
  const std::vector<double>& values_;
  const Contouring_options& opt_;
  std::uint32_t nv_ = 0;
  std::vector<std::uint8_t> inside_;
  std::vector<std::pair<Cell, Cell>> border_; // (border triangle, its tetrahedron)
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  double apex_offset_ = 0;
  Track_recorder tracks_;
  Flat_hash_map<std::uint8_t> label_; // of the labelled tetrahedra only
  Flat_hash_map<std::uint32_t> edge_crossing_; // crossed edge -> mesh vertex
  std::unordered_map<Cell, std::uint32_t> edge_centre_, triangle_centre_;
  std::unordered_map<std::uint64_t, std::uint32_t> centre_crossing_;
  std::vector<P3> centres_;
  std::vector<P3> points_;
  std::vector<Triangle> triangles_;
  Simplicial_contouring_statistics stats_;
};

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Contours the shape complex {cells with negative time in `F`} of a
/// triangulated 3-ball `K` into `out` (cleared first): a closed, edge- and
/// vertex-manifold triangle mesh, oriented with normals pointing out of the
/// shape, whose enclosed solid has exactly the Betti numbers of the shape
/// complex (localized refinement and Marching Tetrahedra; the method and its
/// proof are in the comment at the top of this header). Adds the face
/// property `f:label` (`std::uint8_t`, see `Change_label`): a triangle gets
/// `filled` when a filled cell is a face of the tetrahedron of `K` it lies
/// in (for the border cones: of the border triangle's tetrahedron),
/// otherwise `cut` when a cut cell is, otherwise `unchanged`.
///
/// \tparam Complex a model of `EmbeddedCellComplex` whose cells are
///         simplices (for example `Simplicial_complex<Point>` or
///         `Triangulation_3_complex`); its `Point` has `x()`, `y()`, `z()` or
///         `operator[]`.
/// \param K a pure 3D simplicial complex whose triangles each lie in one or
///        two tetrahedra, none of them flat (a triangulated ball).
/// \param F a filtration of `K`, e.g. after simplification; any subcomplex
///        closed under faces is a valid shape.
/// \param vertex_values f at each vertex id (negative inside), for the
///        linear interpolation of crossings; empty to use the filtration's
///        vertex times. Where a vertex's side differs from the sign of its
///        value, crossings are put halfway.
/// \param out the output mesh, cleared first.
/// \param options crossing placement and the cut/fill label source (the
///        same options as `contour_cubical_shape()`).
/// \param tracks when not null, receives where every vertex may move and the tetrahedron of
///        every face (for `smooth_changed_regions()`).
/// \returns counts of what was done.
/// \throws Invalid_input on sizes that do not match `K`, bad options, a
///         complex that is not simplicial, not pure 3D with one or two
///         tetrahedra at every triangle, or a flat tetrahedron met by the
///         surface.
template <class Complex, class Index, class Point>
Simplicial_contouring_statistics contour_simplicial_shape(const Complex& K, const Filtration<Index>& F,
                                                          const std::vector<double>& vertex_values,
                                                          CGAL::Surface_mesh<Point>& out,
                                                          const Contouring_options& options = Contouring_options(),
                                                          Contour_tracks* tracks = nullptr)
{
  check_embedded_cell_complex<Complex>();
  internal::Simplicial_contourer<Complex, Filtration<Index>, Point> contourer(K, F, vertex_values, options, tracks);
  return contourer.run(out);
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The same on the shape's cells alone (the filtration can be freed first):
/// `vertex_values` must be given.
/// \throws Invalid_input as above, and when `vertex_values` is empty.
template <class Complex, class Point>
Simplicial_contouring_statistics contour_simplicial_shape(const Complex& K, const Shape_cells& shape,
                                                          const std::vector<double>& vertex_values,
                                                          CGAL::Surface_mesh<Point>& out,
                                                          const Contouring_options& options = Contouring_options(),
                                                          Contour_tracks* tracks = nullptr)
{
  check_embedded_cell_complex<Complex>();
  internal::Simplicial_contourer<Complex, Shape_cells, Point> contourer(K, shape, vertex_values, options, tracks);
  return contourer.run(out);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOUR_SIMPLICIAL_SHAPE_H
