// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which side of the soup the tetrahedra of `tetrahedralize_mesh()` are on,
// from the regions of the constrained tetrahedralization, for the gap
// refinement (internal/gap_refinement.h): when the soup's triangles are all
// faces of it and form a closed surface (every edge in an even number of
// them), two tetrahedra sharing a face that is not a soup triangle lie in
// the same component of space minus the surface, and so does every simplex
// off the surface (its relative interior misses the surface, a union of
// closed faces). A region's side is read from the inside verdicts of its
// vertices off the surface, which must all agree; a region without such a
// vertex asks the inside test at a few centroids. This costs one sort of
// the faces and no inside query per sample. Where the sides are not known
// (open or self-intersecting soups, the Delaunay path, a region whose
// verdicts disagree), every sample goes to the inside test.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TETRAHEDRON_SIDES_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TETRAHEDRON_SIDES_H

#include <CGAL/Topological_simplification/complexes/internal/simplicial_structure.h>
#include <CGAL/Topological_simplification/exceptions.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The caller's inside test on `points`, checked to give one answer per point.
template <class InsideTest, class Point>
std::vector<char> ask_inside(InsideTest& inside, const std::vector<Point>& points, const std::string& who)
{
  std::vector<char> answers = inside(points);
  if(answers.size() != points.size())
    throw Invalid_input(who + "the inside test returned " + std::to_string(answers.size()) + " answers for " +
                        std::to_string(points.size()) + " points");
  return answers;
}

// Side of a tetrahedron or region: inside, outside, or not known.
constexpr signed char side_unknown = -1, side_outside = 0, side_inside = 1;

using Vertex_triple = std::array<std::uint32_t, 3>;

inline Vertex_triple sorted_triple(std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
  if(a > b)
    std::swap(a, b);
  if(b > c)
    std::swap(b, c);
  if(a > b)
    std::swap(a, b);
  return Vertex_triple{{a, b, c}};
}

// Whether every edge of the triangles has a vanishing sum: each triangle
// adds +1 to its edges when `oriented` is false (the sum must be even, a
// mod-2 cycle), and +1 or -1 by the direction it runs along the edge when
// true (the sum must be 0, an integer cycle).
inline bool edge_sums_vanish(const std::vector<Vertex_triple>& triangles, bool oriented)
{
  // An edge as (smaller, larger vertex) and what the triangle adds to it.
  std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, int>> edges;
  edges.reserve(3 * triangles.size());
  for(const auto& t : triangles)
    for(std::size_t i = 0; i < 3; ++i) {
      const std::uint32_t a = t[i], b = t[(i + 1) % 3];
      edges.push_back({{std::min(a, b), std::max(a, b)}, !oriented || a < b ? 1 : -1});
    }
  std::sort(edges.begin(), edges.end());
  for(std::size_t i = 0; i < edges.size();) {
    int sum = 0;
    std::size_t j = i;
    for(; j < edges.size() && edges[j].first == edges[i].first; ++j)
      sum += edges[j].second;
    if(oriented ? sum != 0 : sum % 2 != 0)
      return false;
    i = j;
  }
  return true;
}

// Whether the triangles (sorted vertex triples, duplicates removed) form a
// mod-2 cycle: every edge in an even number of them.
inline bool is_closed_surface(const std::vector<Vertex_triple>& triangles)
{
  return edge_sums_vanish(triangles, false);
}

// Whether the oriented triangles form an integer cycle: every edge used as
// often in one direction as in the other. Off such a surface the winding
// number is an integer, constant on each component of its complement, and so
// is ray parity (every edge is then in an even number of triangles).
inline bool is_oriented_closed_surface(const std::vector<Vertex_triple>& triangles)
{
  return edge_sums_vanish(triangles, true);
}

// What `tetrahedron_sides()` found.
struct Region_summary
{
  std::size_t regions = 0;          // components of space minus the surface, in tetrahedra
  std::size_t unknown_regions = 0;  // whose side stays unknown
  std::size_t inside_queries = 0;   // centroids given to the inside test
  std::size_t blocked_tetrahedra = 0; // meeting a dropped triangle: side unknown
};

constexpr std::uint32_t no_tetrahedron = std::numeric_limits<std::uint32_t>::max();

// Whether the sides can be known at all: the surface and the dropped
// triangles together form a closed surface.
inline bool sides_can_be_known(const std::vector<Vertex_triple>& surface, const std::vector<Vertex_triple>& dropped,
                               std::size_t nt)
{
  if(surface.empty() || nt == 0 || 4 * nt >= std::size_t(no_tetrahedron))
    return false;
  std::vector<Vertex_triple> all(surface);
  all.insert(all.end(), dropped.begin(), dropped.end());
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return is_closed_surface(all);
}

// The face neighbours of the tetrahedra, per slot 4 t + q (the face opposite
// corner q of t): `neighbour` across faces off the surface, `adjacent`
// across any face (no_tetrahedron: none). From the sorted faces (a face
// shared by two tetrahedra appears twice in a row; radix sort of the vertex
// triples). False when the tetrahedralization is not manifold or a surface
// triangle is not a face (split or missing: regions would leak).
inline bool face_neighbours(std::size_t nv, const std::vector<std::uint32_t>& tets,
                            const std::vector<Vertex_triple>& surface, std::vector<std::uint32_t>& neighbour,
                            std::vector<std::uint32_t>& adjacent)
{
  const std::size_t nt = tets.size() / 4;
  std::vector<std::uint32_t> faces(12 * nt);
  for(std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t* T = &tets[4 * t];
    for(std::size_t q = 0; q < 4; ++q) {
      const Vertex_triple f = sorted_triple(T[q == 0 ? 1 : 0], T[q <= 1 ? 2 : 1], T[q <= 2 ? 3 : 2]);
      std::copy(f.begin(), f.end(), faces.begin() + std::ptrdiff_t(3 * (4 * t + q)));
    }
  }
  std::vector<std::uint32_t> order;
  {
    Sort_workspace ws;
    sort_tuples(faces, 4 * nt, 3, nv, order, ws);
  }
  auto face = [&](std::uint32_t slot) {
    const std::size_t i = 3 * std::size_t(slot);
    return Vertex_triple{{faces[i], faces[i + 1], faces[i + 2]}};
  };
  neighbour.assign(4 * nt, no_tetrahedron);
  adjacent.assign(4 * nt, no_tetrahedron);
  std::size_t s = 0, surface_faces_found = 0;
  for(std::size_t i = 0; i < order.size();) {
    const Vertex_triple f = face(order[i]);
    std::size_t j = i + 1;
    while(j < order.size() && face(order[j]) == f)
      ++j;
    if(j - i > 2)
      return false; // not a manifold tetrahedralization: do not guess
    while(s < surface.size() && surface[s] < f)
      ++s;
    const bool on_surface = s < surface.size() && surface[s] == f;
    surface_faces_found += on_surface ? 1 : 0;
    if(j - i == 2) {
      const std::uint32_t a = order[i], b = order[i + 1];
      adjacent[a] = b / 4;
      adjacent[b] = a / 4;
      if(!on_surface) {
        neighbour[a] = b / 4;
        neighbour[b] = a / 4;
      }
    }
    i = j;
  }
  return surface_faces_found == surface.size();
}

// The tetrahedra meeting a dropped triangle (exact test), found from the
// tetrahedra around its vertices through face neighbours.
template <class Point>
std::vector<char> blocked_tetrahedra(const std::vector<Point>& vertices, const std::vector<std::uint32_t>& tets,
                                     const std::vector<Vertex_triple>& dropped,
                                     const std::vector<std::uint32_t>& adjacent)
{
  using Kernel = typename CGAL::Kernel_traits<Point>::Kernel;
  const std::size_t nt = tets.size() / 4;
  std::vector<char> blocked(nt, 0);
  if(dropped.empty())
    return blocked;
  std::vector<std::vector<std::uint32_t>> at_vertex(vertices.size());
  std::vector<char> corner(vertices.size(), 0);
  for(const auto& D : dropped)
    corner[D[0]] = corner[D[1]] = corner[D[2]] = 1;
  for(std::size_t t = 0; t < nt; ++t)
    for(std::size_t q = 0; q < 4; ++q)
      if(corner[tets[4 * t + q]])
        at_vertex[tets[4 * t + q]].push_back(std::uint32_t(t));
  std::vector<std::uint32_t> stack, touched;
  std::vector<char> seen(nt, 0);
  auto visit = [&](std::uint32_t t) {
    if(!seen[t]) {
      seen[t] = 1;
      touched.push_back(t);
      stack.push_back(t);
    }
  };
  for(const auto& D : dropped) {
    const typename Kernel::Triangle_3 tri(vertices[D[0]], vertices[D[1]], vertices[D[2]]);
    auto meets = [&](std::uint32_t t) {
      const std::uint32_t* T = &tets[4 * std::size_t(t)];
      return CGAL::do_intersect(
        typename Kernel::Tetrahedron_3(vertices[T[0]], vertices[T[1]], vertices[T[2]], vertices[T[3]]), tri);
    };
    for(std::size_t q = 0; q < 3; ++q)
      for(std::uint32_t t : at_vertex[D[q]])
        visit(t);
    while(!stack.empty()) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      if(!meets(t))
        continue;
      blocked[t] = 1;
      for(std::size_t q = 0; q < 4; ++q) {
        const std::uint32_t u = adjacent[4 * std::size_t(t) + q];
        if(u != no_tetrahedron)
          visit(u);
      }
    }
    for(std::uint32_t t : touched)
      seen[t] = 0;
    touched.clear();
  }
  return blocked;
}

// Union-find over the tetrahedra not blocked, across the faces off the
// surface; the smaller root wins.
class Region_union_find
{
public:
  Region_union_find(const std::vector<std::uint32_t>& neighbour, const std::vector<char>& blocked)
    : parent_(blocked.size())
  {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t(0));
    for(std::size_t t = 0; t < blocked.size(); ++t) {
      if(blocked[t])
        continue;
      for(std::size_t q = 0; q < 4; ++q) {
        const std::uint32_t u = neighbour[4 * t + q];
        if(u == no_tetrahedron || blocked[u])
          continue;
        const std::uint32_t a = find(std::uint32_t(t)), b = find(u);
        if(a != b)
          parent_[std::max(a, b)] = std::min(a, b);
      }
    }
  }

  // The region of every tetrahedron not blocked (no_tetrahedron for the
  // blocked ones), numbered in the order of their first tetrahedron.
  std::vector<std::uint32_t> regions(const std::vector<char>& blocked, std::size_t& regions)
  {
    const std::size_t nt = blocked.size();
    std::vector<std::uint32_t> region(nt, no_tetrahedron);
    std::vector<std::uint32_t> region_id(nt, no_tetrahedron);
    regions = 0;
    for(std::size_t t = 0; t < nt; ++t) {
      if(blocked[t])
        continue;
      const std::uint32_t r = find(std::uint32_t(t));
      if(region_id[r] == no_tetrahedron)
        region_id[r] = std::uint32_t(regions++);
      region[t] = region_id[r];
    }
    return region;
  }

private:
  std::uint32_t find(std::uint32_t x)
  {
    while(parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  std::vector<std::uint32_t> parent_;
};

// The side of every region: the votes of its vertices off the surface when
// they agree (bit 0: inside seen, bit 1: outside seen); without a vote, the
// majority of the inside test at up to 7 centroids.
template <class Point, class InsideTest>
std::vector<signed char> sides_of_regions(const std::vector<Point>& vertices, const std::vector<std::uint32_t>& tets,
                                          const std::vector<std::uint32_t>& region, std::size_t regions,
                                          const std::vector<signed char>& vertex_side, InsideTest& inside,
                                          Region_summary& summary, const std::string& who)
{
  const std::size_t nt = region.size();
  std::vector<unsigned char> votes(regions, 0);
  for(std::size_t t = 0; t < nt; ++t) {
    if(region[t] == no_tetrahedron)
      continue;
    for(std::size_t q = 0; q < 4; ++q) {
      const signed char v = vertex_side[tets[4 * t + q]];
      if(v != side_unknown)
        votes[region[t]] |= (v == side_inside) ? 1u : 2u;
    }
  }
  constexpr std::size_t asked_per_region = 7;
  std::vector<unsigned char> asked(regions, 0);
  std::vector<Point> centroids;
  std::vector<std::uint32_t> centroid_region;
  for(std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t r = region[t];
    if(r == no_tetrahedron || votes[r] != 0 || asked[r] >= asked_per_region)
      continue;
    ++asked[r];
    double c[3] = {0, 0, 0};
    for(std::size_t q = 0; q < 4; ++q)
      for(int a = 0; a < 3; ++a)
        c[a] += 0.25 * CGAL::to_double(vertices[tets[4 * t + q]][a]);
    centroids.emplace_back(c[0], c[1], c[2]);
    centroid_region.push_back(r);
  }
  std::vector<signed char> region_side(regions, side_unknown);
  if(!centroids.empty()) {
    const std::vector<char> in = ask_inside(inside, centroids, who);
    summary.inside_queries = centroids.size();
    std::vector<int> balance(regions, 0);
    for(std::size_t i = 0; i < centroids.size(); ++i)
      balance[centroid_region[i]] += in[i] ? 1 : -1;
    for(std::size_t r = 0; r < regions; ++r)
      if(votes[r] == 0 && balance[r] != 0)
        region_side[r] = balance[r] > 0 ? side_inside : side_outside;
  }
  for(std::size_t r = 0; r < regions; ++r) {
    if(votes[r] == 1)
      region_side[r] = side_inside;
    else if(votes[r] == 2)
      region_side[r] = side_outside;
    if(region_side[r] == side_unknown)
      ++summary.unknown_regions;
  }
  return region_side;
}

// The side of every tetrahedron (flat array `tets`, 4 per tetrahedron) from
// the regions bounded by the soup. `surface` are the soup's triangles that
// must be faces (sorted, unique vertex triples), `dropped` those left out of
// the constraints (self-intersecting): the tetrahedra meeting a dropped
// triangle stay unknown and separate regions, so that no region leaks
// through the holes they leave. When a surface triangle is not a face, or
// the soup is not closed, all sides are unknown and the result is empty.
// `vertex_side[v]` is the inside verdict of a vertex clearly off the
// surface, side_unknown for the others.
template <class Point, class InsideTest>
std::vector<signed char> tetrahedron_sides(const std::vector<Point>& vertices, const std::vector<std::uint32_t>& tets,
                                           const std::vector<Vertex_triple>& surface,
                                           const std::vector<Vertex_triple>& dropped,
                                           const std::vector<signed char>& vertex_side, InsideTest& inside,
                                           Region_summary& summary, const std::string& who)
{
  summary = Region_summary();
  const std::size_t nt = tets.size() / 4;
  if(!sides_can_be_known(surface, dropped, nt))
    return {};
  std::vector<std::uint32_t> neighbour, adjacent;
  if(!face_neighbours(vertices.size(), tets, surface, neighbour, adjacent))
    return {};
  const std::vector<char> blocked = blocked_tetrahedra(vertices, tets, dropped, adjacent);
  std::vector<std::uint32_t>().swap(adjacent);
  std::size_t regions = 0;
  std::vector<std::uint32_t> region;
  {
    Region_union_find joined(neighbour, blocked);
    std::vector<std::uint32_t>().swap(neighbour);
    region = joined.regions(blocked, regions);
  }
  const std::vector<signed char> region_side =
    sides_of_regions(vertices, tets, region, regions, vertex_side, inside, summary, who);
  summary.regions = regions;
  std::vector<signed char> side(nt, side_unknown);
  for(std::size_t t = 0; t < nt; ++t)
    if(region[t] != no_tetrahedron) {
      side[t] = region_side[region[t]];
    } else
      ++summary.blocked_tetrahedra;
  return side;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TETRAHEDRON_SIDES_H
