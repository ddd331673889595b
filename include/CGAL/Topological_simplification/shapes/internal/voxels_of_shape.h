// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The simplified shape of a volume written back as voxels. Step 2 changes
// cells, not voxels: a cut may remove the edge between two voxels and keep
// both, a fill may add a square between voxels and no voxel. A voxel set
// stands for a complex: with 6-connectivity the voxels are the grid's
// vertices and the set stands for its full subcomplex (every cell whose
// vertices are all in it); with 26-connectivity they are its cubes and the
// set stands for their closure. So the voxels of the simplified shape S'
// (its vertices, or its cubes) stand for a complex that differs from S' in
// "extra" cells: with 6, cells outside S' whose vertices are all in it (cut
// cells, or cells around a filled vertex); with 26, cells of S' on no cube
// of it (filled cells, or faces of a cut cube). They are found from the
// changed cells alone.
//
// The cells of the grid are the voxels of the doubled grid (2n - 1 per
// axis); the doubled voxels of S', with 6-connectivity, are a cubical
// subdivision of S'. There each extra cell is made to agree with the voxels
// by simple voxels only (internal/simple_voxel.h), which change no homotopy
// type:
//  1. the extra cell itself is flipped if it is simple;
//  2. else one voxel of it changes with the cells around it, one simple
//     voxel at a time: with 6 a vertex of it leaves the shape (the nearest
//     the outside first), with 26 a cube on it joins (the nearest the
//     inside first);
//  3. else, where that voxel is on a one-voxel curve or sheet that the
//     change would break (or join), voxels beside it first change the other
//     way with their cells (simply), so that the curve or sheet runs
//     through them instead (a detour).
// When every extra cell is settled, the doubled voxels are the complex the
// voxels stand for, so the voxels have exactly the topology of S'. If an
// extra cell cannot be settled, the voxel of step 2 is "stuck"
// (stuck_voxels(), for the caller's repair), and the doubled grid is the
// last answer. Every answer is counted again from the voxels
// (voxel_betti_numbers()).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/Simplified_voxels.h>
#include <CGAL/Topological_simplification/shapes/internal/flat_hash_map.h>
#include <CGAL/Topological_simplification/shapes/internal/simple_voxel.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/voxel_topology.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Steps 1 to 3 (see the top of this file) on the padded grid K of
// volume_grid(): padded voxel (x, y, z), with the value `values[x + X * (y
// + Y * z)]`, is the cell at Khalimsky coordinates 2 (x, y, z) (6) or 2 (x,
// y, z) + 1 (26); input voxel (i, j, k) is padded voxel (i+1, j+1, k+1).
template <class Index>
class Voxels_of_shape
{
public:
  Voxels_of_shape(const Cubical_complex<3>& K, const std::vector<double>& values, const Level_set& level_set,
                  const Simplification_result<Index>& s, const std::vector<std::size_t>& betti,
                  const std::vector<std::uint8_t>& protected_voxels)
    : K_(K), values_(values), level_set_(level_set), s_(s), G_(s.filtration), betti_(betti),
      protected_voxels_(protected_voxels), odd_(level_set.connectivity == Connectivity::twenty_six ? 1 : 0)
  {
    const auto& nv = K.vertex_counts();
    for(int a = 0; a < 3; ++a) {
      padded_[std::size_t(a)] = nv[std::size_t(a)] - odd_;
      n_[std::size_t(a)] = padded_[std::size_t(a)] - 2;
    }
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
                std::to_string(r.voxels_settled) + " voxels " + (odd_ ? "added" : "removed"));
    return r;
  }

  // The fallback: the doubled grid, which keeps r's attempts.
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
  // otherwise): the voxels of S' with what the settling did, whose
  // topology is then not that of S'.
  const std::vector<std::uint8_t>& unsettled() const { return unsettled_; }

  // Then, the voxels (indices into unsettled()) that would have to change
  // for the extra cells left to go, one per extra cell, where that change
  // alters the topology; stuck_state() is what they would become (0 with
  // 6-connectivity: they would leave the shape; 1 with 26: they would join).
  const std::vector<std::size_t>& stuck_voxels() const { return stuck_; }
  std::uint8_t stuck_state() const { return std::uint8_t(odd_); }

private:
  static constexpr std::size_t no_voxel = std::numeric_limits<std::size_t>::max();

  // f (value - iso, or iso - value) of voxel cell c: negative inside.
  double f(std::uint64_t c) const
  {
    const auto x = K_.coordinates(c);
    const double value = values_[std::size_t((x[0] - odd_) / 2 +
                                             padded_[0] * ((x[1] - odd_) / 2 + padded_[1] * ((x[2] - odd_) / 2)))];
    return level_set_.signed_value(value);
  }
  bool in_result(std::uint64_t c) const { return G_.is_negative(std::size_t(c)); }

  // The cell of input voxel (i, j, k), and the input voxel (index into
  // Simplified_voxels::inside) of voxel cell c, or no_voxel for the padding.
  std::uint64_t voxel_cell(std::uint64_t i, std::uint64_t j, std::uint64_t k) const
  {
    return K_.cell({{2 * (i + 1) + odd_, 2 * (j + 1) + odd_, 2 * (k + 1) + odd_}});
  }
  std::size_t input_voxel(std::uint64_t c) const
  {
    const auto x = K_.coordinates(c);
    std::array<std::uint64_t, 3> q;
    for(std::size_t a = 0; a < 3; ++a) {
      q[a] = (x[a] - odd_) / 2;
      if(q[a] < 1 || q[a] > n_[a])
        return no_voxel;
      --q[a];
    }
    return std::size_t(q[0] + n_[0] * (q[1] + n_[1] * q[2]));
  }
  bool voxel_inside(std::uint64_t c, const Simplified_voxels& r) const
  {
    const std::size_t v = input_voxel(c);
    return v != no_voxel && r.inside[v] != 0;
  }

  // f(voxel cell) for the voxels of cell c: its vertices (6) or the cubes on
  // it (26), the cells at offsets -1/+1 on each axis where c's coordinate
  // has not the voxels' parity.
  template <class F>
  void for_each_voxel_of(std::uint64_t c, F&& fn) const
  {
    for_each_voxel_cell_of(K_.coordinates(c), K_.khalimsky_sizes(), odd_,
                           [&](const std::array<std::uint64_t, 3>& w) { fn(K_.cell(w)); });
  }

  // Whether the voxels `in` holds stand for cell c: all its vertices (6),
  // or some cube on it (26).
  template <class In>
  bool implied_by(std::uint64_t c, const In& in) const
  {
    bool all = true, some = false;
    for_each_voxel_of(c, [&](std::uint64_t v) {
      const bool i = in(v);
      all = all && i;
      some = some || i;
    });
    return odd_ ? some : all;
  }
  bool implied(std::uint64_t c, const Simplified_voxels& r) const
  {
    return implied_by(c, [&](std::uint64_t v) { return voxel_inside(v, r); });
  }

  // A padding voxel in S' (the shape reached beyond the volume's border).
  bool touches_padding() const
  {
    const auto& p = padded_;
    for(std::uint64_t k = 0; k < p[2]; ++k)
      for(std::uint64_t j = 0; j < p[1]; ++j) {
        const bool side = j == 0 || k == 0 || j + 1 == p[1] || k + 1 == p[2];
        const std::uint64_t step = side ? 1 : p[0] - 1; // inner rows: their two ends only
        for(std::uint64_t i = 0; i < p[0]; i += step)
          if(in_result(K_.cell({{2 * i + odd_, 2 * j + odd_, 2 * k + odd_}})))
            return true;
      }
    return false;
  }

  // Step 1: the voxels whose cell is in S'.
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
          r.inside[v] = in_result(voxel_cell(i, j, k)) ? 1 : 0;
  }

  // The cells where S' and what the voxels stand for differ (see the top of
  // this file), sorted by dimension, then id.
  std::vector<std::uint64_t> extra_cells(const Simplified_voxels& r) const
  {
    const auto& thin = odd_ ? s_.filled_cells : s_.cut_cells;    // changed cells the voxels may contradict
    const auto& voxels = odd_ ? s_.cut_cells : s_.filled_cells;  // changed voxels, whose cells may then differ
    const int voxel_dimension = odd_ ? 3 : 0;
    std::vector<std::uint64_t> candidates;
    for(const auto& c : thin)
      candidates.push_back(std::uint64_t(c.cell));
    for(const auto& c : voxels)
      if(K_.cell_dimension(std::uint64_t(c.cell)) == voxel_dimension)
        for_each_around(std::uint64_t(c.cell), [&](int, int, int, std::uint64_t d) { candidates.push_back(d); });
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    std::vector<std::pair<int, std::uint64_t>> extra;
    for(std::uint64_t c : candidates)
      if(in_result(c) != implied(c, r))
        extra.emplace_back(K_.cell_dimension(c), c);
    std::sort(extra.begin(), extra.end());
    std::vector<std::uint64_t> out;
    for(const auto& e : extra)
      out.push_back(e.second);
    return out;
  }

  // f(dx, dy, dz, cell) for the cells at Khalimsky offsets in {-1, 0, 1}^3
  // from c that are in the grid: around a voxel cell, the cells its change
  // affects (the cells on a vertex, the faces of a cube).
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

  // Undoes the journal back to `mark` entries.
  void roll_back(std::size_t mark)
  {
    for(; journal_.size() > mark; journal_.pop_back())
      overlay_[journal_.back().first] = journal_.back().second;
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

  // Whether input voxel cell v may change: in the grid (not the padding)
  // and not protected.
  bool may_change(std::uint64_t v) const
  {
    const std::size_t i = input_voxel(v);
    return i != no_voxel && (protected_voxels_.empty() || protected_voxels_[i] == 0);
  }

  // Sets voxel cell v to `state` with the cells around it that then differ
  // from what the voxels stand for (they all go the same way), by simple
  // voxels; all or nothing.
  bool change_voxel(Simplified_voxels& r, std::uint64_t v, std::uint8_t state)
  {
    const std::size_t i = input_voxel(v);
    r.inside[i] = state;
    std::vector<std::uint64_t> cells;
    for_each_around(v, [&](int, int, int, std::uint64_t c) {
      if(in_doubled(c) != implied(c, r))
        cells.push_back(c);
    });
    const std::size_t mark = journal_.size();
    if(flip_simply(cells, state != 0))
      return true;
    roll_back(mark);
    r.inside[i] = std::uint8_t(1 - state);
    return false;
  }

  // Changes voxel cell v to `state` where it cannot as it is (v is on a
  // one-voxel curve or sheet that the change would break or join): voxels
  // of v's 26-neighbourhood first change the other way, one at a time with
  // their cells, by simple voxels (those the least changed by it first),
  // until v can change, so that the curve or sheet then runs through them
  // instead. All or nothing; the voxels changed beside v are counted.
  bool change_with_detour(Simplified_voxels& r, std::uint64_t v, std::uint8_t state)
  {
    std::vector<std::pair<double, std::uint64_t>> beside;
    const auto x = K_.coordinates(v);
    for(int dz = -2; dz <= 2; dz += 2)
      for(int dy = -2; dy <= 2; dy += 2)
        for(int dx = -2; dx <= 2; dx += 2) {
          // v is an input voxel, so its neighbours are in the padded grid
          const std::uint64_t w = K_.cell({{x[0] + dx, x[1] + dy, x[2] + dz}});
          if(w != v && may_change(w) && r.inside[input_voxel(w)] == state)
            beside.emplace_back(state ? -f(w) : f(w), w);
        }
    std::sort(beside.begin(), beside.end());
    const std::size_t mark = journal_.size();
    std::vector<std::uint64_t> changed;
    for(const auto& fw : beside) {
      if(!change_voxel(r, fw.second, std::uint8_t(1 - state)))
        continue;
      changed.push_back(fw.second);
      if(change_voxel(r, v, state)) {
        r.voxels_detoured += changed.size();
        return true;
      }
    }
    roll_back(mark);
    for(std::uint64_t w : changed)
      r.inside[input_voxel(w)] = state;
    return false;
  }

  // Flips the extra cells that are simple voxels until none is; a flip can
  // make the extra cells around it simple (the rungs and squares of a
  // ladder along a filled path), so these are checked again, and only
  // these (passes over all would be quadratic along long fills). Drops
  // those a voxel change settled; keeps the others in their order.
  void flip_simple_cells(const Simplified_voxels& r, std::vector<std::uint64_t>& pending)
  {
    enum : std::uint8_t { settled, queued, not_simple };
    Flat_hash_map<std::uint8_t> state;
    for(std::uint64_t c : pending)
      state[c] = queued;
    std::vector<std::uint64_t> stack(pending.rbegin(), pending.rend()); // the first on top
    while(!stack.empty()) {
      const std::uint64_t c = stack.back();
      stack.pop_back();
      std::uint8_t& s = *state.find(c);
      if(s != queued)
        continue;
      const bool want = implied(c, r);
      if(in_doubled(c) == want) {
        s = settled;
        continue;
      }
      if(!is_simple_voxel(neighbourhood(c))) {
        s = not_simple;
        continue;
      }
      overlay_[c] = want ? 1 : 0;
      note_change(c);
      s = settled;
      for_each_around(c, [&](int, int, int, std::uint64_t d) {
        std::uint8_t* t = state.find(d);
        if(t && *t == not_simple) {
          *t = queued;
          stack.push_back(d);
        }
      });
    }
    pending.erase(std::remove_if(pending.begin(), pending.end(),
                                 [&](std::uint64_t c) { return *state.find(c) != not_simple; }),
                  pending.end());
  }

  // The voxels of extra cell c that may change so that c goes, in the
  // order to try: with 6 its vertices, the nearest the outside first; with
  // 26 the cubes on it, the nearest the inside first.
  std::vector<std::uint64_t> voxels_to_change(std::uint64_t c, const Simplified_voxels& r) const
  {
    const std::uint8_t state = stuck_state();
    std::vector<std::pair<double, std::uint64_t>> order;
    for_each_voxel_of(c, [&](std::uint64_t v) {
      if(may_change(v) && r.inside[input_voxel(v)] != state)
        order.emplace_back(state ? f(v) : -f(v), v);
    });
    std::sort(order.begin(), order.end());
    std::vector<std::uint64_t> out;
    for(const auto& o : order)
      out.push_back(o.second);
    return out;
  }

  // The block of 4 x 4 x 4 voxels that holds cell c, as one key.
  std::uint64_t block_of(std::uint64_t c) const
  {
    const auto x = K_.coordinates(c);
    return (x[0] >> 3) | ((x[1] >> 3) << 21) | ((x[2] >> 3) << 42);
  }
  void note_change(std::uint64_t c) { block_change_[block_of(c)] = pass_; }

  // Whether an attempt on c that failed in pass `failed` could now go
  // otherwise: something changed since within a block of c's (an attempt
  // reaches 3 voxels from c at most).
  bool changed_near(std::uint64_t c, std::uint32_t failed) const
  {
    const std::uint64_t b = block_of(c);
    for(std::uint64_t dz = 0; dz < 3; ++dz)
      for(std::uint64_t dy = 0; dy < 3; ++dy)
        for(std::uint64_t dx = 0; dx < 3; ++dx) {
          const std::uint64_t key = b + (dx - 1) + ((dy - 1) << 21) + ((dz - 1) << 42); // wraps harmlessly at 0
          const std::uint32_t* when = block_change_.find(key);
          if(when && *when >= failed)
            return true;
        }
    return false;
  }

  // Changes one voxel of c (with a detour or not) so that c goes; an
  // attempt that failed is tried again only once something near changed.
  bool change_a_voxel(Simplified_voxels& r, std::uint64_t c, bool detour)
  {
    Flat_hash_map<std::uint32_t>& failed = detour ? failed_detour_ : failed_plain_;
    const std::uint32_t* before = failed.find(c);
    if(before && !changed_near(c, *before))
      return false;
    journal_.clear(); // nothing before this can be undone
    for(std::uint64_t v : voxels_to_change(c, r))
      if(detour ? change_with_detour(r, v, stuck_state()) : change_voxel(r, v, stuck_state())) {
        for(const auto& j : journal_)
          note_change(j.first);
        ++r.voxels_settled;
        return true;
      }
    failed[c] = pass_; // changes anywhere in this pass count, even those before it
    return false;
  }

  // For each extra cell left, its first voxel to change: the voxels whose
  // change the settling could not make simple.
  void note_stuck(const Simplified_voxels& r, const std::vector<std::uint64_t>& pending)
  {
    for(std::uint64_t c : pending) {
      if(in_doubled(c) == implied(c, r))
        continue;
      const std::vector<std::uint64_t> v = voxels_to_change(c, r);
      if(!v.empty())
        stuck_.push_back(input_voxel(v.front()));
    }
    std::sort(stuck_.begin(), stuck_.end());
    stuck_.erase(std::unique(stuck_.begin(), stuck_.end()), stuck_.end());
  }

  // Settles every extra cell (see the top of this file): simple flips
  // first; where none is left, a voxel changed for each extra cell left;
  // where no voxel can change as it is, with a detour (dearer, so only
  // then); until none is left, or no change is possible.
  bool settle(Simplified_voxels& r, std::vector<std::uint64_t> pending)
  {
    for(bool detour = false;; ++pass_) {
      flip_simple_cells(r, pending);
      if(pending.empty())
        return true;
      bool changed = false;
      for(std::uint64_t c : pending)
        if(in_doubled(c) != implied(c, r) && change_a_voxel(r, c, detour))
          changed = true;
      if(!changed && detour) {
        note_stuck(r, pending);
        return false;
      }
      detour = !changed;
    }
  }

  // The fallback: a voxel per cell; the box of the input's cells (the
  // voxels' vertices with 6, their closed cubes with 26) unless S' reaches
  // the padding.
  void doubled_grid(Simplified_voxels& r) const
  {
    const bool whole = reaches_padding_;
    const auto& m = K_.khalimsky_sizes();
    const std::uint64_t lo = whole ? 0 : 2;
    r.grid = Simplified_voxels::Grid::doubled;
    r.origin_offset = (whole ? -1.0 : 0.0) - 0.5 * double(odd_);
    for(int a = 0; a < 3; ++a)
      r.size[std::size_t(a)] = whole ? m[std::size_t(a)] : 2 * n_[std::size_t(a)] - 1 + 2 * odd_;
    r.inside.assign(std::size_t(r.size[0] * r.size[1] * r.size[2]), 0);
    std::size_t v = 0;
    for(std::uint64_t z = 0; z < r.size[2]; ++z)
      for(std::uint64_t y = 0; y < r.size[1]; ++y)
        for(std::uint64_t x = 0; x < r.size[0]; ++x, ++v)
          r.inside[v] = in_result(K_.cell({{x + lo, y + lo, z + lo}})) ? 1 : 0;
  }

  // The changes against the input shape (on the doubled grid, a cell was in
  // it when the input's voxels stood for it).
  void record_changes(Simplified_voxels& r) const
  {
    const std::uint64_t lo = r.origin_offset < -0.75 ? 0 : 2;
    const auto input_inside = [&](std::uint64_t v) { return f(v) < 0; };
    count_voxel_changes(r, [&](std::uint64_t x, std::uint64_t y, std::uint64_t z) {
      return r.grid == Simplified_voxels::Grid::input ? input_inside(voxel_cell(x, y, z))
                                                      : implied_by(K_.cell({{x + lo, y + lo, z + lo}}), input_inside);
    });
  }

  // Counts the voxels' Betti numbers (under the run's connectivity on the
  // input grid, 6 on the doubled one); on a match, records the changes.
  bool accept(Simplified_voxels& r, const std::string& attempt) const
  {
    const int connectivity = r.grid == Simplified_voxels::Grid::input && odd_ ? 26 : 6;
    r.betti = voxel_betti_numbers(r.inside, r.size, connectivity);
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
  const std::vector<std::uint8_t>& protected_voxels_; // nonzero: may not change (empty: none)
  const std::uint64_t odd_;                            // 1 with 26-connectivity: the voxels are the cubes
  std::array<std::uint64_t, 3> padded_;                // padded voxels per axis
  std::array<std::uint64_t, 3> n_;                     // input voxels per axis
  bool reaches_padding_ = false;                       // S' has a padding voxel (set by operator())
  std::vector<std::uint8_t> unsettled_;
  std::vector<std::size_t> stuck_; // see stuck_voxels()
  Flat_hash_map<std::uint8_t> overlay_; // doubled voxels changed from S' while settling (1 in, 0 out)
  std::vector<std::pair<std::uint64_t, std::uint8_t>> journal_; // overlay changes with the old states, to undo
  std::uint32_t pass_ = 1;                           // of settle()
  Flat_hash_map<std::uint32_t> block_change_;        // block_of() -> last pass a voxel or cell of it changed
  Flat_hash_map<std::uint32_t> failed_plain_, failed_detour_; // extra cell -> pass after its attempt failed
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H
