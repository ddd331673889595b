// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Marching Cubes table used for unrefined cubes, generated at first use
// from one topological rule instead of being typed in:
//
//   on every square face, each maximal run of consecutive inside corners
//   (cyclically) is cut off by one segment, from the crossing where the run
//   is left to the crossing where it is entered.
//
// This is the rule of the cubical complex: inside a face the inside region is
// a neighbourhood of the inside corners and of the edges joining them, and the
// face itself is inside only when its four corners are ("inside separated",
// 6-connectivity of the inside vertices). The segments of the six faces chain
// into closed loops on the cube's boundary. A cube that is not entirely inside
// must hold a surface homeomorphic to the inside region of its boundary pushed
// inwards: one disk per loop exactly when the outside of the boundary is
// connected. With the rule above the outside corners are joined along edges
// and across the diagonal of an ambiguous face, so the outside is disconnected
// only when it is exactly two opposite corners (the "ring" configurations,
// whose inside is a hexagon of edges around the cube): there a disk per loop
// would fill the ring. Those 4 configurations, and the ones with an ambiguous
// face (kept simple to triangulate without folds), are marked `needs_cone`;
// the contouring cones such cubes from their centre instead (see
// contour_cubical_shape.h). Every other configuration gets one disk per loop.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_CUBE_CONTOUR_TABLE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_CUBE_CONTOUR_TABLE_H

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Corner c of a unit cube is (c & 1, (c >> 1) & 1, (c >> 2) & 1).
struct Cube_topology
{
  // Edges as corner pairs: 4 along x, 4 along y, 4 along z.
  static constexpr int edge_corner[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                             {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  // Faces x=0, x=1, y=0, y=1, z=0, z=1; corners counter-clockwise seen from
  // outside the cube.
  static constexpr int face_corner[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                            {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  // The 4 edges of each face, in the order of face_corner (edge i joins
  // corner i and corner i+1).
  static int face_edge(int f, int i) { return tables().face_edge[f][i]; }

  // The edge joining corners a and b, or -1.
  static int edge_between(int a, int b) { return tables().edge_index[a][b]; }

private:
  struct Tables
  {
    int edge_index[8][8];
    int face_edge[6][4];
  };
  static const Tables& tables()
  {
    static const Tables t = [] {
      Tables r;
      for(int a = 0; a < 8; ++a)
        for(int b = 0; b < 8; ++b)
          r.edge_index[a][b] = -1;
      for(int e = 0; e < 12; ++e) {
        r.edge_index[edge_corner[e][0]][edge_corner[e][1]] = e;
        r.edge_index[edge_corner[e][1]][edge_corner[e][0]] = e;
      }
      for(int f = 0; f < 6; ++f)
        for(int i = 0; i < 4; ++i)
          r.face_edge[f][i] = r.edge_index[face_corner[f][i]][face_corner[f][(i + 1) % 4]];
      return r;
    }();
    return t;
  }
};

struct Cube_configuration
{
  bool needs_cone = false;             // ambiguous face or ring: cone the cube from its centre
  std::vector<std::vector<int>> loops; // per loop, the crossed edges in order (outward orientation)
};

inline bool is_ambiguous_face(unsigned inside_mask, int f)
{
  int in[4];
  for(int i = 0; i < 4; ++i)
    in[i] = int((inside_mask >> Cube_topology::face_corner[f][i]) & 1u);
  return in[0] == in[2] && in[1] == in[3] && in[0] != in[1];
}

inline bool is_ring_configuration(unsigned inside_mask)
{
  for(unsigned c = 0; c < 4; ++c)
    if(inside_mask == (255u ^ ((1u << c) | (1u << (7 - c)))))
      return true;
  return false;
}

// Loops of the rule above for one configuration (faces oriented from outside:
// the chained loop has the inside on its left seen from outside the cube, so
// it is reversed to give outward normals).
inline std::vector<std::vector<int>> trace_cube_loops(unsigned inside_mask)
{
  int next[12];
  std::fill(next, next + 12, -1);
  for(int f = 0; f < 6; ++f) {
    bool in[4];
    int count = 0;
    for(int i = 0; i < 4; ++i)
      count += (in[i] = ((inside_mask >> Cube_topology::face_corner[f][i]) & 1u) != 0);
    if(count == 0 || count == 4)
      continue;
    for(int s = 0; s < 4; ++s) {
      if(!in[s] || in[(s + 3) % 4])
        continue; // not the start of a run
      int e = s;
      while(in[(e + 1) % 4])
        e = (e + 1) % 4;
      const int enter = Cube_topology::face_edge(f, (s + 3) % 4); // out -> in
      const int leave = Cube_topology::face_edge(f, e);           // in -> out
      next[leave] = enter;
    }
  }
  std::vector<std::vector<int>> loops;
  bool used[12] = {};
  for(int start = 0; start < 12; ++start) {
    if(next[start] < 0 || used[start])
      continue;
    std::vector<int> loop;
    for(int e = start; !used[e]; e = next[e]) {
      used[e] = true;
      loop.push_back(e);
    }
    std::reverse(loop.begin(), loop.end());
    loops.push_back(std::move(loop));
  }
  return loops;
}

inline const std::array<Cube_configuration, 256>& cube_configurations()
{
  static const std::array<Cube_configuration, 256> table = [] {
    std::array<Cube_configuration, 256> t;
    for(unsigned m = 0; m < 256; ++m) {
      bool ambiguous = false;
      for(int f = 0; f < 6; ++f)
        ambiguous = ambiguous || is_ambiguous_face(m, f);
      t[m].needs_cone = ambiguous || is_ring_configuration(m);
      t[m].loops = trace_cube_loops(m);
    }
    return t;
  }();
  return table;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_CUBE_CONTOUR_TABLE_H
