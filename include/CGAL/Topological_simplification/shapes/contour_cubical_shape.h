// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 3 for cubical complexes in 3D (Section 6.2 of the paper): a closed,
// manifold, outward-oriented triangle mesh bounding a solid with exactly the
// homology of the shape complex S = {cells with negative time}.
//
// Method: localized refinement, then contouring of every refined cell.
//
//  * A cell is nontrivial when it is positive although all its vertices are
//    negative. Edges are subdivided when nontrivial; squares when nontrivial
//    or when they contain a subdivided edge; cubes when nontrivial, when they
//    contain a subdivided square, or when their vertex configuration has an
//    ambiguous face or is a "ring" (see internal/cube_contour_table.h).
//    Subdividing a cell adds a vertex at its centre and cones every piece of
//    its boundary to it (Fig. 8): a square becomes triangles, a cube becomes
//    pyramids over its unsubdivided squares and tetrahedra over the triangles
//    of its subdivided squares. Every subdivided cell is positive (a cell of
//    S has all its faces in S, so none of them is nontrivial), so every new
//    centre is an outside vertex, and the refined complex R has the same
//    inside subcomplex as before, as a point set: the union of the closed
//    cells of S. Extra subdivisions of trivial positive cubes change nothing.
//  * In R every cell is trivial: it is inside exactly when all its vertices
//    are. Each cell is contoured from its vertex signs only (Marching Cubes in
//    unrefined cubes, a cone construction in pyramids and tetrahedra), with
//    the same rule on every square (each run of inside corners is cut off on
//    its own, 6-connectivity of the inside), so neighbouring cells produce the
//    same segments on shared faces and share the crossing vertices.
//  * Topology: in every closed cell P of R that is not inside, the inside
//    part of the solid is a collar of the inside subcomplex of the boundary of
//    P, bounded by one disk per loop of the contour on the boundary of P (for
//    cubes the table rules out the one case where this is not so). So in
//    every cell, the solid deformation retracts onto the inside subcomplex of
//    that cell, compatibly on shared faces; gluing these retractions cell by
//    cell shows the solid is homotopy equivalent to the inside subcomplex of
//    R, which is a subdivision of S. Same Betti numbers, exactly.
//  * Embedding: every cell of R is convex (cubes, pyramids on planar squares,
//    tetrahedra), each patch lies in its cell and meets the boundary of the
//    cell only along its contour loops, crossing points lie strictly inside
//    edges. Polygons of 5 or more vertices are fanned from their centroid.
//    `check_mesh()` (mesh_checks.h) verifies the result.
//
// Geometry: in unrefined cubes the vertices are the usual Marching Cubes
// positions, linear interpolation of f along each grid edge between a
// negative and a positive vertex; where nothing changed the output is the
// standard iso-surface (triangulated by the 6-connectivity rule). Crossings on
// the edges of refined cells (towards an edge midpoint, face or cube centre)
// sit at `refined_crossing` of the way from the inside vertex (or, in cubes
// refined only for an ambiguous configuration, at the zero of f interpolated
// towards the mean of the corner values when that mean is positive).
//
// Grid border: the grid is expected to be padded by the caller with one layer
// of outside vertices. A shape touching the border is closed anyway: vertices
// beyond the grid count as outside (positive), one spacing away, and the
// surface crosses those edges halfway.
//
// Cost: one pass over the cubes of the grid reading one byte per vertex;
// filtration look-ups only for cells all of whose vertices are negative, and
// mesh work only in cubes the surface crosses or that hold a nontrivial cell.
// Memory: one byte per vertex, a hash map from crossed edges to mesh vertices,
// and the output.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOUR_CUBICAL_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOUR_CUBICAL_SHAPE_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/Shape_cells.h>
#include <CGAL/Topological_simplification/shapes/Contouring_options.h>
#include <CGAL/Topological_simplification/shapes/internal/labelled_mesh_output.h>
#include <CGAL/Topological_simplification/shapes/internal/cube_contour_table.h>
#include <CGAL/Topological_simplification/shapes/internal/flat_hash_map.h>
#include <CGAL/Topological_simplification/shapes/internal/track_recorder.h>

#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// `Shape` is a Filtration (its negative cells) or Shape_cells.
template <class Shape, class Point>
class Cubical_contourer
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Topo = Cube_topology;

public:
  Cubical_contourer(const Cubical_complex<3>& K, const Shape& F, const std::vector<double>& values,
                    const Contouring_options& options, Contour_tracks* tracks)
    : K_(K), F_(F), values_(values), opt_(options), tracks_(tracks)
  {
    if(std::is_same<Shape, Shape_cells>::value && values.empty())
      throw Invalid_input("contour_cubical_shape: the shape's cells need vertex values (they have no times)");
    if(std::uint64_t(F.size()) != std::uint64_t(K.number_of_cells()))
      throw Invalid_input("contour_cubical_shape: the filtration has " + std::to_string(F.size()) +
                          " cells but the complex has " + std::to_string(K.number_of_cells()));
    if(!values.empty() && std::uint64_t(values.size()) != std::uint64_t(K.number_of_vertices()))
      throw Invalid_input("contour_cubical_shape: " + std::to_string(values.size()) +
                          " vertex values given for a grid of " + std::to_string(K.number_of_vertices()) +
                          " vertices (give none to use the filtration's vertex times)");
    if(!(opt_.refined_crossing > 0 && opt_.refined_crossing < 1))
      throw Invalid_input("contour_cubical_shape: refined_crossing must lie in (0, 1)");
    if(!(opt_.minimum_edge_fraction > 0 && opt_.minimum_edge_fraction < 0.5))
      throw Invalid_input("contour_cubical_shape: minimum_edge_fraction must lie in (0, 0.5)");
    for(int i = 0; i < 3; ++i) {
      n_[i] = K.vertex_counts()[i];
      M_[i] = 2 * n_[i] + 3; // padded Khalimsky size
    }
    inside_.assign(std::size_t(K.number_of_vertices()), 0);
    for(std::uint64_t v = 0; v < K.number_of_vertices(); ++v)
      inside_[v] = F.is_negative(std::size_t(K.vertex_cell(v))) ? 1 : 0;
    if(tracks_.enabled() && !(opt_.cut_cells.empty() && opt_.filled_cells.empty()))
      near_.assign(std::size_t((n_[0] + 1) * (n_[1] + 1) * (n_[2] + 1)), 0);
    build_labels();
    if(!near_.empty())
      dilate_near_changes();
  }

  Contouring_statistics run(Mesh& out)
  {
    const auto& table = cube_configurations();
    for(std::uint64_t k = 0; k <= n_[2]; ++k)
      for(std::uint64_t j = 0; j <= n_[1]; ++j)
        for(std::uint64_t i = 0; i <= n_[0]; ++i)
          process_cube(i, j, k, table);
    write_labelled_triangles(points_, triangles_, out, stats_);
    tracks_.finish(stats_.rejected_faces);
    return stats_;
  }

private:
  using P3 = std::array<double, 3>;
  struct Triangle
  {
    std::uint32_t v[3];
    std::uint8_t label;
  };

  // ---- padded coordinates: vertex (i,j,k) of the grid is padded vertex
  // (i+1, j+1, k+1); padded Khalimsky coordinates are twice the padded vertex
  // coordinates, from 0 to 2n+2 per axis.
  using PK = std::array<std::uint64_t, 3>;

  std::uint64_t key(const PK& X) const { return X[0] + M_[0] * (X[1] + M_[1] * X[2]); }

  bool is_real(const PK& X) const
  {
    for(int a = 0; a < 3; ++a)
      if(X[a] < 2 || X[a] > 2 * n_[a])
        return false;
    return true;
  }

  std::uint64_t real_cell(const PK& X) const
  {
    return K_.cell({X[0] - 2, X[1] - 2, X[2] - 2});
  }

  bool negative_cell(const PK& X) const { return F_.is_negative(std::size_t(real_cell(X))); }

  std::uint64_t real_vertex(const PK& X) const
  {
    return K_.vertex({X[0] / 2 - 1, X[1] / 2 - 1, X[2] / 2 - 1});
  }

  P3 position(const PK& X) const
  {
    P3 p;
    for(int a = 0; a < 3; ++a)
      p[a] = K_.origin()[a] + (double(X[a]) - 2.0) * 0.5 * K_.spacing()[a];
    return p;
  }

  double value(const PK& X) const // f at a real vertex
  {
    const std::uint64_t v = real_vertex(X);
    if constexpr(std::is_same<Shape, Shape_cells>::value)
      return values_[v];
    else
      return values_.empty() ? F_.time(std::size_t(K_.vertex_cell(v))) : values_[v];
  }

  double clamp_t(double t) const
  {
    const double e = opt_.minimum_edge_fraction;
    return std::isfinite(t) ? std::min(std::max(t, e), 1.0 - e) : 0.5;
  }

  // A vertex at t of the way along the edge of the refined complex from
  // inside point a to outside point b (its track).
  std::uint32_t new_vertex(const P3& a, const P3& b, double t)
  {
    points_.push_back(lerp(a, b, t));
    tracks_.vertex(points_.size() - 1, a, b, Vertex_track::on_segment);
    return std::uint32_t(points_.size() - 1);
  }

  std::uint32_t new_polygon_centre(const P3& c)
  {
    points_.push_back(c);
    tracks_.vertex(points_.size() - 1, c, c, Vertex_track::polygon_centre);
    return std::uint32_t(points_.size() - 1);
  }

  static P3 lerp(const P3& a, const P3& b, double t)
  {
    return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
  }

  // The crossing on the grid edge from inside vertex A to outside vertex B.
  std::uint32_t edge_crossing(const PK& A, const PK& B)
  {
    const PK E{(A[0] + B[0]) / 2, (A[1] + B[1]) / 2, (A[2] + B[2]) / 2};
    const std::uint64_t k = key(E) * 8;
    if(const std::uint32_t* found = shared_.find(k))
      return *found;
    double t = 0.5;
    if(is_real(B)) {
      const double fa = value(A), fb = value(B);
      if(fa < 0 && fb >= 0)
        t = fa / (fa - fb);
    }
    const std::uint32_t v = new_vertex(position(A), position(B), clamp_t(t));
    shared_.insert(k, v);
    return v;
  }

  // The crossing from inside vertex A towards the centre C of a subdivided
  // edge or square (shared between the cells around it).
  std::uint32_t centre_crossing(const PK& A, const PK& C)
  {
    int sub = 0;
    for(int a = 0, bit = 1; a < 3; ++a)
      if(A[a] != C[a]) {
        sub += (A[a] > C[a] ? bit : 0);
        bit <<= 1;
      }
    const std::uint64_t k = key(C) * 8 + 1 + std::uint64_t(sub);
    if(const std::uint32_t* found = shared_.find(k))
      return *found;
    const std::uint32_t v = new_vertex(position(A), position(C), opt_.refined_crossing);
    shared_.insert(k, v);
    return v;
  }

  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint8_t label)
  {
    triangles_.push_back(Triangle{{a, b, c}, label});
    tracks_.triangle(triangles_.size() - 1, cube_key_);
  }

  static double dist2(const P3& a, const P3& b)
  {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  }

  // A disk spanning an outward-oriented loop.
  void add_polygon(const std::uint32_t* loop, std::size_t n, std::uint8_t label)
  {
    if(n == 3) {
      add_triangle(loop[0], loop[1], loop[2], label);
    } else if(n == 4) {
      if(dist2(points_[loop[0]], points_[loop[2]]) <= dist2(points_[loop[1]], points_[loop[3]])) {
        add_triangle(loop[0], loop[1], loop[2], label);
        add_triangle(loop[0], loop[2], loop[3], label);
      } else {
        add_triangle(loop[1], loop[2], loop[3], label);
        add_triangle(loop[1], loop[3], loop[0], label);
      }
    } else {
      P3 c{0, 0, 0};
      for(std::size_t i = 0; i < n; ++i)
        for(int a = 0; a < 3; ++a)
          c[a] += points_[loop[i]][a] / double(n);
      const std::uint32_t cv = new_polygon_centre(c);
      for(std::size_t i = 0; i < n; ++i)
        add_triangle(cv, loop[i], loop[(i + 1) % n], label);
    }
  }

  void build_labels()
  {
    auto mark = [&](const std::vector<std::uint64_t>& cells, std::uint8_t bit, const char* what) {
      for(std::uint64_t c : cells) {
        if(c >= K_.number_of_cells())
          throw Invalid_input(std::string("contour_cubical_shape: ") + what + " cell " + std::to_string(c) +
                              " is out of range");
        const auto x = K_.coordinates(c);
        // The cubes containing the cell: for each even coordinate both sides.
        std::uint64_t lo[3], hi[3];
        for(int a = 0; a < 3; ++a) {
          const std::uint64_t X = x[a] + 2;
          lo[a] = (X & 1u) ? X : X - 1;
          hi[a] = (X & 1u) ? X : X + 1;
        }
        for(std::uint64_t z = lo[2]; z <= hi[2]; z += 2)
          for(std::uint64_t y = lo[1]; y <= hi[1]; y += 2)
            for(std::uint64_t w = lo[0]; w <= hi[0]; w += 2) {
              cube_label_[key({w, y, z})] |= bit;
              if(!near_.empty())
                near_[cube_index((w - 1) / 2, (y - 1) / 2, (z - 1) / 2)] = 1;
            }
      }
    };
    mark(opt_.cut_cells, 1, "cut");
    mark(opt_.filled_cells, 2, "filled");
  }

  // Cubes (i, j, k) of the loop in run(), 0 to n per axis.
  std::size_t cube_index(std::uint64_t i, std::uint64_t j, std::uint64_t k) const
  {
    return std::size_t(i + (n_[0] + 1) * (j + (n_[1] + 1) * k));
  }

  // The labelled cubes (marked in near_) grown to those within track_margin
  // cubes of one (Chebyshev distance): a box dilation, one axis at a time.
  void dilate_near_changes()
  {
    const std::uint64_t m[3] = {n_[0] + 1, n_[1] + 1, n_[2] + 1};
    const std::int64_t r = std::int64_t(std::min<std::size_t>(opt_.track_margin, 1u << 20));
    std::vector<std::uint8_t> line;
    for(int a = 0; a < 3; ++a) {
      const std::uint64_t stride = a == 0 ? 1 : a == 1 ? m[0] : m[0] * m[1];
      const std::int64_t len = std::int64_t(m[a]);
      line.resize(std::size_t(len));
      for(std::uint64_t k = 0; k < (a == 2 ? 1 : m[2]); ++k)
        for(std::uint64_t j = 0; j < (a == 1 ? 1 : m[1]); ++j)
          for(std::uint64_t i = 0; i < (a == 0 ? 1 : m[0]); ++i) {
            const std::size_t base = cube_index(i, j, k);
            // Distance to the last marked cube before, then after.
            std::int64_t last = -(r + 1);
            for(std::int64_t x = 0; x < len; ++x) {
              if(near_[base + std::size_t(x) * stride])
                last = x;
              line[std::size_t(x)] = x - last <= r;
            }
            last = len + r + 1;
            for(std::int64_t x = len - 1; x >= 0; --x) {
              if(near_[base + std::size_t(x) * stride])
                last = x;
              near_[base + std::size_t(x) * stride] = line[std::size_t(x)] || last - x <= r;
            }
          }
    }
  }

  std::uint8_t cube_label(const PK& Q) const
  {
    if(cube_label_.empty())
      return 0;
    const std::uint8_t* found = cube_label_.find(key(Q));
    if(!found)
      return 0;
    return (*found & 2) ? std::uint8_t(Change_label::filled) : std::uint8_t(Change_label::cut);
  }

  void process_cube(std::uint64_t i, std::uint64_t j, std::uint64_t k, const std::array<Cube_configuration, 256>& table)
  {
    // Corners in padded Khalimsky coordinates, and the inside mask.
    PK corner[8];
    unsigned mask = 0;
    for(int c = 0; c < 8; ++c) {
      const std::uint64_t I = i + (c & 1), J = j + ((c >> 1) & 1), L = k + ((c >> 2) & 1);
      corner[c] = {2 * I, 2 * J, 2 * L};
      const bool real = I >= 1 && I <= n_[0] && J >= 1 && J <= n_[1] && L >= 1 && L <= n_[2];
      if(real && inside_[(I - 1) + n_[0] * ((J - 1) + n_[1] * (L - 1))])
        mask |= 1u << c;
    }
    if(mask == 0)
      return;
    ++stats_.cells_visited;
    const PK Q{2 * i + 1, 2 * j + 1, 2 * k + 1};
    cube_key_ = key(Q);
    if(!near_.empty())
      tracks_.set_near(near_[cube_index(i, j, k)] != 0);

    // Subdivided edges and squares (only possible where all vertices are in).
    bool edge_sub[12] = {}, face_sub[6] = {};
    bool any_sub = false;
    std::size_t nontrivial = 0;
    for(int e = 0; e < 12; ++e) {
      const int a = Topo::edge_corner[e][0], b = Topo::edge_corner[e][1];
      if((mask >> a & 1u) && (mask >> b & 1u)) {
        const PK& A = corner[a];
        const PK& B = corner[b];
        if(!negative_cell({(A[0] + B[0]) / 2, (A[1] + B[1]) / 2, (A[2] + B[2]) / 2})) {
          edge_sub[e] = any_sub = true;
          ++nontrivial;
        }
      }
    }
    for(int f = 0; f < 6; ++f) {
      bool all_in = true;
      for(int q = 0; q < 4; ++q) {
        all_in = all_in && (mask >> Topo::face_corner[f][q] & 1u);
        face_sub[f] = face_sub[f] || edge_sub[Topo::face_edge(f, q)];
      }
      if(all_in && !negative_cell(face_centre(Q, f))) {
        face_sub[f] = true;
        ++nontrivial;
      }
      any_sub = any_sub || face_sub[f];
    }
    bool cube_nontrivial = false;
    if(mask == 255 && !negative_cell(Q)) {
      cube_nontrivial = true;
      ++nontrivial;
    }
    stats_.nontrivial_cells += nontrivial;
    const bool cone = cube_nontrivial || any_sub || table[mask].needs_cone;
    if(mask == 255 && !cone)
      return; // entirely inside
    const std::uint8_t label = cube_label(Q);
    if(!cone) {
      ++stats_.table_cells;
      std::uint32_t loop[12];
      for(const auto& edges : table[mask].loops) {
        std::size_t n = 0;
        for(int e : edges) {
          const int a = Topo::edge_corner[e][0], b = Topo::edge_corner[e][1];
          loop[n++] = (mask >> a & 1u) ? edge_crossing(corner[a], corner[b]) : edge_crossing(corner[b], corner[a]);
        }
        add_polygon(loop, n, label);
      }
      return;
    }
    ++stats_.refined_cells;
    cone_cube(Q, corner, mask, edge_sub, face_sub, !(cube_nontrivial || any_sub), label);
  }

  static PK face_centre(const PK& Q, int f)
  {
    PK X = Q;
    const int axis = f / 2;
    X[axis] = (f % 2) ? X[axis] + 1 : X[axis] - 1;
    return X;
  }

  // Items of a cone base: a cube corner, a square centre or an edge midpoint.
  struct Base_item
  {
    PK X;
    bool in;
    int corner; // cube corner index, or -1 for a centre
  };

  void cone_cube(const PK& Q, const PK* corner, unsigned mask, const bool* edge_sub, const bool* face_sub,
                 bool trivial, std::uint8_t label)
  {
    // Spokes from inside corners to the cube centre, created on demand.
    std::uint32_t spoke[8];
    bool has_spoke[8] = {};
    double mean = 0;
    bool all_real = true;
    if(trivial) {
      for(int c = 0; c < 8; ++c) {
        all_real = all_real && is_real(corner[c]);
        if(all_real)
          mean += value(corner[c]) / 8;
      }
    }
    const P3 centre = position(Q);
    auto get_spoke = [&](int c) {
      if(!has_spoke[c]) {
        double t = opt_.refined_crossing;
        if(trivial && all_real && mean > 0) {
          const double fa = value(corner[c]);
          if(fa < 0)
            t = clamp_t(fa / (fa - mean));
        }
        spoke[c] = new_vertex(position(corner[c]), centre, t);
        has_spoke[c] = true;
      }
      return spoke[c];
    };
    // The crossing on the base edge between items p and q (one in, one out).
    auto base_crossing = [&](const Base_item& p, const Base_item& q) {
      const Base_item& in = p.in ? p : q;
      const Base_item& out = p.in ? q : p;
      if(out.corner >= 0)
        return edge_crossing(in.X, out.X);
      return centre_crossing(in.X, out.X);
    };
    std::vector<std::uint32_t> loop;
    auto cone_over = [&](const Base_item* base, int m) {
      int count = 0;
      for(int q = 0; q < m; ++q)
        count += base[q].in;
      if(count == 0)
        return;
      if(count == m) {
        loop.clear();
        for(int q = 0; q < m; ++q)
          loop.push_back(get_spoke(base[q].corner));
        add_polygon(loop.data(), loop.size(), label);
        return;
      }
      for(int s = 0; s < m; ++s) {
        if(!base[s].in || base[(s + m - 1) % m].in)
          continue;
        loop.clear();
        loop.push_back(base_crossing(base[(s + m - 1) % m], base[s]));
        int e = s;
        loop.push_back(get_spoke(base[e].corner));
        while(base[(e + 1) % m].in) {
          e = (e + 1) % m;
          loop.push_back(get_spoke(base[e].corner));
        }
        loop.push_back(base_crossing(base[e], base[(e + 1) % m]));
        add_polygon(loop.data(), loop.size(), label);
      }
    };
    for(int f = 0; f < 6; ++f) {
      // The face's corners counter-clockwise seen from the cube centre.
      int cyc[4];
      for(int q = 0; q < 4; ++q)
        cyc[q] = Topo::face_corner[f][(4 - q) % 4];
      auto item = [&](int c) { return Base_item{corner[c], bool(mask >> c & 1u), c}; };
      if(!face_sub[f]) {
        const Base_item base[4] = {item(cyc[0]), item(cyc[1]), item(cyc[2]), item(cyc[3])};
        cone_over(base, 4);
        continue;
      }
      const Base_item fc{face_centre(Q, f), false, -1};
      for(int q = 0; q < 4; ++q) {
        const int a = cyc[q], b = cyc[(q + 1) % 4];
        const int e = Topo::edge_between(a, b);
        if(edge_sub[e]) {
          const PK& A = corner[a];
          const PK& B = corner[b];
          const Base_item mid{{(A[0] + B[0]) / 2, (A[1] + B[1]) / 2, (A[2] + B[2]) / 2}, false, -1};
          const Base_item t1[3] = {fc, item(a), mid}, t2[3] = {fc, mid, item(b)};
          cone_over(t1, 3);
          cone_over(t2, 3);
        } else {
          const Base_item t[3] = {fc, item(a), item(b)};
          cone_over(t, 3);
        }
      }
    }
  }

  const Cubical_complex<3>& K_;
  const Shape& F_;
  const std::vector<double>& values_;
  const Contouring_options& opt_;
  std::uint64_t n_[3], M_[3];
  std::vector<std::uint8_t> inside_;
  internal::Flat_hash_map<std::uint8_t> cube_label_; // flat tables: millions of entries, no node each
  internal::Flat_hash_map<std::uint32_t> shared_;
  std::vector<P3> points_;
  std::vector<Triangle> triangles_;
  Track_recorder tracks_;
  std::vector<std::uint8_t> near_; // per cube, with tracks: within track_margin of a change
  std::uint64_t cube_key_ = 0;     // of the cube being contoured: the cell of its triangles
  Contouring_statistics stats_;
};

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Contours the shape complex {cells with negative time in `F`} of a 3D
/// cubical complex into `out` (cleared first): a closed, edge- and
/// vertex-manifold triangle mesh, oriented with normals pointing out of the
/// shape, without self-intersections, whose enclosed solid has exactly the
/// Betti numbers of the shape complex (the method and its proof are in the
/// comment at the top of this header). Adds the face property `f:label`
/// (`std::uint8_t`, see `Change_label` and `Contouring_options::cut_cells`).
///
/// \param K the grid; it should be padded with one layer of outside vertices
///        (a shape touching the border is closed half a spacing outside it).
/// \param F a filtration of `K`, e.g. after simplification; any subcomplex
///        closed under faces is a valid shape.
/// \param vertex_values f at each vertex (negative inside), used for the
///        linear interpolation of crossings; empty to use the filtration's
///        vertex times. Where a vertex's side differs from the sign of its
///        value (it was cut or filled), crossings are put halfway.
/// \param out the output mesh, cleared first.
/// \param options crossing placement and the cut/fill label source.
/// \param tracks when not null, receives where the vertices near cuts and fills may move (for
///        `smooth_changed_regions()`), in the index frame of `K` like the mesh.
/// \returns counts of what was done (refined cubes, output size, ...).
/// \throws Invalid_input on sizes that do not match `K` or bad options.
template <class Index, class Point>
Contouring_statistics contour_cubical_shape(const Cubical_complex<3>& K, const Filtration<Index>& F,
                                            const std::vector<double>& vertex_values, CGAL::Surface_mesh<Point>& out,
                                            const Contouring_options& options = Contouring_options(),
                                            Contour_tracks* tracks = nullptr)
{
  internal::Cubical_contourer<Filtration<Index>, Point> contourer(K, F, vertex_values, options, tracks);
  return contourer.run(out);
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The same on the shape's cells alone (the filtration can be freed first):
/// `vertex_values` must be given.
/// \throws Invalid_input as above, and when `vertex_values` is empty.
template <class Point>
Contouring_statistics contour_cubical_shape(const Cubical_complex<3>& K, const Shape_cells& shape,
                                            const std::vector<double>& vertex_values, CGAL::Surface_mesh<Point>& out,
                                            const Contouring_options& options = Contouring_options(),
                                            Contour_tracks* tracks = nullptr)
{
  internal::Cubical_contourer<Shape_cells, Point> contourer(K, shape, vertex_values, options, tracks);
  return contourer.run(out);
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_CONTOUR_CUBICAL_SHAPE_H
