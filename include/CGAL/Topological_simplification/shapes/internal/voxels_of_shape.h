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
// first; else, where that vertex is on a one-voxel curve or sheet that its
// removal would break, voxels beside it are first added with their cells
// (simply) so that the curve or sheet runs through them instead (a
// detour). When every extra cell is settled, the doubled voxels are the full
// subcomplex of their vertices: the voxels of the input grid that these
// vertices are have exactly the topology of S'. If an extra cell cannot be
// settled, its vertex nearest the outside is "stuck" (stuck_voxels(), for
// the caller's repair), and the doubled grid is the last answer. Every
// answer is counted again from the voxels (voxel_betti_numbers()).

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
                  const Simplification_result<Index>& s, const std::vector<std::size_t>& betti,
                  const std::vector<std::uint8_t>& protected_voxels)
    : K_(K), values_(values), level_set_(level_set), s_(s), G_(s.filtration), betti_(betti),
      protected_voxels_(protected_voxels)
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

  // Then, the voxels (indices into unsettled()) that would have to leave
  // the shape for the extra cells left to go, one per extra cell, where
  // their removal changes the topology.
  const std::vector<std::size_t>& stuck_voxels() const { return stuck_; }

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

  // Sets the doubled voxel c, noting its old state in the journal.
  void set_doubled(std::uint64_t c, bool in)
  {
    journal_.emplace_back(c, std::uint8_t(in_doubled(c) ? 1 : 0));
    overlay_[c] = in ? 1 : 0;
  }

  // Undoes the journal back to `mark` entries, and the voxels in `voxels`
  // (which were added to r) with it.
  void roll_back(std::size_t mark, Simplified_voxels& r, const std::vector<std::uint64_t>& voxels)
  {
    for(; journal_.size() > mark; journal_.pop_back())
      overlay_[journal_.back().first] = journal_.back().second;
    for(std::uint64_t w : voxels)
      r.inside[std::size_t(voxel_of_vertex(K_.vertex_coordinates(w)))] = 0;
  }

  // Flips the doubled voxels of `cells` to `in`, one simple voxel at a time
  // in passes until none is left or none is simple; true when none is left.
  bool flip_simply(std::vector<std::uint64_t>& cells, bool in)
  {
    for(bool progress = true; !cells.empty() && progress;) {
      progress = false;
      for(std::size_t i = 0; i < cells.size();) {
        if(is_simple_voxel(neighbourhood(cells[i]))) {
          set_doubled(cells[i], in);
          cells[i] = cells.back();
          cells.pop_back();
          progress = true;
        } else {
          ++i;
        }
      }
    }
    return cells.empty();
  }

  // Removes the cells around vertex v (v included) by simple voxels; on
  // failure puts back what it removed.
  bool remove_star(std::uint64_t v)
  {
    std::vector<std::uint64_t> star;
    around_vertex(K_.vertex_cell(v), star);
    star.erase(std::remove_if(star.begin(), star.end(), [&](std::uint64_t c) { return !in_doubled(c); }), star.end());
    const std::size_t mark = journal_.size();
    if(flip_simply(star, false))
      return true;
    for(; journal_.size() > mark; journal_.pop_back())
      overlay_[journal_.back().first] = journal_.back().second;
    return false;
  }

  // Whether the voxel of vertex w may join the shape: in the grid (not the
  // padding), outside the voxels and not protected.
  bool may_add(const Simplified_voxels& r, std::uint64_t w) const
  {
    const auto p = K_.vertex_coordinates(w);
    for(int a = 0; a < 3; ++a)
      if(p[std::size_t(a)] < 1 || p[std::size_t(a)] > n_[std::size_t(a)])
        return false;
    const std::size_t voxel = std::size_t(voxel_of_vertex(p));
    return r.inside[voxel] == 0 && (protected_voxels_.empty() || protected_voxels_[voxel] == 0);
  }

  // Adds the voxel of vertex w with the cells around it that then have all
  // their vertices in the voxels, by simple voxels; all or nothing.
  bool add_star(Simplified_voxels& r, std::uint64_t w)
  {
    r.inside[std::size_t(voxel_of_vertex(K_.vertex_coordinates(w)))] = 1;
    std::vector<std::uint64_t> star;
    around_vertex(K_.vertex_cell(w), star);
    star.erase(std::remove_if(star.begin(), star.end(),
                              [&](std::uint64_t c) { return in_doubled(c) || !all_vertices_inside(c, r); }),
               star.end());
    const std::size_t mark = journal_.size();
    if(flip_simply(star, true))
      return true;
    roll_back(mark, r, {w});
    return false;
  }

  // Removes vertex v where its star is not removable as it is (v is on a
  // one-voxel curve or sheet that the removal would break): the shape is
  // first thickened beside v, one voxel of v's 26-neighbourhood at a time
  // (added with its star by simple voxels, the nearest the inside first),
  // until v's star can go, so that the curve or sheet then runs through
  // the added voxels instead. All or nothing; the added voxels are counted.
  bool remove_with_detour(Simplified_voxels& r, std::uint64_t v)
  {
    std::vector<std::pair<double, std::uint64_t>> beside;
    const auto p = K_.vertex_coordinates(v);
    for(int dz = -1; dz <= 1; ++dz)
      for(int dy = -1; dy <= 1; ++dy)
        for(int dx = -1; dx <= 1; ++dx) {
          const std::array<std::uint64_t, 3> q{{p[0] + dx, p[1] + dy, p[2] + dz}}; // p is never on the padding
          const std::uint64_t w = K_.vertex(q);
          if(may_add(r, w))
            beside.emplace_back(f(w), w);
        }
    std::sort(beside.begin(), beside.end());
    const std::size_t mark = journal_.size();
    std::vector<std::uint64_t> added;
    for(const auto& fw : beside) {
      if(!add_star(r, fw.second))
        continue;
      added.push_back(fw.second);
      if(remove_star(v)) {
        r.voxels_added += added.size();
        return true;
      }
    }
    roll_back(mark, r, added);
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

  // Removes one vertex of c with the cells around it (with a detour or
  // not), the vertices nearest the outside first.
  bool remove_a_vertex(Simplified_voxels& r, std::uint64_t c, bool detour)
  {
    journal_.clear(); // nothing before this can be undone
    std::vector<std::pair<double, std::uint64_t>> vertices;
    K_.for_each_vertex(c, [&](std::uint64_t v) { vertices.emplace_back(-f(v), v); });
    std::sort(vertices.begin(), vertices.end());
    for(const auto& fv : vertices)
      if(detour ? remove_with_detour(r, fv.second) : remove_star(fv.second)) {
        r.inside[std::size_t(voxel_of_vertex(K_.vertex_coordinates(fv.second)))] = 0;
        ++r.voxels_removed;
        return true;
      }
    return false;
  }

  // For each extra cell left whole, its vertex nearest the outside: the
  // voxels whose removal the settling could not make simple.
  void note_stuck(const Simplified_voxels& r, const std::vector<std::uint64_t>& pending)
  {
    for(std::uint64_t c : pending) {
      if(!all_vertices_inside(c, r))
        continue;
      std::pair<double, std::uint64_t> outermost(-1e300, 0);
      K_.for_each_vertex(c, [&](std::uint64_t v) { outermost = std::max(outermost, std::make_pair(f(v), v)); });
      stuck_.push_back(std::size_t(voxel_of_vertex(K_.vertex_coordinates(outermost.second))));
    }
    std::sort(stuck_.begin(), stuck_.end());
    stuck_.erase(std::unique(stuck_.begin(), stuck_.end()), stuck_.end());
  }

  // Settles every extra cell (see the top of this file): simple additions
  // first; where none is left, a vertex removed from each extra cell that
  // is still whole; where no vertex can go as it is, with a detour (dearer,
  // so only then); until none is left, or no removal is possible.
  bool settle(Simplified_voxels& r, std::vector<std::uint64_t> pending)
  {
    for(bool detour = false;;) {
      add_simple_cells(r, pending);
      if(pending.empty())
        return true;
      bool removed = false;
      for(std::uint64_t c : pending)
        if(all_vertices_inside(c, r) && remove_a_vertex(r, c, detour))
          removed = true;
      if(!removed && detour) {
        note_stuck(r, pending);
        return false;
      }
      detour = !removed;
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
  const std::vector<std::uint8_t>& protected_voxels_; // nonzero: may not change (empty: none)
  std::vector<std::uint8_t> unsettled_;
  std::vector<std::size_t> stuck_; // see stuck_voxels()
  Flat_hash_map<std::uint8_t> overlay_; // doubled voxels changed from S' while settling (1 in, 0 out)
  std::vector<std::pair<std::uint64_t, std::uint8_t>> journal_; // overlay changes with the old states, to undo
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H
