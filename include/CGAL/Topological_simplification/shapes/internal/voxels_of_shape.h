// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplified shape of a volume written back as voxels. Step 2 changes
// cells, not voxels: a cut may remove the edge between two voxels and keep
// both, a fill may add a voxel and only some of the cells around it. With
// 6-connectivity a voxel set stands for the full subcomplex of its voxels
// (every cell whose vertices are all in it), so the voxels of the
// simplified shape S' stand for S' plus the "extra" cells that have all
// their vertices in S' but are not in it. These can only be cells that were
// cut, or cells around a filled voxel, so they are found from the changed
// cells alone.
//
// The cells of the grid are the voxels of the doubled grid (2n - 1 per
// axis); the doubled voxels of S', with 6-connectivity, are a cubical
// subdivision of S'. There each extra cell is made to agree with S' by
// simple voxels only (internal/simple_voxel.h), which change no homotopy
// type: the extra cell is added if it is simple; else the cells around one
// of its vertices (the vertex included) are removed one simple voxel at a
// time, trying the vertices nearest the outside (largest value - iso)
// first. When every extra cell is settled, the doubled voxels are the full
// subcomplex of their vertices: the voxels of the input grid that these
// vertices are have exactly the topology of S'. If an extra cell cannot be
// settled, the doubled grid itself is the answer. Either answer is counted
// again from the voxels (voxel_betti_numbers()).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/Simplified_voxels.h>
#include <CGAL/Topological_simplification/shapes/internal/flat_hash_map.h>
#include <CGAL/Topological_simplification/shapes/internal/simple_voxel.h>
#include <CGAL/Topological_simplification/shapes/voxel_topology.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Steps 1 to 4 (see the top of this file) on the padded grid K: vertex
// (i+1, j+1, k+1) of K is voxel (i, j, k) of the input, with the value
// `values[v]` (the padding's is outside).
template <class Index>
class Voxels_of_shape
{
public:
  Voxels_of_shape(const Cubical_complex<3>& K, const std::vector<double>& values, const Level_set& level_set,
                  const Simplification_result<Index>& s, const std::vector<std::size_t>& betti)
    : K_(K), values_(values), level_set_(level_set), s_(s), G_(s.filtration), betti_(betti)
  {
    const auto& nv = K.vertex_counts();
    for(int a = 0; a < 3; ++a)
      n_[std::size_t(a)] = nv[std::size_t(a)] - 2;
  }

  // Steps 1 to 3: the voxels on the input grid, verified; when they cannot
  // be settled (or S' reaches the padding), not matching, with unsettled().
  Simplified_voxels operator()()
  {
    Simplified_voxels r;
    input_grid(r);
    reaches_padding_ = touches_padding();
    if(reaches_padding_) { // a fill went beyond the border: the input grid cannot hold it
      unsettled_ = r.inside;
      r.attempts.push_back("input grid: the shape reached beyond the volume's border");
      return r;
    }
    const std::vector<std::uint64_t> extra = extra_cells(r);
    r.extra_cells = extra.size();
    if(!settle(r, extra)) {
      unsettled_ = r.inside;
      r.attempts.push_back("input grid: an extra cell could not be settled by simple voxels");
      return r;
    }
    accept(r, "input grid: " + std::to_string(extra.size()) + " extra cells settled, " +
                std::to_string(r.voxels_removed) + " voxels removed");
    return r;
  }

  // Step 4, the fallback: the doubled grid, which keeps r's attempts.
  Simplified_voxels doubled(const Simplified_voxels& before) const
  {
    Simplified_voxels r;
    r.attempts = before.attempts;
    r.extra_cells = before.extra_cells;
    doubled_grid(r);
    accept(r, "doubled grid");
    return r;
  }

  // The input-grid voxels when an extra cell could not be settled (empty
  // otherwise): the vertices of S' with what the settling did, whose
  // topology is then not that of S'.
  const std::vector<std::uint8_t>& unsettled() const { return unsettled_; }

private:
  double f(std::uint64_t v) const
  {
    return level_set_.inside == Inside::below ? values_[v] - level_set_.iso : level_set_.iso - values_[v];
  }
  bool inside_input(std::uint64_t v) const { return f(v) < 0; }
  bool in_result(std::uint64_t c) const { return G_.is_negative(std::size_t(c)); }

  // The K vertex of input voxel (i, j, k) and back.
  std::uint64_t vertex_of_voxel(std::uint64_t i, std::uint64_t j, std::uint64_t k) const
  {
    return K_.vertex({{i + 1, j + 1, k + 1}});
  }
  std::uint64_t voxel_of_vertex(const std::array<std::uint64_t, 3>& p) const
  {
    return (p[0] - 1) + n_[0] * ((p[1] - 1) + n_[1] * (p[2] - 1));
  }

  // A padding vertex in S' (the shape reached beyond the volume's border).
  bool touches_padding() const
  {
    const auto& nv = K_.vertex_counts();
    for(std::uint64_t k = 0; k < nv[2]; ++k)
      for(std::uint64_t j = 0; j < nv[1]; ++j) {
        const bool side = j == 0 || k == 0 || j + 1 == nv[1] || k + 1 == nv[2];
        const std::uint64_t step = side ? 1 : nv[0] - 1; // inner rows: their two ends only
        for(std::uint64_t i = 0; i < nv[0]; i += step)
          if(in_result(K_.vertex_cell(K_.vertex({{i, j, k}}))))
            return true;
      }
    return false;
  }

  // Step 1: the voxels whose vertex is in S'.
  void input_grid(Simplified_voxels& r) const
  {
    r.grid = Simplified_voxels::Grid::input;
    r.size = n_;
    r.origin_offset = 0;
    r.inside.assign(std::size_t(n_[0] * n_[1] * n_[2]), 0);
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < n_[2]; ++k)
      for(std::uint64_t j = 0; j < n_[1]; ++j)
        for(std::uint64_t i = 0; i < n_[0]; ++i, ++v)
          r.inside[v] = in_result(K_.vertex_cell(vertex_of_voxel(i, j, k))) ? 1 : 0;
  }

  // Whether every vertex of cell c is an inside voxel of r.
  bool all_vertices_inside(std::uint64_t c, const Simplified_voxels& r) const
  {
    bool all = true;
    K_.for_each_vertex(c, [&](std::uint64_t v) {
      const auto p = K_.vertex_coordinates(v);
      for(int a = 0; a < 3; ++a)
        all = all && p[std::size_t(a)] >= 1 && p[std::size_t(a)] <= n_[std::size_t(a)]; // not the padding
      all = all && r.inside[std::size_t(voxel_of_vertex(p))] != 0;
    });
    return all;
  }

  // The cells outside S' with all their vertices in the voxels: among the
  // cut cells and the cells around filled vertices (see the top of this
  // file), sorted by dimension, then id.
  std::vector<std::uint64_t> extra_cells(const Simplified_voxels& r) const
  {
    std::vector<std::uint64_t> candidates;
    for(const auto& c : s_.cut_cells)
      candidates.push_back(std::uint64_t(c.cell));
    for(const auto& c : s_.filled_cells)
      if(K_.cell_dimension(std::uint64_t(c.cell)) == 0)
        around_vertex(std::uint64_t(c.cell), candidates);
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::vector<std::pair<int, std::uint64_t>> extra;
    for(std::uint64_t c : candidates)
      if(!in_result(c) && all_vertices_inside(c, r))
        extra.emplace_back(K_.cell_dimension(c), c);
    std::sort(extra.begin(), extra.end());
    std::vector<std::uint64_t> out;
    for(const auto& e : extra)
      out.push_back(e.second);
    return out;
  }

  // f(dx, dy, dz, cell) for the cells at Khalimsky offsets in {-1, 0, 1}^3
  // from c that are in the grid.
  template <class F>
  void for_each_around(std::uint64_t c, F&& f) const
  {
    const auto x = K_.coordinates(c);
    const auto& m = K_.khalimsky_sizes();
    for(int dz = -1; dz <= 1; ++dz)
      for(int dy = -1; dy <= 1; ++dy)
        for(int dx = -1; dx <= 1; ++dx) {
          const std::int64_t y[3] = {std::int64_t(x[0]) + dx, std::int64_t(x[1]) + dy, std::int64_t(x[2]) + dz};
          bool in = true;
          for(int a = 0; a < 3; ++a)
            in = in && y[a] >= 0 && y[a] < std::int64_t(m[std::size_t(a)]);
          if(in)
            f(dx, dy, dz, K_.cell({{std::uint64_t(y[0]), std::uint64_t(y[1]), std::uint64_t(y[2])}}));
        }
  }

  // The cells that have the 0-cell c as a vertex.
  void around_vertex(std::uint64_t c, std::vector<std::uint64_t>& out) const
  {
    for_each_around(c, [&](int, int, int, std::uint64_t d) { out.push_back(d); });
  }

  // Membership of cell c in the doubled voxels being settled.
  bool in_doubled(std::uint64_t c) const
  {
    const std::uint8_t* v = overlay_.find(c);
    return v ? *v != 0 : in_result(c);
  }

  // The 3x3x3 doubled voxels around cell c (beyond the grid: background).
  std::uint32_t neighbourhood(std::uint64_t c) const
  {
    std::uint32_t bits = 0;
    for_each_around(c, [&](int dx, int dy, int dz, std::uint64_t d) {
      if(in_doubled(d))
        bits |= 1u << neighbour_bit(dx, dy, dz);
    });
    return bits;
  }

  // Removes the cells around vertex v (v included) one simple voxel at a
  // time; on failure puts back what it removed.
  bool remove_star(std::uint64_t v)
  {
    std::vector<std::uint64_t> star, removed;
    around_vertex(K_.vertex_cell(v), star);
    star.erase(std::remove_if(star.begin(), star.end(), [&](std::uint64_t c) { return !in_doubled(c); }), star.end());
    bool progress = true;
    while(!star.empty() && progress) {
      progress = false;
      for(std::size_t i = 0; i < star.size();) {
        if(is_simple_voxel(neighbourhood(star[i]))) {
          overlay_[star[i]] = 0;
          removed.push_back(star[i]);
          star[i] = star.back();
          star.pop_back();
          progress = true;
        } else {
          ++i;
        }
      }
    }
    if(star.empty())
      return true;
    for(std::uint64_t c : removed)
      overlay_[c] = 1;
    return false;
  }

  // Adds the extra cells that are simple voxels, in passes until none is
  // (adding one can make its neighbours simple: the rungs and squares of a
  // ladder along a filled path); drops those a removal settled.
  void add_simple_cells(const Simplified_voxels& r, std::vector<std::uint64_t>& pending)
  {
    for(bool progress = true; progress;) {
      progress = false;
      std::size_t kept = 0;
      for(std::uint64_t c : pending) {
        if(!all_vertices_inside(c, r))
          continue;
        if(is_simple_voxel(neighbourhood(c))) {
          overlay_[c] = 1;
          progress = true;
          continue;
        }
        pending[kept++] = c;
      }
      pending.resize(kept);
    }
  }

  // Removes one vertex of c with the cells around it, the vertices nearest
  // the outside first.
  bool remove_a_vertex(Simplified_voxels& r, std::uint64_t c)
  {
    std::vector<std::pair<double, std::uint64_t>> vertices;
    K_.for_each_vertex(c, [&](std::uint64_t v) { vertices.emplace_back(-f(v), v); });
    std::sort(vertices.begin(), vertices.end());
    for(const auto& fv : vertices)
      if(remove_star(fv.second)) {
        r.inside[std::size_t(voxel_of_vertex(K_.vertex_coordinates(fv.second)))] = 0;
        ++r.voxels_removed;
        return true;
      }
    return false;
  }

  // Settles every extra cell (see the top of this file): simple additions
  // first; where none is left, a vertex removed from each extra cell that
  // is still whole; until none is left, or no removal is possible.
  bool settle(Simplified_voxels& r, std::vector<std::uint64_t> pending)
  {
    while(true) {
      add_simple_cells(r, pending);
      if(pending.empty())
        return true;
      bool removed = false;
      for(std::uint64_t c : pending)
        if(all_vertices_inside(c, r) && remove_a_vertex(r, c))
          removed = true;
      if(!removed)
        return false;
    }
  }

  // Step 4: a voxel per cell; the box of the input's cells unless S'
  // reaches the padding.
  void doubled_grid(Simplified_voxels& r) const
  {
    const bool whole = reaches_padding_;
    const auto& m = K_.khalimsky_sizes();
    const std::uint64_t lo = whole ? 0 : 2;
    r.grid = Simplified_voxels::Grid::doubled;
    r.origin_offset = whole ? -1 : 0;
    for(int a = 0; a < 3; ++a)
      r.size[std::size_t(a)] = whole ? m[std::size_t(a)] : 2 * n_[std::size_t(a)] - 1;
    r.inside.assign(std::size_t(r.size[0] * r.size[1] * r.size[2]), 0);
    std::size_t v = 0;
    for(std::uint64_t z = 0; z < r.size[2]; ++z)
      for(std::uint64_t y = 0; y < r.size[1]; ++y)
        for(std::uint64_t x = 0; x < r.size[0]; ++x, ++v)
          r.inside[v] = in_result(K_.cell({{x + lo, y + lo, z + lo}})) ? 1 : 0;
  }

  // The changes against the input shape (on the doubled grid, a cell was in
  // it when all its vertices were inside).
  void record_changes(Simplified_voxels& r) const
  {
    r.changes.assign(r.inside.size(), 0);
    r.voxels_cut = r.voxels_filled = 0;
    const std::uint64_t lo = r.origin_offset < 0 ? 0 : 2;
    std::size_t v = 0;
    for(std::uint64_t z = 0; z < r.size[2]; ++z)
      for(std::uint64_t y = 0; y < r.size[1]; ++y)
        for(std::uint64_t x = 0; x < r.size[0]; ++x, ++v) {
          bool before = true;
          if(r.grid == Simplified_voxels::Grid::input)
            before = inside_input(vertex_of_voxel(x, y, z));
          else
            K_.for_each_vertex(K_.cell({{x + lo, y + lo, z + lo}}),
                               [&](std::uint64_t w) { before = before && inside_input(w); });
          const bool after = r.inside[v] != 0;
          if(before != after) {
            r.changes[v] = after ? 2 : 1;
            ++(after ? r.voxels_filled : r.voxels_cut);
          }
        }
  }

  // Counts the voxels' Betti numbers; on a match, records the changes.
  bool accept(Simplified_voxels& r, const std::string& attempt) const
  {
    r.betti = voxel_betti_numbers(r.inside, r.size, 6);
    r.matches = betti_.size() == 3 && std::equal(betti_.begin(), betti_.end(), r.betti.begin());
    r.attempts.push_back(attempt + ": (" + std::to_string(r.betti[0]) + ", " + std::to_string(r.betti[1]) + ", " +
                         std::to_string(r.betti[2]) + ")" + (r.matches ? "" : ", no match"));
    if(r.matches || r.grid == Simplified_voxels::Grid::doubled)
      record_changes(r);
    return r.matches;
  }

  const Cubical_complex<3>& K_;
  const std::vector<double>& values_;
  const Level_set& level_set_;
  const Simplification_result<Index>& s_;
  const Filtration<Index>& G_;
  const std::vector<std::size_t>& betti_;
  std::array<std::uint64_t, 3> n_;
  bool reaches_padding_ = false; // S' has a padding vertex (set by operator())
  std::vector<std::uint8_t> unsettled_;
  Flat_hash_map<std::uint8_t> overlay_; // doubled voxels changed from S' while settling (1 in, 0 out)
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H
