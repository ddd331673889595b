// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Repairs of a triangle soup before it is turned into a solid: welding of
// duplicate vertices, removal of unused vertices, of degenerate and of
// duplicate faces, consistent orientation across manifold edges, and outward
// orientation of closed components (inward for the shells nested in an odd
// number of others, so that voids stay voids under the winding number).
//
// Everything is done with sorting and flat arrays (no maps): welding sorts
// points (exact) or grid keys (tolerance, with a union-find over the 27
// neighbouring cells), faces and edges are grouped by sorting their keys, and
// orientation is a breadth-first search over the faces across manifold edges.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_REPAIR_TRIANGLE_SOUP_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_REPAIR_TRIANGLE_SOUP_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/winding_number.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `repair_triangle_soup()`.
struct Soup_repair_options
{
  /// Vertices closer than this fraction of the bounding-box diagonal are welded; 0 welds
  /// only vertices at identical positions.
  double weld_tolerance = 0;
  /// Orient the faces consistently across manifold edges.
  bool orient = true;
  /// Then orient each closed component outward (positive signed volume), or inward when it
  /// is nested inside an odd number of other closed components (a void's shell); open
  /// components get a positive signed volume about the centre of their box.
  bool outward = true;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `repair_triangle_soup()` did.
struct Soup_repair_report
{
  std::size_t vertices_welded = 0;          ///< vertices merged into another one
  std::size_t unused_vertices_removed = 0;  ///< vertices no face uses
  std::size_t repeated_index_faces_removed = 0; ///< faces with a repeated vertex index
  std::size_t zero_area_faces_removed = 0;  ///< faces of three collinear points (exact test)
  std::size_t duplicate_faces_removed = 0;  ///< faces of the same vertex set as an earlier face
  std::size_t components = 0;               ///< components connected across manifold edges
  std::size_t closed_components = 0;        ///< of those, the ones every edge of which is manifold
  std::size_t non_orientable_components = 0; ///< components that cannot be oriented consistently
  std::size_t faces_flipped_for_consistency = 0; ///< faces reversed by the consistent orientation
  std::size_t components_reversed = 0;      ///< components reversed to face outward (or inward)
  std::size_t inner_shells = 0;             ///< closed components nested in an odd number of others
  std::size_t non_manifold_edges = 0;       ///< edges of more than two faces (left as they are)
  std::size_t boundary_edges = 0;           ///< edges of one face (left as they are)

  /// One line listing every count.
  std::string to_string() const
  {
    auto f = [](const char* n, std::size_t v) { return std::string(n) + " " + std::to_string(v); };
    return f("welded", vertices_welded) + ", " + f("unused vertices", unused_vertices_removed) + ", " +
           f("repeated-index faces", repeated_index_faces_removed) + ", " +
           f("zero-area faces", zero_area_faces_removed) + ", " + f("duplicate faces", duplicate_faces_removed) +
           ", " + f("components", components) + " (" + f("closed", closed_components) + ", " +
           f("non-orientable", non_orientable_components) + ", " + f("inner shells", inner_shells) + "), " +
           f("faces flipped", faces_flipped_for_consistency) + ", " + f("components reversed", components_reversed) +
           ", " + f("boundary edges", boundary_edges) + ", " + f("non-manifold edges", non_manifold_edges);
  }
};

namespace internal {

inline std::uint32_t uf_find(std::vector<std::uint32_t>& parent, std::uint32_t x)
{
  while(parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

// Representative of every point: the first (in index order) of its group.
inline std::vector<std::uint32_t> weld_map(const std::vector<Triangle_soup::Point>& pts, double tolerance)
{
  const std::size_t n = pts.size();
  std::vector<std::uint32_t> rep(n);
  std::iota(rep.begin(), rep.end(), std::uint32_t(0));
  if(n == 0)
    return rep;
  if(tolerance <= 0) {
    std::vector<std::uint32_t> order(rep);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
      const auto &p = pts[a], &q = pts[b];
      return std::make_tuple(p.x(), p.y(), p.z(), a) < std::make_tuple(q.x(), q.y(), q.z(), b);
    });
    for(std::size_t k = 1; k < n; ++k)
      if(pts[order[k]] == pts[order[k - 1]])
        rep[order[k]] = rep[order[k - 1]];
    return rep;
  }
  // Grid of cell `tolerance`; points within `tolerance` are in the same or
  // neighbouring cells. Union-find over close pairs.
  double lo[3] = {pts[0].x(), pts[0].y(), pts[0].z()};
  for(const auto& p : pts)
    for(int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], p[a]);
  using Key = std::array<std::int64_t, 3>;
  std::vector<std::pair<Key, std::uint32_t>> cells(n);
  for(std::size_t i = 0; i < n; ++i) {
    Key k;
    for(int a = 0; a < 3; ++a)
      k[std::size_t(a)] = std::int64_t(std::floor((pts[i][a] - lo[a]) / tolerance));
    cells[i] = {k, std::uint32_t(i)};
  }
  std::sort(cells.begin(), cells.end());
  std::vector<std::uint32_t> parent(rep);
  const double t2 = tolerance * tolerance;
  for(std::size_t i = 0; i < n; ++i) {
    const Key& k = cells[i].first;
    for(std::int64_t dx = -1; dx <= 1; ++dx)
      for(std::int64_t dy = -1; dy <= 1; ++dy)
        for(std::int64_t dz = -1; dz <= 1; ++dz) {
          const Key m{{k[0] + dx, k[1] + dy, k[2] + dz}};
          if(m < k)
            continue; // each pair of cells once (and within the cell below)
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(m, std::uint32_t(0)));
          for(; it != cells.end() && it->first == m; ++it) {
            if(m == k && it->second <= cells[i].second)
              continue;
            const auto &p = pts[cells[i].second], &q = pts[it->second];
            if(CGAL::squared_distance(p, q) <= t2) {
              const std::uint32_t a = uf_find(parent, cells[i].second), b = uf_find(parent, it->second);
              if(a != b)
                parent[std::max(a, b)] = std::min(a, b);
            }
          }
        }
  }
  // The smallest index of each set is its root (roots are always the minimum).
  for(std::size_t i = 0; i < n; ++i)
    rep[i] = uf_find(parent, std::uint32_t(i));
  return rep;
}

inline double signed_volume6(const Triangle_soup& s, const std::vector<std::uint32_t>& faces)
{
  if(faces.empty())
    return 0;
  const auto& o = s.points[s.triangles[faces[0]][0]];
  double v = 0;
  for(std::uint32_t f : faces) {
    const auto a = s.points[s.triangles[f][0]] - o, b = s.points[s.triangles[f][1]] - o,
               c = s.points[s.triangles[f][2]] - o;
    v += a.x() * (b.y() * c.z() - b.z() * c.y()) - a.y() * (b.x() * c.z() - b.z() * c.x()) +
         a.z() * (b.x() * c.y() - b.y() * c.x());
  }
  return v;
}

// Welds the vertices (exactly, or within the tolerance times the box
// diagonal) and renumbers the faces' vertices to the survivors.
inline void weld_vertices(Triangle_soup& soup, double weld_tolerance, Soup_repair_report& r)
{
  using Point = Triangle_soup::Point;
  double tol = 0;
  if(weld_tolerance > 0 && !soup.points.empty()) {
    double lo[3], hi[3];
    for(int a = 0; a < 3; ++a)
      lo[a] = hi[a] = soup.points[0][a];
    for(const Point& p : soup.points)
      for(int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[a]);
        hi[a] = std::max(hi[a], p[a]);
      }
    tol = weld_tolerance * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                     (hi[2] - lo[2]) * (hi[2] - lo[2]));
  }
  const std::vector<std::uint32_t> rep = weld_map(soup.points, tol);
  for(std::size_t i = 0; i < rep.size(); ++i)
    r.vertices_welded += rep[i] != i;
  for(Triangle_soup::Triangle& t : soup.triangles)
    for(std::uint32_t& v : t)
      v = rep[v];
}

// Removes the faces with a repeated index or of three collinear points.
inline void remove_degenerate_faces(Triangle_soup& soup, Soup_repair_report& r)
{
  std::size_t k = 0;
  for(const Triangle_soup::Triangle& t : soup.triangles) {
    if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      ++r.repeated_index_faces_removed;
      continue;
    }
    if(CGAL::collinear(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]])) {
      ++r.zero_area_faces_removed;
      continue;
    }
    soup.triangles[k++] = t;
  }
  soup.triangles.resize(k);
}

// Removes the faces with the vertex set of an earlier face.
inline void remove_duplicate_faces(Triangle_soup& soup, Soup_repair_report& r)
{
  using Triangle = Triangle_soup::Triangle;
  const std::size_t nf = soup.triangles.size();
  std::vector<std::pair<Triangle, std::uint32_t>> keys(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    Triangle t = soup.triangles[f];
    std::sort(t.begin(), t.end());
    keys[f] = {t, std::uint32_t(f)};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<char> drop(nf, 0);
  for(std::size_t k = 1; k < nf; ++k)
    if(keys[k].first == keys[k - 1].first) {
      drop[keys[k].second] = 1;
      ++r.duplicate_faces_removed;
    }
  std::size_t k = 0;
  for(std::size_t f = 0; f < nf; ++f)
    if(!drop[f])
      soup.triangles[k++] = soup.triangles[f];
  soup.triangles.resize(k);
}

// Removes the vertices no face uses, keeping the order of the others.
inline void remove_unused_vertices(Triangle_soup& soup, Soup_repair_report& r)
{
  std::vector<std::uint32_t> id(soup.points.size(), std::uint32_t(-1));
  for(const Triangle_soup::Triangle& t : soup.triangles)
    for(std::uint32_t v : t)
      id[v] = 0;
  std::uint32_t next = 0;
  for(std::size_t v = 0; v < id.size(); ++v)
    if(id[v] == 0) {
      soup.points[next] = soup.points[v];
      id[v] = next++;
    } else
      ++r.unused_vertices_removed;
  soup.points.resize(next);
  for(Triangle_soup::Triangle& t : soup.triangles)
    for(std::uint32_t& v : t)
      v = id[v];
}

// The faces joined across manifold edges (edges of exactly two faces), in
// CSR form: the neighbours of f are adj[start[f] .. start[f + 1]), each
// with whether both faces traverse the edge the same way (then one must be
// flipped relative to the other).
struct Face_adjacency
{
  std::vector<std::uint32_t> start;
  std::vector<std::pair<std::uint32_t, char>> adj;
  std::vector<char> open_face; // the face has an edge that is not manifold
};

// Edges as (min, max, face), sorted; a group of two is a manifold edge.
inline Face_adjacency manifold_adjacency(const Triangle_soup& soup, Soup_repair_report& r)
{
  const std::size_t nf = soup.triangles.size();
  struct Half
  {
    std::uint32_t a, b, f; // a < b
    bool forward;          // the face traverses a -> b
    bool operator<(const Half& o) const { return std::tie(a, b, f) < std::tie(o.a, o.b, o.f); }
  };
  std::vector<Half> halves;
  halves.reserve(3 * nf);
  for(std::size_t f = 0; f < nf; ++f)
    for(int k = 0; k < 3; ++k) {
      const std::uint32_t u = soup.triangles[f][std::size_t(k)], v = soup.triangles[f][std::size_t((k + 1) % 3)];
      halves.push_back({std::min(u, v), std::max(u, v), std::uint32_t(f), u < v});
    }
  std::sort(halves.begin(), halves.end());
  // Each group of equal edges [b, e) once.
  auto for_each_edge = [&](auto&& visit) {
    for(std::size_t b = 0; b < halves.size();) {
      std::size_t e = b;
      while(e < halves.size() && halves[e].a == halves[b].a && halves[e].b == halves[b].b)
        ++e;
      visit(b, e);
      b = e;
    }
  };
  Face_adjacency g;
  std::vector<std::uint32_t> degree(nf + 1, 0);
  g.open_face.assign(nf, 0);
  for_each_edge([&](std::size_t b, std::size_t e) {
    if(e - b == 2) {
      ++degree[halves[b].f];
      ++degree[halves[b + 1].f];
    } else {
      for(std::size_t k = b; k < e; ++k)
        g.open_face[halves[k].f] = 1;
      if(e - b == 1)
        ++r.boundary_edges;
      else
        ++r.non_manifold_edges;
    }
  });
  g.start.assign(nf + 1, 0);
  for(std::size_t f = 0; f < nf; ++f)
    g.start[f + 1] = g.start[f] + degree[f];
  g.adj.resize(g.start[nf]);
  std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
  for_each_edge([&](std::size_t b, std::size_t e) {
    if(e - b == 2) {
      const Half &h = halves[b], &k = halves[b + 1];
      const char same = h.forward == k.forward;
      g.adj[fill[h.f]++] = {k.f, same};
      g.adj[fill[k.f]++] = {h.f, same};
    }
  });
  return g;
}

// The components of the faces across manifold edges, in the order of a
// breadth-first search from the first face of each, and the flips that
// orient each consistently where it can be.
struct Soup_components
{
  std::vector<std::uint32_t> start; // the faces of component c: faces[start[c] .. start[c + 1])
  std::vector<std::uint32_t> faces;
  std::vector<char> closed, orientable; // per component
  std::vector<char> flip;               // per face

  std::size_t size() const { return closed.size(); }
};

inline Soup_components orient_components(const Face_adjacency& g)
{
  const std::size_t nf = g.open_face.size();
  Soup_components cs;
  std::vector<std::uint32_t> component(nf, std::uint32_t(-1));
  cs.flip.assign(nf, 0);
  std::vector<std::uint32_t> queue;
  queue.reserve(nf);
  cs.faces.reserve(nf);
  for(std::size_t seed = 0; seed < nf; ++seed) {
    if(component[seed] != std::uint32_t(-1))
      continue;
    const std::uint32_t c = std::uint32_t(cs.start.size());
    cs.start.push_back(std::uint32_t(cs.faces.size()));
    bool closed = true, orientable = true;
    queue.clear();
    queue.push_back(std::uint32_t(seed));
    component[seed] = c;
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const std::uint32_t f = queue[q];
      cs.faces.push_back(f);
      closed = closed && !g.open_face[f];
      for(std::uint32_t k = g.start[f]; k < g.start[f + 1]; ++k) {
        const std::uint32_t h = g.adj[k].first;
        const char want = char(cs.flip[f] ^ g.adj[k].second);
        if(component[h] == std::uint32_t(-1)) {
          component[h] = c;
          cs.flip[h] = want;
          queue.push_back(h);
        } else if(cs.flip[h] != want)
          orientable = false;
      }
    }
    cs.closed.push_back(closed);
    cs.orientable.push_back(orientable);
  }
  cs.start.push_back(std::uint32_t(cs.faces.size()));
  return cs;
}

// The bounding box of the vertices of component c.
inline void component_box(const Triangle_soup& soup, const Soup_components& cs, std::size_t c, double lo[3],
                          double hi[3])
{
  for(int a = 0; a < 3; ++a) {
    lo[a] = 1e300;
    hi[a] = -1e300;
  }
  for(std::uint32_t k = cs.start[c]; k < cs.start[c + 1]; ++k)
    for(std::uint32_t v : soup.triangles[cs.faces[k]])
      for(int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], soup.points[v][a]);
        hi[a] = std::max(hi[a], soup.points[v][a]);
      }
}

inline void reverse_faces(Triangle_soup& soup, const std::vector<std::uint32_t>::const_iterator begin,
                          const std::vector<std::uint32_t>::const_iterator end)
{
  for(auto f = begin; f != end; ++f)
    std::swap(soup.triangles[*f][1], soup.triangles[*f][2]);
}

// Open orientable components: positive signed volume about the centre of
// their box (outward for a closed surface with holes; arbitrary but
// harmless for a flat sheet).
inline void orient_open_components(Triangle_soup& soup, const Soup_components& cs, Soup_repair_report& r)
{
  for(std::size_t c = 0; c < cs.size(); ++c) {
    if(cs.closed[c] || !cs.orientable[c])
      continue;
    const auto begin = cs.faces.cbegin() + cs.start[c], end = cs.faces.cbegin() + cs.start[c + 1];
    double lo[3], hi[3];
    component_box(soup, cs, c, lo, hi);
    double vol = 0;
    for(auto f = begin; f != end; ++f) {
      const Triangle_soup::Triangle& t = soup.triangles[*f];
      double p[3][3];
      for(int v = 0; v < 3; ++v)
        for(int a = 0; a < 3; ++a)
          p[v][a] = soup.points[t[std::size_t(v)]][a] - (lo[a] + hi[a]) / 2;
      vol += p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) - p[0][1] * (p[1][0] * p[2][2] - p[1][2] * p[2][0]) +
             p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0]);
    }
    if(vol < 0) {
      reverse_faces(soup, begin, end);
      ++r.components_reversed;
    }
  }
}

// A closed orientable component: its box, and a probe point (the centroid of
// its largest face) for its nesting in the others.
struct Soup_shell
{
  std::uint32_t c;
  double lo[3], hi[3];
  Triangle_soup::Point probe;
};

inline std::vector<Soup_shell> closed_shells(const Triangle_soup& soup, const Soup_components& cs)
{
  std::vector<Soup_shell> shells;
  for(std::size_t c = 0; c < cs.size(); ++c) {
    if(!cs.closed[c] || !cs.orientable[c])
      continue;
    Soup_shell s;
    s.c = std::uint32_t(c);
    component_box(soup, cs, c, s.lo, s.hi);
    double best = -1;
    for(std::uint32_t k = cs.start[c]; k < cs.start[c + 1]; ++k) {
      const Triangle_soup::Triangle& t = soup.triangles[cs.faces[k]];
      const double area2 = CGAL::squared_area(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]);
      if(area2 > best) {
        best = area2;
        s.probe = CGAL::centroid(soup.points[t[0]], soup.points[t[1]], soup.points[t[2]]);
      }
    }
    shells.push_back(s);
  }
  return shells;
}

// Closed orientable components: the nesting depth by the winding numbers of
// the others (only those whose box contains the probe), then outward for an
// even depth and inward (a void) for an odd one.
inline void orient_closed_shells(Triangle_soup& soup, const Soup_components& cs, Soup_repair_report& r)
{
  const std::vector<Soup_shell> shells = closed_shells(soup, cs);
  for(const Soup_shell& s : shells) {
    std::size_t depth = 0;
    for(const Soup_shell& o : shells) {
      if(o.c == s.c)
        continue;
      bool in_box = true;
      for(int a = 0; a < 3; ++a)
        in_box = in_box && s.probe[a] >= o.lo[a] && s.probe[a] <= o.hi[a];
      if(!in_box)
        continue;
      double w = 0;
      for(std::uint32_t k = cs.start[o.c]; k < cs.start[o.c + 1]; ++k) {
        const Triangle_soup::Triangle& t = soup.triangles[cs.faces[k]];
        double p[3][3];
        for(int v = 0; v < 3; ++v)
          for(int a = 0; a < 3; ++a)
            p[v][a] = soup.points[t[std::size_t(v)]][a] - s.probe[a];
        w += triangle_solid_angle(p[0], p[1], p[2]);
      }
      depth += std::abs(w) > 2 * 3.14159265358979323846; // |winding number| > 1/2
    }
    const bool inner = depth % 2 == 1;
    r.inner_shells += inner;
    std::vector<std::uint32_t> faces(cs.faces.begin() + cs.start[s.c], cs.faces.begin() + cs.start[s.c + 1]);
    const double v = signed_volume6(soup, faces);
    if((v < 0 && !inner) || (v > 0 && inner)) {
      reverse_faces(soup, faces.cbegin(), faces.cend());
      ++r.components_reversed;
    }
  }
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Repairs `soup` in place: welds duplicate vertices (exactly, or within
/// `options.weld_tolerance` times the bounding-box diagonal), removes faces with a repeated
/// index, faces of zero area (three collinear points, exact predicate), faces with the same
/// vertex set as an earlier face, and unused vertices; then, with `options.orient`, orients
/// each component (faces connected across edges of exactly two faces) consistently by a
/// breadth-first search, and with `options.outward` reverses each closed, orientable
/// component whose signed volume has the wrong sign: positive for a shell nested in an even
/// number of other closed components, negative (a void) for an odd number; an open orientable
/// component is reversed when its signed volume about the centre of its box is negative. Vertex order is
/// kept (the first of each welded group survives); face order is kept.
/// \throws Invalid_input when an index is out of range or the tolerance is negative or not finite.
inline Soup_repair_report repair_triangle_soup(Triangle_soup& soup, const Soup_repair_options& options = {})
{
  Soup_repair_report r;
  if(!(options.weld_tolerance >= 0) || !std::isfinite(options.weld_tolerance))
    throw Invalid_input("repair_triangle_soup: weld_tolerance must be finite and non-negative");
  for(const Triangle_soup::Triangle& t : soup.triangles)
    for(std::uint32_t v : t)
      if(v >= soup.points.size())
        throw Invalid_input("repair_triangle_soup: vertex index " + std::to_string(v) + " out of range (" +
                            std::to_string(soup.points.size()) + " points)");
  internal::weld_vertices(soup, options.weld_tolerance, r);
  internal::remove_degenerate_faces(soup, r);
  internal::remove_duplicate_faces(soup, r);
  internal::remove_unused_vertices(soup, r);
  const internal::Soup_components cs = internal::orient_components(internal::manifold_adjacency(soup, r));
  r.components = cs.size();
  for(std::size_t c = 0; c < cs.size(); ++c) {
    r.closed_components += cs.closed[c] && cs.orientable[c];
    r.non_orientable_components += !cs.orientable[c];
  }
  if(!options.orient)
    return r;
  for(std::size_t f = 0; f < cs.flip.size(); ++f)
    if(cs.flip[f]) {
      std::swap(soup.triangles[f][1], soup.triangles[f][2]);
      ++r.faces_flipped_for_consistency;
    }
  if(!options.outward)
    return r;
  internal::orient_open_components(soup, cs, r);
  internal::orient_closed_shells(soup, cs, r);
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_REPAIR_TRIANGLE_SOUP_H
