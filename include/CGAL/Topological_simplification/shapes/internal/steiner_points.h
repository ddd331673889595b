// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The graded Steiner points of `tetrahedralize_mesh()`: what matters for the
// topology of the shape complex is that the cells outside the solid have a
// vertex outside, so vertices are needed off the surface near it, while far
// from it tetrahedra can be large. The points are the leaf centers of an
// octree over the box whose cells are split while closer to the surface than
// their diagonal, down to a size h (and always while larger than the far
// edge), slightly perturbed, inside the box and at least 0.3 h from the
// surface.
//
// The octree is built level by level so that the distance queries of a
// level (and those of the points) run on two threads when there are many;
// the leaves are then visited in a fixed depth-first order (last root and
// last child first), which fixes the order of the points and of the
// perturbations whatever the threads.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_STEINER_POINTS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_STEINER_POINTS_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

struct Octree_cell
{
  double c[3];
  double s;
  double d;               // distance of the center to the surface
  std::uint32_t children; // index of the first of 8 children, 0 for a leaf
};

// The octree over the box [lo, hi]: its roots (cubes of side `far_edge`)
// first, then every level after the one it splits. `distance(x, y, z)` is
// called concurrently.
template <class Distance>
std::vector<Octree_cell> graded_octree(const double lo[3], const double hi[3], double h, double far_edge,
                                       const Distance& distance, std::size_t& roots)
{
  std::vector<Octree_cell> cells;
  std::size_t n[3];
  for(int a = 0; a < 3; ++a)
    n[a] = std::max<std::size_t>(1, std::size_t(std::ceil((hi[a] - lo[a]) / far_edge - 1e-9)));
  for(std::size_t i = 0; i < n[0]; ++i)
    for(std::size_t j = 0; j < n[1]; ++j)
      for(std::size_t k = 0; k < n[2]; ++k)
        cells.push_back(Octree_cell{{lo[0] + (double(i) + 0.5) * far_edge, lo[1] + (double(j) + 0.5) * far_edge,
                                     lo[2] + (double(k) + 0.5) * far_edge},
                                    far_edge, 0, 0});
  roots = cells.size();
  const double root3 = std::sqrt(3.0);
  auto split = [&](const Octree_cell& cell) { return cell.s > 1.5 * h && cell.d < root3 * cell.s; };
  for(std::size_t begin = 0, end = cells.size(); begin < end; begin = end, end = cells.size()) {
    for_two_halves(use_second_thread(end - begin, 0, 4096), end - begin, [&](std::size_t b, std::size_t e) {
      for(std::size_t i = begin + b; i < begin + e; ++i)
        cells[i].d = distance(cells[i].c[0], cells[i].c[1], cells[i].c[2]);
    });
    for(std::size_t i = begin; i < end; ++i) {
      if(!split(cells[i]))
        continue;
      if(cells.size() + 8 >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
        throw Invalid_input("tetrahedralize_mesh: too many octree cells for the Steiner points; lower the resolution");
      cells[i].children = std::uint32_t(cells.size());
      const Octree_cell parent = cells[i];
      const double q = parent.s / 4;
      for(int o = 0; o < 8; ++o)
        cells.push_back(Octree_cell{{parent.c[0] + ((o & 1) ? q : -q), parent.c[1] + ((o & 2) ? q : -q),
                                     parent.c[2] + ((o & 4) ? q : -q)},
                                    parent.s / 2, 0, 0});
    }
  }
  return cells;
}

// Appends the graded Steiner points (see the top of this header) to `xyz`
// (3 coordinates each) and their distances to the surface to `dist`.
// `distance(x, y, z)` is called concurrently.
template <class Distance>
void graded_points(const double lo[3], const double hi[3], double h, double far_edge, const Distance& distance,
                   std::vector<double>& xyz, std::vector<double>& dist)
{
  std::size_t roots = 0;
  const std::vector<Octree_cell> cells = graded_octree(lo, hi, h, far_edge, distance, roots);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto jitter = [&state]() { // in [-0.5, 0.5), deterministic
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(std::uint64_t(1) << 53) - 0.5;
  };
  const std::size_t first = xyz.size() / 3;
  std::vector<std::uint32_t> stack;
  for(std::size_t r = 0; r < roots; ++r)
    stack.push_back(std::uint32_t(r));
  while(!stack.empty()) {
    const Octree_cell& cell = cells[stack.back()];
    stack.pop_back();
    if(cell.children != 0) {
      for(std::uint32_t o = 0; o < 8; ++o)
        stack.push_back(cell.children + o);
      continue;
    }
    if(cell.d < 0.3 * h)
      continue;
    double p[3];
    bool in = true;
    for(int a = 0; a < 3; ++a) {
      p[a] = cell.c[a] + 0.1 * cell.s * jitter();
      in = in && p[a] > lo[a] + 0.05 * h && p[a] < hi[a] - 0.05 * h;
    }
    if(in)
      xyz.insert(xyz.end(), p, p + 3);
  }
  const std::size_t added = xyz.size() / 3 - first;
  dist.resize(dist.size() + added);
  double* out = dist.data() + dist.size() - added;
  const double* at = xyz.data() + 3 * first;
  for_two_halves(use_second_thread(added, 0, 4096), added, [&](std::size_t b, std::size_t e) {
    for(std::size_t i = b; i < e; ++i)
      out[i] = distance(at[3 * i], at[3 * i + 1], at[3 * i + 2]);
  });
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_STEINER_POINTS_H
