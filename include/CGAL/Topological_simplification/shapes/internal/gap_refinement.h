// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The gap refinement of `tetrahedralize_mesh()` (see
// `Tetrahedralization_options::refine_gaps`): simplices whose vertices are
// all inside but that pass outside the solid are star-subdivided from an
// outside point.
//
// Which side a simplex is on comes, where possible, from the regions of the
// constrained tetrahedralization: when the soup's triangles are all faces of
// it and form a closed surface (every edge in an even number of them), two
// tetrahedra sharing a face that is not a soup triangle lie in the same
// component of space minus the surface, and so does every simplex off the
// surface (its relative interior misses the surface, a union of closed
// faces). A region's side is read from the inside verdicts of its vertices
// off the surface, which must all agree; a region without such a vertex asks
// the inside test at a few centroids. This costs one sort of the faces, no
// inside query per sample, and distance queries only at the samples of
// simplices found outside. Where the sides are not known (open or
// self-intersecting soups, the Delaunay path, a region whose verdicts
// disagree), every sample goes to the inside test as before.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_GAP_REFINEMENT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_GAP_REFINEMENT_H

#include <CGAL/Topological_simplification/complexes/internal/simplicial_structure.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/shapes/internal/surface_distance.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/intersections.h>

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
  using Kernel = typename CGAL::Kernel_traits<Point>::Kernel;
  const std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  summary = Region_summary();
  const std::size_t nt = tets.size() / 4;
  if(surface.empty() || nt == 0 || 4 * nt >= std::size_t(none))
    return {};
  {
    std::vector<Vertex_triple> all(surface);
    all.insert(all.end(), dropped.begin(), dropped.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    if(!is_closed_surface(all))
      return {};
  }
  // Face neighbours from the sorted faces (a face shared by two
  // tetrahedra appears twice in a row; radix sort of the vertex triples);
  // faces on the surface do not join.
  std::vector<std::uint32_t> faces(12 * nt); // slot 4 t + q: the face opposite corner q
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
    sort_tuples(faces, 4 * nt, 3, vertices.size(), order, ws);
  }
  auto face = [&](std::uint32_t slot) {
    return Vertex_triple{{faces[3 * std::size_t(slot)], faces[3 * std::size_t(slot) + 1], faces[3 * std::size_t(slot) + 2]}};
  };
  std::vector<std::uint32_t> neighbour(4 * nt, none); // across a face off the surface
  std::vector<std::uint32_t> adjacent(4 * nt, none);  // across any face
  std::size_t s = 0, surface_faces_found = 0;
  for(std::size_t i = 0; i < order.size();) {
    const Vertex_triple f = face(order[i]);
    std::size_t j = i + 1;
    while(j < order.size() && face(order[j]) == f)
      ++j;
    if(j - i > 2)
      return {}; // not a manifold tetrahedralization: do not guess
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
  std::vector<std::uint32_t>().swap(faces);
  std::vector<std::uint32_t>().swap(order);
  if(surface_faces_found != surface.size())
    return {}; // a soup triangle is not a face (split or missing): regions leak
  // Blocked: the tetrahedra meeting a dropped triangle (exact test), found
  // from the tetrahedra around its vertices through face neighbours.
  std::vector<char> blocked(nt, 0);
  if(!dropped.empty()) {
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
    for(const auto& D : dropped) {
      const typename Kernel::Triangle_3 tri(vertices[D[0]], vertices[D[1]], vertices[D[2]]);
      auto meets = [&](std::uint32_t t) {
        const std::uint32_t* T = &tets[4 * std::size_t(t)];
        return CGAL::do_intersect(
          typename Kernel::Tetrahedron_3(vertices[T[0]], vertices[T[1]], vertices[T[2]], vertices[T[3]]), tri);
      };
      for(std::size_t q = 0; q < 3; ++q)
        for(std::uint32_t t : at_vertex[D[q]])
          if(!seen[t]) {
            seen[t] = 1;
            touched.push_back(t);
            stack.push_back(t);
          }
      while(!stack.empty()) {
        const std::uint32_t t = stack.back();
        stack.pop_back();
        if(!meets(t))
          continue;
        blocked[t] = 1;
        for(std::size_t q = 0; q < 4; ++q) {
          const std::uint32_t u = adjacent[4 * std::size_t(t) + q];
          if(u != none && !seen[u]) {
            seen[u] = 1;
            touched.push_back(u);
            stack.push_back(u);
          }
        }
      }
      for(std::uint32_t t : touched)
        seen[t] = 0;
      touched.clear();
    }
  }
  std::vector<std::uint32_t>().swap(adjacent);
  // Union-find over the tetrahedra not blocked, across faces off the surface.
  std::vector<std::uint32_t> parent(nt);
  std::iota(parent.begin(), parent.end(), std::uint32_t(0));
  auto find = [&parent](std::uint32_t x) {
    while(parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  for(std::size_t t = 0; t < nt; ++t) {
    if(blocked[t])
      continue;
    for(std::size_t q = 0; q < 4; ++q) {
      const std::uint32_t u = neighbour[4 * t + q];
      if(u == none || blocked[u])
        continue;
      const std::uint32_t a = find(std::uint32_t(t)), b = find(u);
      if(a != b)
        parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::uint32_t>().swap(neighbour);
  std::vector<std::uint32_t> region(nt, none); // none: blocked
  std::vector<std::uint32_t> region_id(nt, none);
  std::size_t regions = 0;
  for(std::size_t t = 0; t < nt; ++t) {
    if(blocked[t])
      continue;
    const std::uint32_t r = find(std::uint32_t(t));
    if(region_id[r] == none)
      region_id[r] = std::uint32_t(regions++);
    region[t] = region_id[r];
  }
  std::vector<std::uint32_t>().swap(parent);
  std::vector<std::uint32_t>().swap(region_id);
  // Votes of the vertices off the surface, per region (bit 0: inside seen,
  // bit 1: outside seen).
  std::vector<unsigned char> votes(regions, 0);
  for(std::size_t t = 0; t < nt; ++t) {
    if(region[t] == none)
      continue;
    for(std::size_t q = 0; q < 4; ++q) {
      const signed char v = vertex_side[tets[4 * t + q]];
      if(v != side_unknown)
        votes[region[t]] |= (v == side_inside) ? 1u : 2u;
    }
  }
  // Regions without a vote: the inside test at up to 7 centroids, majority.
  constexpr std::size_t asked_per_region = 7;
  std::vector<unsigned char> asked(regions, 0);
  std::vector<Point> centroids;
  std::vector<std::uint32_t> centroid_region;
  for(std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t r = region[t];
    if(r == none || votes[r] != 0 || asked[r] >= asked_per_region)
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
  summary.regions = regions;
  std::vector<signed char> side(nt, side_unknown);
  for(std::size_t t = 0; t < nt; ++t)
    if(region[t] != none) {
      side[t] = region_side[region[t]];
    } else
      ++summary.blocked_tetrahedra;
  return side;
}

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
  using Key = std::array<std::uint32_t, 4>; // sorted vertices, padded with `none`
  const std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  const bool sides = !tet_side.empty();
  // Tetrahedra around every vertex.
  std::vector<std::vector<std::uint32_t>> around(vertices.size());
  for(std::size_t t = 0; t < tets.size(); t += 4)
    for(std::size_t q = 0; q < 4; ++q)
      around[tets[t + q]].push_back(std::uint32_t(t / 4));
  auto radius = [&](std::uint32_t v) { return -(values[v] + delta); }; // distance to the soup, inside vertices
  std::vector<std::pair<std::uint32_t, std::uint32_t>> surface_edges;
  if(sides) {
    for(const auto& t : surface) {
      surface_edges.emplace_back(t[0], t[1]);
      surface_edges.emplace_back(t[0], t[2]);
      surface_edges.emplace_back(t[1], t[2]);
    }
    std::sort(surface_edges.begin(), surface_edges.end());
    surface_edges.erase(std::unique(surface_edges.begin(), surface_edges.end()), surface_edges.end());
  }
  // The soup triangles at each vertex (those of `surface`): a sample that
  // one of them brings within the threshold of the soup is not split, which
  // settles most samples near the surface without a distance query (the
  // query's answer is at most that triangle's distance); otherwise the
  // nearest of them bounds the query.
  const std::size_t nv0 = vertices.size();
  std::vector<std::uint32_t> triangles_at(nv0 + 1, 0), triangle_list(3 * surface.size());
  for(const auto& t : surface)
    for(std::uint32_t v : t)
      ++triangles_at[v + 1];
  std::partial_sum(triangles_at.begin(), triangles_at.end(), triangles_at.begin());
  {
    std::vector<std::uint32_t> next(triangles_at.begin(), triangles_at.end() - 1);
    for(std::size_t i = 0; i < surface.size(); ++i)
      for(std::uint32_t v : surface[i])
        triangle_list[next[v]++] = std::uint32_t(i);
  }
  // The squared distance from p to the nearest soup triangle at a vertex of
  // s (infinity if none), or a smaller one as soon as it is found below t2.
  auto soup_triangles_near = [&](const Key& s, std::size_t n, const double p[3], double t2) {
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t q = 0; q < n; ++q) {
      if(s[q] >= nv0)
        continue;
      for(std::uint32_t i = triangles_at[s[q]]; i < triangles_at[s[q] + 1]; ++i) {
        double x[3][3];
        for(int k = 0; k < 3; ++k)
          for(int a = 0; a < 3; ++a)
            x[k][a] = CGAL::to_double(vertices[surface[triangle_list[i]][std::size_t(k)]][a]);
        nearest = std::min(nearest, point_triangle_squared_distance(p, x[0], x[1], x[2]));
        if(nearest <= t2)
          return nearest;
      }
    }
    return nearest;
  };
  auto on_surface = [&](const Key& s, int d) {
    if(d == 1)
      return std::binary_search(surface_edges.begin(), surface_edges.end(), std::make_pair(s[0], s[1]));
    if(d == 2)
      return std::binary_search(surface.begin(), surface.end(), Vertex_triple{{s[0], s[1], s[2]}});
    return false;
  };
  Sort_workspace sort_workspace;
  for(int d = 1; d <= 3; ++d) {
    const std::size_t n = std::size_t(d) + 1;
    std::vector<Key> done; // sorted: simplices found inside, ambiguous or split
    for(int round = 0; round < max_rounds; ++round) {
      // The all-negative simplices of dimension d not examined yet, each
      // with a tetrahedron containing it. A tetrahedron known to be inside
      // has none to offer: its simplices are inside or on the surface.
      // Candidates in tetrahedron order, then a stable radix sort: of equal
      // simplices the first, which has the smallest tetrahedron, is kept.
      std::vector<std::uint32_t> flat, flat_tet; // n vertex ids per candidate; its tetrahedron
      for(std::size_t t = 0; t < tets.size(); t += 4) {
        if(sides && tet_side[t / 4] == side_inside)
          continue;
        std::uint32_t neg[4];
        std::size_t k = 0;
        for(std::size_t q = 0; q < 4; ++q)
          if(values[tets[t + q]] < 0)
            neg[k++] = tets[t + q];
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
      std::vector<std::pair<Key, std::uint32_t>> cells;
      {
        std::vector<std::uint32_t> perm;
        sort_tuples(flat, flat_tet.size(), n, vertices.size(), perm, sort_workspace);
        for(std::size_t j = 0; j < perm.size(); ++j) {
          if(!sort_workspace.first[j])
            continue;
          Key key{{none, none, none, none}};
          std::copy(flat.begin() + std::ptrdiff_t(std::size_t(perm[j]) * n),
                    flat.begin() + std::ptrdiff_t(std::size_t(perm[j] + 1) * n), key.begin());
          cells.emplace_back(key, flat_tet[perm[j]]);
        }
      }
      if(!done.empty())
        cells.erase(std::remove_if(cells.begin(), cells.end(),
                                   [&](const auto& c) { return std::binary_search(done.begin(), done.end(), c.first); }),
                    cells.end());
      stats.gap_candidates[std::size_t(d - 1)] += cells.size();
      if(cells.empty())
        break;
      // Samples (barycentric weights all positive): edges 1/2, 1/4, 3/4;
      // triangles and tetrahedra the centroid (more samples there tripled
      // the cost and split almost nothing more on the benchmark meshes).
      // A simplex on a known side: inside, nothing to do; outside, its
      // samples farther than epsilon are outside. Otherwise the samples
      // inside a ball around a vertex of radius its distance to the soup are
      // inside, those on the surface are ambiguous, without asking, and the
      // rest go to the inside test.
      // The cells in two halves on two threads when there are many (the
      // distance queries dominate); each half lists its samples in cell
      // order and the second is appended to the first, so the order is
      // that of one thread.
      struct Sample_list
      {
        std::vector<Point> points;
        std::vector<double> distance;
        std::vector<std::uint32_t> owner;
        std::vector<char> known_outside;
        std::size_t by_segments = 0; // samples whose side a segment gave
      };
      Sample_list halves[2];
      for_two_halves(use_second_thread(cells.size(), 0, 4096), cells.size(), [&](std::size_t c0, std::size_t c1) {
        Sample_list& list = halves[c0 == 0 ? 0 : 1];
        for(std::size_t c = c0; c < c1; ++c) {
          const Key& s = cells[c].first;
          const signed char side = sides ? tet_side[cells[c].second] : side_unknown;
          if(side == side_inside || (side == side_outside && on_surface(s, d)))
            continue;
          double x[4][3];
          for(std::size_t q = 0; q < n; ++q)
            for(int a = 0; a < 3; ++a)
              x[q][a] = CGAL::to_double(vertices[s[q]][a]);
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
            // A sample on the surface (within epsilon) is never split at:
            // the distance query, cheaper than the inside test, settles it.
            // On a known side the only condition is a positive value for the
            // new vertex (epsilon_known, delta): a slot narrower than 2 delta
            // is closed by the offset anyway.
            const double threshold = side == side_outside ? epsilon_known : epsilon;
            const double bound = soup_triangles_near(s, n, p, threshold * threshold);
            if(bound <= threshold * threshold)
              continue;
            const Point sp(p[0], p[1], p[2]);
            const double dist = distance(sp, bound);
            if(dist > threshold) {
              // A segment query costs a fraction of an inside test near the
              // surface. The vertices of the tetrahedron containing the
              // simplex: an inside one off the surface (negative value,
              // positive radius) or an outside one (positive value) joined
              // to the sample by a segment missing the soup gives its side.
              signed char joined = side_unknown;
              if(side == side_unknown && segments_decide) {
                const std::uint32_t* tv = &tets[4 * std::size_t(cells[c].second)];
                for(std::size_t q = 0; q < 4 && joined == side_unknown; ++q) {
                  const std::uint32_t v = tv[q];
                  const signed char vs = values[v] > 0 ? side_outside : radius(v) > 0 ? side_inside : side_unknown;
                  if(vs != side_unknown && misses_soup(vertices[v], sp))
                    joined = vs;
                }
              }
              if(joined == side_inside) {
                ++list.by_segments;
                continue;
              }
              if(joined == side_outside)
                ++list.by_segments;
              list.points.push_back(sp);
              list.distance.push_back(dist);
              list.owner.push_back(std::uint32_t(c));
              list.known_outside.push_back(side == side_outside || joined == side_outside ? 1 : 0);
            }
          }
        }
      });
      auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
      append(halves[0].points, halves[1].points);
      append(halves[0].distance, halves[1].distance);
      append(halves[0].owner, halves[1].owner);
      append(halves[0].known_outside, halves[1].known_outside);
      stats.gap_inside_by_segments += halves[0].by_segments + halves[1].by_segments;
      const std::vector<Point>& samples = halves[0].points;
      const std::vector<double>& sample_distance = halves[0].distance;
      const std::vector<std::uint32_t>& owner = halves[0].owner;
      const std::vector<char>& known_outside = halves[0].known_outside; // per sample
      std::vector<Point> asked;
      std::vector<std::uint32_t> asked_sample;
      for(std::size_t i = 0; i < samples.size(); ++i)
        if(!known_outside[i]) {
          asked.push_back(samples[i]);
          asked_sample.push_back(std::uint32_t(i));
        }
      stats.gap_inside_queries += asked.size();
      std::vector<char> in(samples.size(), 0);
      if(!asked.empty()) {
        const std::vector<char> answers = ask_inside(inside, asked, who);
        for(std::size_t i = 0; i < asked.size(); ++i)
          in[asked_sample[i]] = answers[i];
      }
      // Per cell, its outside samples far enough from the soup, farthest first.
      std::vector<std::vector<std::pair<double, std::uint32_t>>> outside(cells.size());
      for(std::size_t i = 0; i < samples.size(); ++i)
        if(!in[i])
          outside[owner[i]].emplace_back(-sample_distance[i], std::uint32_t(i));
      std::size_t splits = 0, skipped = 0;
      std::vector<Key> retry;
      std::vector<std::uint32_t> star;
      for(std::size_t c = 0; c < cells.size(); ++c) {
        if(outside[c].empty())
          continue;
        std::sort(outside[c].begin(), outside[c].end());
        const Key& s = cells[c].first;
        star.clear();
        for(std::uint32_t t : around[s[0]]) {
          std::size_t found = 0;
          for(std::size_t q = 0; q < n; ++q)
            for(std::size_t r = 0; r < 4; ++r)
              found += tets[4 * std::size_t(t) + r] == s[q];
          if(found == n)
            star.push_back(t);
        }
        // The first sample for which every new tetrahedron keeps the
        // orientation of the one it comes from (exact predicate).
        const Point* chosen = nullptr;
        double chosen_distance = 0;
        for(const auto& o : outside[c]) {
          const Point& p = samples[o.second];
          bool ok = !star.empty();
          for(std::size_t i = 0; i < star.size() && ok; ++i) {
            const std::uint32_t* T = &tets[4 * std::size_t(star[i])];
            const CGAL::Orientation before =
              CGAL::orientation(vertices[T[0]], vertices[T[1]], vertices[T[2]], vertices[T[3]]);
            for(std::size_t r = 0; r < 4 && ok; ++r) {
              if(std::find(s.begin(), s.begin() + std::ptrdiff_t(n), T[r]) == s.begin() + std::ptrdiff_t(n))
                continue;
              const Point* P[4] = {&vertices[T[0]], &vertices[T[1]], &vertices[T[2]], &vertices[T[3]]};
              P[r] = &p;
              ok = before != CGAL::COPLANAR && CGAL::orientation(*P[0], *P[1], *P[2], *P[3]) == before;
            }
          }
          if(ok) {
            chosen = &p;
            chosen_distance = -o.first;
            break;
          }
        }
        if(!chosen) {
          ++skipped;
          retry.push_back(s);
          continue;
        }
        const std::uint32_t m = std::uint32_t(vertices.size());
        if(vertices.size() >= std::size_t(none) - 1)
          throw Invalid_input(who + "too many vertices after the gap refinement");
        vertices.push_back(*chosen);
        values.push_back(chosen_distance - delta);
        around.emplace_back();
        for(std::uint32_t t : star) {
          std::array<std::uint32_t, 4> T;
          std::copy(tets.begin() + 4 * std::ptrdiff_t(t), tets.begin() + 4 * std::ptrdiff_t(t) + 4, T.begin());
          for(std::uint32_t w : T) {
            auto& A = around[w];
            A.erase(std::find(A.begin(), A.end(), t));
          }
          bool first = true;
          for(std::size_t r = 0; r < 4; ++r) {
            if(std::find(s.begin(), s.begin() + std::ptrdiff_t(n), T[r]) == s.begin() + std::ptrdiff_t(n))
              continue;
            std::array<std::uint32_t, 4> U = T;
            U[r] = m;
            const std::uint32_t u = first ? t : std::uint32_t(tets.size() / 4);
            if(first)
              std::copy(U.begin(), U.end(), tets.begin() + 4 * std::ptrdiff_t(t));
            else {
              tets.insert(tets.end(), U.begin(), U.end());
              if(sides)
                tet_side.push_back(tet_side[t]); // a part of t: the same region
            }
            first = false;
            for(std::uint32_t w : U)
              around[w].push_back(u);
          }
        }
        ++splits;
      }
      stats.gap_splits[std::size_t(d - 1)].push_back(splits);
      stats.gap_skipped[std::size_t(d - 1)] = skipped;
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

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_GAP_REFINEMENT_H
