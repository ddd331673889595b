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
#include <CGAL/Topological_simplification/shapes/internal/simple_vertex.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/voxel_betti_numbers.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Steps 1 to 3 (see the top of this file) on the padded grid K of
// dimension D (3 from volume_grid(), or 4): padded voxel x (D coordinates),
// with the value `values[x_0 + X_0 * (x_1 + X_1 * ...)]`, is the cell at
// Khalimsky coordinates 2 x (6) or 2 x + 1 (26); input voxel i is padded
// voxel i + 1.
template <int D, class Index>
class Voxels_of_shape
{
  using Coordinates = std::array<std::uint64_t, std::size_t(D)>;
  using Bits = Neighbourhood_bits<D>;

public:
  Voxels_of_shape(const Cubical_complex<D>& K, const std::vector<double>& values, const Level_set& level_set,
                  const Simplification_result<Index>& s, const std::vector<std::size_t>& betti,
                  const std::vector<std::uint8_t>& protected_voxels)
    : K_(K), values_(values), level_set_(level_set), s_(s), G_(s.filtration), betti_(betti),
      protected_voxels_(protected_voxels), odd_(level_set.connectivity == Connectivity::twenty_six ? 1 : 0)
  {
    const auto& nv = K.vertex_counts();
    for(std::size_t a = 0; a < std::size_t(D); ++a) {
      padded_[a] = nv[a] - odd_;
      n_[a] = padded_[a] - 2;
    }
    // K's ids are linear in the Khalimsky coordinates: an offset is a fixed
    // difference of ids.
    Coordinates one;
    one.fill(1);
    const std::int64_t centre = std::int64_t(K.cell(one));
    for_each_offset<std::size_t(D)>(1, [&](std::size_t k, const std::array<int, std::size_t(D)>& d) {
      Coordinates y;
      for(std::size_t a = 0; a < std::size_t(D); ++a)
        y[a] = std::uint64_t(1 + d[a]);
      around_[k] = std::int64_t(K.cell(y)) - centre;
    });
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
    start_doubled();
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

  // The Betti numbers that the input voxels of the box [lo, hi] (inclusive,
  // on each axis) must have, for the voxels of the box changed and the rest
  // as `voxels` hold them to have S'`s, when the voxels outside the box
  // agree with the doubled voxels being settled (every extra cell left is
  // inside): those of the doubled voxels within the box's cells, where, on
  // the box's border inside the grid (which the cells outside share), a
  // cell is what the box's own voxels stand for. `framed`: with a layer of
  // inside voxels around the box where it is inside the grid (which ties
  // the pieces of the border together, so that the box cannot tie them
  // otherwise than the doubled voxels do). After operator() could not
  // settle. Necessary, not sufficient: the caller counts the whole grid
  // again.
  std::vector<std::size_t> box_betti_numbers(const Coordinates& lo, const Coordinates& hi,
                                             const std::vector<std::uint8_t>& voxels, bool framed) const
  {
    Coordinates flo, fhi, first, size, inner_lo, inner_hi; // the framed box, its cells, the cells of the doubled voxels
    for(std::size_t a = 0; a < std::size_t(D); ++a) {
      flo[a] = lo[a] - (framed && lo[a] > 0 ? 1 : 0);
      fhi[a] = hi[a] + (framed && hi[a] + 1 < n_[a] ? 1 : 0);
      first[a] = 2 * (flo[a] + 1);
      size[a] = 2 * (fhi[a] - flo[a]) + 1 + 2 * odd_;
      inner_lo[a] = lo[a] > 0 ? 2 * (lo[a] + 1) + 1 : 0;
      inner_hi[a] = hi[a] + 1 < n_[a] ? 2 * (hi[a] + 1) + 2 * odd_ - 1 : K_.khalimsky_sizes()[a];
    }
    // Whether voxel cell v is inside: the box's from `voxels`, the frame's all.
    const auto voxel_in = [&](std::uint64_t v) {
      const auto x = K_.coordinates(v);
      std::uint64_t q = 0;
      bool in_box = true;
      for(std::size_t a = std::size_t(D); a-- > 0;) {
        const std::uint64_t c = (x[a] - odd_) / 2 - 1; // input coordinate (wraps below 0)
        if(c < flo[a] || c > fhi[a])
          return false;
        in_box = in_box && c >= lo[a] && c <= hi[a];
        q = q * n_[a] + c;
      }
      return !in_box || voxels[std::size_t(q)] != 0;
    };
    std::vector<std::uint8_t> cells;
    cells.reserve(std::size_t(std::accumulate(size.begin(), size.end(), std::uint64_t(1), std::multiplies<>())));
    for_each_grid_point(size, [&](const Coordinates& y) {
      const Coordinates x = shifted(y, first);
      bool outer = false; // on the box's border inside the grid, or beyond
      for(std::size_t a = 0; a < std::size_t(D); ++a)
        outer = outer || x[a] < inner_lo[a] || x[a] > inner_hi[a];
      const std::uint64_t c = K_.cell(x);
      if(!outer) {
        cells.push_back(in_doubled(c) ? 1 : 0);
        return;
      }
      bool all = true, some = false;
      for_each_voxel_of(c, [&](std::uint64_t v) {
        const bool in = voxel_in(v);
        all = all && in;
        some = some || in;
      });
      cells.push_back((odd_ ? some : all) ? 1 : 0);
    });
    return voxel_grid_betti_numbers<D>(cells, size, false);
  }

private:
  static constexpr std::size_t no_voxel = std::numeric_limits<std::size_t>::max();
  static constexpr int block_bits = 64 / D; // per axis in block_of()

  // f (value - iso, or iso - value) of voxel cell c: negative inside.
  double f(std::uint64_t c) const
  {
    const auto x = K_.coordinates(c);
    std::uint64_t i = 0;
    for(std::size_t a = std::size_t(D); a-- > 0;)
      i = i * padded_[a] + (x[a] - odd_) / 2;
    return level_set_.signed_value(values_[std::size_t(i)]);
  }
  bool in_result(std::uint64_t c) const { return G_.is_negative(std::size_t(c)); }

  // The cell of input voxel i, and the input voxel (index into
  // Simplified_voxels::inside) of voxel cell c, or no_voxel for the padding.
  std::uint64_t voxel_cell(const Coordinates& i) const
  {
    Coordinates x;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      x[a] = 2 * (i[a] + 1) + odd_;
    return K_.cell(x);
  }
  std::size_t input_voxel(std::uint64_t c) const
  {
    const auto x = K_.coordinates(c);
    std::uint64_t v = 0;
    for(std::size_t a = std::size_t(D); a-- > 0;) {
      const std::uint64_t q = (x[a] - odd_) / 2;
      if(q < 1 || q > n_[a])
        return no_voxel;
      v = v * n_[a] + (q - 1);
    }
    return std::size_t(v);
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
    for_each_voxel_cell_of(K_.coordinates(c), K_.khalimsky_sizes(), odd_, [&](const Coordinates& w) { fn(K_.cell(w)); });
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

  // A padding voxel in S' (the shape reached beyond the volume's border):
  // every row along axis 0 on the border of the other axes, the two ends of
  // the others.
  bool touches_padding() const
  {
    Coordinates rows = padded_;
    rows[0] = 1;
    bool found = false;
    for_each_grid_point(rows, [&](const Coordinates& row) {
      bool side = false;
      for(std::size_t a = 1; a < std::size_t(D); ++a)
        side = side || row[a] == 0 || row[a] + 1 == padded_[a];
      const std::uint64_t step = side ? 1 : padded_[0] - 1;
      Coordinates x;
      for(std::size_t a = 1; a < std::size_t(D); ++a)
        x[a] = 2 * row[a] + odd_;
      for(std::uint64_t i = 0; i < padded_[0] && !found; i += step) {
        x[0] = 2 * i + odd_;
        found = in_result(K_.cell(x));
      }
    });
    return found;
  }

  // Step 1: the voxels whose cell is in S'.
  void input_grid(Simplified_voxels& r) const
  {
    r.grid = Simplified_voxels::Grid::input;
    r.dimension = D;
    for(std::size_t a = 0; a < 4; ++a)
      r.size[a] = a < std::size_t(D) ? n_[a] : 1;
    r.origin_offset = 0;
    r.inside.clear();
    r.inside.reserve(std::size_t(r.number_of_voxels()));
    for_each_grid_point(n_, [&](const Coordinates& i) { r.inside.push_back(in_result(voxel_cell(i)) ? 1 : 0); });
  }

  // The cells where S' and what the voxels stand for differ (see the top of
  // this file), sorted by dimension, then id.
  std::vector<std::uint64_t> extra_cells(const Simplified_voxels& r) const
  {
    const auto& thin = odd_ ? s_.filled_cells : s_.cut_cells;    // changed cells the voxels may contradict
    const auto& voxels = odd_ ? s_.cut_cells : s_.filled_cells;  // changed voxels, whose cells may then differ
    const int voxel_dimension = odd_ ? D : 0;
    std::vector<std::uint64_t> candidates;
    for(const auto& c : thin)
      candidates.push_back(std::uint64_t(c.cell));
    for(const auto& c : voxels)
      if(K_.cell_dimension(std::uint64_t(c.cell)) == voxel_dimension)
        for_each_around(std::uint64_t(c.cell), [&](std::size_t, std::uint64_t d) { candidates.push_back(d); });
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

  // f(k, cell) for the cells at Khalimsky offsets in {-1, 0, 1}^D from c
  // that are in the grid, k the offset's neighbourhood bit: around a voxel
  // cell, the cells its change affects (the cells on a vertex, the faces of
  // a cube).
  template <class F>
  void for_each_around(std::uint64_t c, F&& f) const
  {
    const auto x = K_.coordinates(c);
    const auto& m = K_.khalimsky_sizes();
    bool inner = true;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      inner = inner && x[a] >= 1 && x[a] + 1 < m[a];
    if(inner) { // the usual case, without coordinates per neighbour
      for(std::size_t k = 0; k < around_.size(); ++k)
        f(k, std::uint64_t(std::int64_t(c) + around_[k]));
      return;
    }
    for_each_offset<std::size_t(D)>(1, [&](std::size_t k, const std::array<int, std::size_t(D)>& d) {
      Coordinates y;
      for(std::size_t a = 0; a < std::size_t(D); ++a) {
        const std::int64_t t = std::int64_t(x[a]) + d[a];
        if(t < 0 || t >= std::int64_t(m[a]))
          return;
        y[a] = std::uint64_t(t);
      }
      f(k, K_.cell(y));
    });
  }

  // The doubled voxels to settle: S' (one bit per cell of K; dense, since
  // the settling reads 3^D of them per test, and a hash probe for each was
  // most of its time).
  void start_doubled()
  {
    doubled_.assign(std::size_t(K_.number_of_cells() / 64 + 1), 0);
    for(std::size_t p = 0; p < G_.number_of_negative_cells(); ++p)
      put_doubled(std::uint64_t(G_.cell(p)), true);
  }
  void put_doubled(std::uint64_t c, bool in)
  {
    const std::uint64_t bit = std::uint64_t(1) << (c & 63);
    std::uint64_t& w = doubled_[std::size_t(c >> 6)];
    w = in ? w | bit : w & ~bit;
  }

  // Membership of cell c in the doubled voxels being settled.
  bool in_doubled(std::uint64_t c) const { return (doubled_[std::size_t(c >> 6)] >> (c & 63)) & 1; }

  // The 3^D doubled voxels around cell c (beyond the grid: background).
  typename Bits::type neighbourhood(std::uint64_t c) const
  {
    typename Bits::type bits{};
    for_each_around(c, [&](std::size_t k, std::uint64_t d) {
      if(in_doubled(d))
        Bits::set(bits, k);
    });
    return bits;
  }
  bool is_simple(std::uint64_t c) const { return is_simple_neighbourhood<D>(neighbourhood(c)); }

  // Sets the doubled voxel c, noting its old state in the journal.
  void set_doubled(std::uint64_t c, bool in)
  {
    journal_.emplace_back(c, std::uint8_t(in_doubled(c) ? 1 : 0));
    put_doubled(c, in);
  }

  // Undoes the journal back to `mark` entries.
  void roll_back(std::size_t mark)
  {
    for(; journal_.size() > mark; journal_.pop_back())
      put_doubled(journal_.back().first, journal_.back().second != 0);
  }

  // Flips the doubled voxels of `cells` to `in`, one simple voxel at a time
  // in passes until none is left or none is simple; true when none is left.
  bool flip_simply(std::vector<std::uint64_t>& cells, bool in)
  {
    for(bool progress = true; !cells.empty() && progress;) {
      progress = false;
      for(std::size_t i = 0; i < cells.size();) {
        if(is_simple(cells[i])) {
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
    for_each_around(v, [&](std::size_t, std::uint64_t c) {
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
  // of v's full neighbourhood (26 in 3D) first change the other way, one at
  // a time with their cells, by simple voxels (those the least changed by
  // it first), until v can change, so that the curve or sheet then runs
  // through them instead. All or nothing; the voxels changed beside v are
  // counted.
  bool change_with_detour(Simplified_voxels& r, std::uint64_t v, std::uint8_t state)
  {
    std::vector<std::pair<double, std::uint64_t>> beside;
    const auto x = K_.coordinates(v);
    for_each_offset<std::size_t(D)>(2, [&](std::size_t, const std::array<int, std::size_t(D)>& d) {
      Coordinates y; // v is an input voxel, so its neighbours are in the padded grid
      for(std::size_t a = 0; a < std::size_t(D); ++a)
        y[a] = std::uint64_t(std::int64_t(x[a]) + d[a]);
      const std::uint64_t w = K_.cell(y);
      if(w != v && may_change(w) && r.inside[input_voxel(w)] == state)
        beside.emplace_back(state ? -f(w) : f(w), w);
    });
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
      if(!is_simple(c)) {
        s = not_simple;
        continue;
      }
      put_doubled(c, want);
      note_change(c);
      s = settled;
      for_each_around(c, [&](std::size_t, std::uint64_t d) {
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

  // The block of 4^D voxels that holds cell c, as one key (block_bits per
  // axis).
  std::uint64_t block_of(std::uint64_t c) const
  {
    const auto x = K_.coordinates(c);
    std::uint64_t key = 0;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      key |= (x[a] >> 3) << (block_bits * int(a));
    return key;
  }
  void note_change(std::uint64_t c) { block_change_[block_of(c)] = pass_; }

  // Whether an attempt on c that failed in pass `failed` could now go
  // otherwise: something changed since within a block of c's (an attempt
  // reaches 3 voxels from c at most).
  bool changed_near(std::uint64_t c, std::uint32_t failed) const
  {
    const std::uint64_t b = block_of(c);
    bool found = false;
    for_each_offset<std::size_t(D)>(1, [&](std::size_t, const std::array<int, std::size_t(D)>& d) {
      std::uint64_t key = b; // wraps harmlessly at 0
      for(std::size_t a = 0; a < std::size_t(D); ++a)
        key += std::uint64_t(std::int64_t(d[a])) << (block_bits * int(a));
      const std::uint32_t* when = block_change_.find(key);
      found = found || (when && *when >= failed);
    });
    return found;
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
    r.dimension = D;
    r.origin_offset = (whole ? -1.0 : 0.0) - 0.5 * double(odd_);
    Coordinates size;
    for(std::size_t a = 0; a < 4; ++a) {
      r.size[a] = a >= std::size_t(D) ? 1 : whole ? m[a] : 2 * n_[a] - 1 + 2 * odd_;
      if(a < std::size_t(D))
        size[a] = r.size[a];
    }
    r.inside.clear();
    r.inside.reserve(std::size_t(r.number_of_voxels()));
    for_each_grid_point(size, [&](const Coordinates& x) { r.inside.push_back(in_result(K_.cell(shifted(x, lo))) ? 1 : 0); });
  }

  static Coordinates shifted(const Coordinates& x, std::uint64_t by)
  {
    Coordinates y;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      y[a] = x[a] + by;
    return y;
  }
  static Coordinates shifted(const Coordinates& x, const Coordinates& by)
  {
    Coordinates y;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      y[a] = x[a] + by[a];
    return y;
  }
  static Coordinates first_axes(const std::array<std::uint64_t, 4>& x)
  {
    Coordinates y;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      y[a] = x[a];
    return y;
  }

  // The changes against the input shape (on the doubled grid, a cell was in
  // it when the input's voxels stood for it).
  void record_changes(Simplified_voxels& r) const
  {
    const std::uint64_t lo = r.origin_offset < -0.75 ? 0 : 2;
    const auto input_inside = [&](std::uint64_t v) { return f(v) < 0; };
    count_voxel_changes(r, [&](const std::array<std::uint64_t, 4>& x) {
      return r.grid == Simplified_voxels::Grid::input ? input_inside(voxel_cell(first_axes(x)))
                                                      : implied_by(K_.cell(shifted(first_axes(x), lo)), input_inside);
    });
  }

  // Counts the voxels' Betti numbers (under the run's connectivity on the
  // input grid, 6 on the doubled one); on a match, records the changes.
  bool accept(Simplified_voxels& r, const std::string& attempt) const
  {
    const bool cubes = r.grid == Simplified_voxels::Grid::input && odd_;
    r.betti = voxel_grid_betti_numbers<D>(r.inside, first_axes(r.size), cubes);
    r.matches = betti_.size() == std::size_t(D) && std::equal(betti_.begin(), betti_.end(), r.betti.begin());
    r.attempts.push_back(attempt + ": " + betti_text(r.betti) + (r.matches ? "" : ", no match"));
    if(r.matches || r.grid == Simplified_voxels::Grid::doubled)
      record_changes(r);
    return r.matches;
  }

  const Cubical_complex<D>& K_;
  const std::vector<double>& values_;
  const Level_set& level_set_;
  const Simplification_result<Index>& s_;
  const Filtration<Index>& G_;
  const std::vector<std::size_t>& betti_;
  const std::vector<std::uint8_t>& protected_voxels_; // nonzero: may not change (empty: none)
  const std::uint64_t odd_;                            // 1 with 26-connectivity: the voxels are the cubes
  Coordinates padded_;                                 // padded voxels per axis
  Coordinates n_;                                      // input voxels per axis
  bool reaches_padding_ = false;                       // S' has a padding voxel (set by operator())
  std::vector<std::uint8_t> unsettled_;
  std::vector<std::size_t> stuck_; // see stuck_voxels()
  std::array<std::int64_t, power_of_3(D)> around_;   // id offsets of the 3^D cells around a cell, as for_each_offset()
  std::vector<std::uint64_t> doubled_;               // the doubled voxels being settled (start_doubled())
  std::vector<std::pair<std::uint64_t, std::uint8_t>> journal_; // their changes with the old states, to undo
  std::uint32_t pass_ = 1;                           // of settle()
  Flat_hash_map<std::uint32_t> block_change_;        // block_of() -> last pass a voxel or cell of it changed
  Flat_hash_map<std::uint32_t> failed_plain_, failed_detour_; // extra cell -> pass after its attempt failed
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXELS_OF_SHAPE_H
