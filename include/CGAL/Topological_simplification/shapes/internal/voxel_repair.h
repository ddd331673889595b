// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The repair rounds of simplify_volume()'s voxels. When S' cannot be written
// on the input grid (Voxels_of_shape left an extra cell unsettled), its
// unsettled voxels, with the stuck ones changed, are simplified again to
// S'`s Betti numbers with their own distance filtration:
//  1. first in boxes around the stuck voxels, each on its own with its outer
//     layer frozen, to the Betti numbers the settled doubled voxels have
//     there, with the distance field, or routed around the voxels that may
//     not change; then the whole grid is counted again (repair_in_boxes());
//  2. if a box misses or the whole does not match, on the whole grid
//     (repair_on_input_grid()).
// Each is a run of the pipeline (run_simplify_volume(), declared here,
// defined in simplify_volume.h), whose voxels may need rounds of their own,
// at most `rounds` deep.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXEL_REPAIR_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXEL_REPAIR_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/Simplified_voxels.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/voxel_betti_numbers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// What a repair run keeps beyond the user's protected voxels.
struct Repair_constraints
{
  bool padding = false; // the padding's cells: no fill beyond the volume's border
  // Voxels that may not change, whose cells may unless all their voxels are
  // frozen or padding: a box's outer layer, whose cells on the box's border
  // the voxels outside share, while those between it and the inside are free.
  std::vector<std::uint8_t> frozen;

  bool any() const { return padding || !frozen.empty(); }
};

// Voxels around a stuck voxel that repair_in_boxes() may change.
constexpr std::uint64_t repair_box_margin = 8;

template <int D>
Volume_simplification_result run_simplify_volume(const Volume_view& volume, const Level_set& level_set,
                                                 const Shape_simplification_options& options, int repair_rounds,
                                                 const Repair_constraints& keep);

// The cells of K with a vertex in the padding (Khalimsky coordinate 0 or
// the last on some axis).
template <int D>
void protect_padding_cells(const Cubical_complex<D>& K, std::vector<bool>& cells)
{
  const auto& m = K.khalimsky_sizes();
  std::size_t c = 0;
  for_each_grid_point(m, [&](const std::array<std::uint64_t, std::size_t(D)>& x) {
    bool padding = false;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      padding = padding || x[a] <= 1 || x[a] + 2 >= m[a];
    if(padding)
      cells[c] = true;
    ++c;
  });
}

// The cells of K whose voxels (vertices with 6-connectivity, cubes on it
// with 26) are all frozen or padding, one of them frozen.
template <int D>
void protect_frozen_cells(const Volume_view& volume, const Level_set& level_set, const Cubical_complex<D>& K,
                          const std::vector<std::uint8_t>& frozen, std::vector<bool>& cells)
{
  const std::uint64_t odd = level_set.connectivity == Connectivity::twenty_six ? 1 : 0;
  const auto& m = K.khalimsky_sizes();
  std::size_t c = 0;
  for_each_grid_point(m, [&](const std::array<std::uint64_t, std::size_t(D)>& x) {
    bool all = true, some = false;
    for_each_voxel_cell_of(x, m, odd, [&](const std::array<std::uint64_t, std::size_t(D)>& w) {
      std::uint64_t v = 0;
      for(std::size_t a = std::size_t(D); a-- > 0;) {
        const std::uint64_t q = (w[a] - odd) / 2; // padded voxel coordinate
        if(q < 1 || q > volume.size[a])
          return; // padding
        v = v * volume.size[a] + (q - 1);
      }
      const bool f = frozen[std::size_t(v)] != 0;
      all = all && f;
      some = some || f;
    });
    if(all && some)
      cells[c] = true;
    ++c;
  });
}

// The voxels that may not change: protected or frozen (either may be empty).
inline std::vector<std::uint8_t> unchangeable_voxels(const std::vector<std::uint8_t>& protected_voxels,
                                                     const std::vector<std::uint8_t>& frozen)
{
  if(frozen.empty() || protected_voxels.empty())
    return frozen.empty() ? protected_voxels : frozen;
  std::vector<std::uint8_t> v(frozen.size());
  for(std::size_t i = 0; i < v.size(); ++i)
    v[i] = protected_voxels[i] || frozen[i] ? 1 : 0;
  return v;
}

// Puts the voxels that may not change beyond every other distance: inside
// ones deepest, outside ones farthest, so that persistence pairs each
// feature with the cheapest cut or fill that avoids them, where one exists
// (with the distance alone, a stuck voxel is often the cheapest join of
// the piece it cut off, and the pair is blocked). Only where that happened:
// repairs on the steep field settle on the input grid less often.
inline void route_around(const std::vector<std::uint8_t>& unchangeable, const std::vector<std::uint8_t>& mask,
                         std::vector<double>& distance)
{
  if(unchangeable.empty())
    return;
  double far = 0;
  for(double d : distance)
    far = std::max(far, std::abs(d));
  far += 1;
  for(std::size_t i = 0; i < distance.size(); ++i)
    if(unchangeable[i])
      distance[i] = mask[i] ? -far : far;
}

// The pipeline on the distance field of `mask` (the grid of `volume`, its
// spacing), towards `target`, with `protect` (nonzero: no cut or fill may
// hold them) and `keep`, without a mesh; with `route`, on a field routed
// around them and the frozen voxels.
template <int D>
Volume_simplification_result simplify_mask_again(const std::vector<std::uint8_t>& mask,
                                                 const std::array<std::uint64_t, 4>& size,
                                                 const std::array<double, 3>& spacing, const Level_set& level_set,
                                                 const Shape_simplification_options& opt, const Target& target,
                                                 std::vector<std::uint8_t> protect, int rounds,
                                                 const Repair_constraints& keep, bool route = false)
{
  Shape_simplification_options o = opt;
  o.protected_voxels = std::move(protect);
  o.target = target;
  o.contour = false;
  o.progress = nullptr;
  Volume_view grid = Volume_view::of(mask.data(), size, D);
  grid.spacing = spacing;
  std::vector<double> distance = distance_values<std::size_t(D)>(grid, mask, "simplify_volume: ", 0);
  if(route)
    route_around(unchangeable_voxels(o.protected_voxels, keep.frozen), mask, distance);
  Volume_view field = Volume_view::of(distance.data(), size, D);
  field.spacing = spacing;
  return run_simplify_volume<D>(field, Level_set{0, Inside::below, level_set.connectivity}, o, rounds, keep);
}

// The unsettled voxels of `rounding` with the stuck ones changed, and the
// stuck ones marked.
template <class Rounding>
void stuck_mask(const Rounding& rounding, std::vector<std::uint8_t>& mask, std::vector<std::uint8_t>& stuck)
{
  mask = rounding.unsettled();
  stuck.assign(mask.size(), 0);
  for(std::size_t v : rounding.stuck_voxels()) {
    mask[v] = rounding.stuck_state();
    stuck[v] = 1;
  }
}

// Puts `voxels` (on the input grid, with S'`s Betti numbers `betti`) into
// r, the changes counted against the input.
inline void accept_repair(const Volume_view& volume, const Level_set& level_set, std::vector<std::uint8_t> voxels,
                          const std::vector<std::size_t>& betti, Volume_simplification_result& r)
{
  r.voxels.grid = Simplified_voxels::Grid::input;
  r.voxels.inside = std::move(voxels);
  r.voxels.betti = betti;
  r.voxels.matches = true;
  count_voxel_changes(r.voxels, [&](const std::array<std::uint64_t, 4>& x) {
    return level_set.contains(volume.value(x[0], x[1], x[2], x[3]));
  });
}

// The repair on the whole grid: the unsettled voxels, with the stuck ones
// changed (one per extra cell left: a vertex taken out with 6-connectivity,
// a cube put in with 26), simplified again to S'`s Betti numbers, with the
// same protection, the stuck voxels protected too (else the cheapest repair
// would be the same cell-thin cut or fill again) and the padding protected
// (so that no fill goes beyond the border); true when its voxels are exact
// on the input grid, which r then holds.
template <int D, class Rounding>
bool repair_on_input_grid(const Volume_view& volume, const Level_set& level_set,
                          const Shape_simplification_options& opt, const Rounding& rounding, int rounds,
                          const Repair_constraints& keep, Volume_simplification_result& r)
{
  std::vector<std::uint8_t> mask, stuck;
  stuck_mask(rounding, mask, stuck);
  std::vector<std::uint8_t> protect = opt.protected_voxels;
  if(protect.empty())
    protect.assign(mask.size(), 0);
  for(std::size_t v : rounding.stuck_voxels())
    protect[v] = 1;
  const Volume_simplification_result again =
    simplify_mask_again<D>(mask, volume.size, volume.spacing, level_set, opt, Target::betti_numbers(r.betti),
                           std::move(protect), rounds - 1, Repair_constraints{true, keep.frozen});
  const Simplified_voxels& w = again.voxels;
  const bool exact = again.maximal && again.betti == r.betti && w.grid == Simplified_voxels::Grid::input && w.matches;
  r.voxels.attempts.push_back("again on the unsettled voxels: " + (w.attempts.empty() ? std::string("no voxels") :
                              w.attempts.back()) + (exact ? "" : ", kept the doubled grid"));
  if(exact)
    accept_repair(volume, level_set, w.inside, w.betti, r);
  return exact;
}

// A box of input voxels: [lo, hi] on each axis.
template <int D>
struct Voxel_box
{
  std::array<std::uint64_t, std::size_t(D)> lo, hi;

  bool overlaps(const Voxel_box& b) const
  {
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      if(hi[a] < b.lo[a] || b.hi[a] < lo[a])
        return false;
    return true;
  }
  void include(const Voxel_box& b)
  {
    for(std::size_t a = 0; a < std::size_t(D); ++a) {
      lo[a] = std::min(lo[a], b.lo[a]);
      hi[a] = std::max(hi[a], b.hi[a]);
    }
  }
  bool contains(const std::array<std::uint64_t, std::size_t(D)>& x) const
  {
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      if(x[a] < lo[a] || x[a] > hi[a])
        return false;
    return true;
  }
  std::array<std::uint64_t, 4> size() const
  {
    std::array<std::uint64_t, 4> s{{1, 1, 1, 1}};
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      s[a] = hi[a] - lo[a] + 1;
    return s;
  }
  std::uint64_t voxels() const
  {
    const auto s = size();
    return s[0] * s[1] * s[2] * s[3];
  }
};

// Box b grown by `margin` voxels on each side, clipped to a grid of n
// voxels per axis.
template <int D>
Voxel_box<D> grown(Voxel_box<D> b, const std::array<std::uint64_t, 4>& n, std::uint64_t margin)
{
  for(std::size_t a = 0; a < std::size_t(D); ++a) {
    b.lo[a] = b.lo[a] < margin ? 0 : b.lo[a] - margin;
    b.hi[a] = std::min(n[a] - 1, b.hi[a] + margin);
  }
  return b;
}

// Boxes of `margin` voxels around the given voxels (indices into a grid of
// n voxels per axis), clipped to the grid, merged until no two overlap.
template <int D>
std::vector<Voxel_box<D>> boxes_around(const std::vector<std::size_t>& voxels, const std::array<std::uint64_t, 4>& n,
                                       std::uint64_t margin)
{
  std::vector<Voxel_box<D>> boxes;
  for(std::size_t v : voxels) {
    Voxel_box<D> b;
    std::uint64_t q = v;
    for(std::size_t a = 0; a < std::size_t(D); ++a) {
      const std::uint64_t x = q % n[a];
      q /= n[a];
      b.lo[a] = x < margin ? 0 : x - margin;
      b.hi[a] = std::min(n[a] - 1, x + margin);
    }
    boxes.push_back(b);
  }
  for(bool merged = true; merged;) { // a few hundred boxes: pairwise
    merged = false;
    for(std::size_t i = 0; i < boxes.size(); ++i)
      for(std::size_t j = i + 1; j < boxes.size();)
        if(boxes[i].overlaps(boxes[j])) {
          boxes[i].include(boxes[j]);
          boxes[j] = boxes.back();
          boxes.pop_back();
          merged = true;
        } else {
          ++j;
        }
  }
  return boxes;
}

// Calls fn(box voxel index, grid voxel index, grid coordinates) for the
// voxels of box b in a grid of n voxels per axis, axis 0 fastest.
template <int D, class F>
void for_each_box_voxel(const Voxel_box<D>& b, const std::array<std::uint64_t, 4>& n, F&& fn)
{
  const auto s = b.size();
  std::array<std::uint64_t, std::size_t(D)> size;
  std::copy(s.begin(), s.begin() + D, size.begin());
  std::size_t k = 0;
  for_each_grid_point(size, [&](const std::array<std::uint64_t, std::size_t(D)>& y) {
    std::array<std::uint64_t, std::size_t(D)> x;
    std::uint64_t v = 0;
    for(std::size_t a = std::size_t(D); a-- > 0;) {
      x[a] = b.lo[a] + y[a];
      v = v * n[a] + x[a];
    }
    fn(k++, std::size_t(v), static_cast<const std::array<std::uint64_t, std::size_t(D)>&>(x));
  });
}

// Whether grid voxel x is on the outer layer of box b where b is inside a
// grid of n voxels per axis, or outside b.
template <int D>
bool on_or_beyond_inner_border(const Voxel_box<D>& b, const std::array<std::uint64_t, 4>& n,
                               const std::array<std::uint64_t, std::size_t(D)>& x)
{
  bool on = false;
  for(std::size_t a = 0; a < std::size_t(D); ++a)
    on = on || (x[a] <= b.lo[a] && b.lo[a] > 0) || (x[a] >= b.hi[a] && b.hi[a] + 1 < n[a]);
  return on;
}

// The repair confined to boxes of `margin` voxels around the stuck voxels:
// each box on its own, its outer layer frozen (and what `keep` froze), to
// the Betti numbers the settled doubled voxels have there
// (Voxels_of_shape::box_betti_numbers()), first with its distance field,
// then routed (route_around()) where that repair was blocked, checked then
// in a box `margin` larger. A box that misses them (there was no room for
// the detour its voxels need) grows by 2 `margin` on each side, taking in
// the boxes it then overlaps, until it would hold a sixteenth of the grid
// or the tries a quarter. Then the whole grid is counted again, since boxes
// that match are necessary for the whole to match, not sufficient. True
// when it matches, and r then holds the voxels. A box costs its size, where
// repair_on_input_grid() costs the volume.
template <int D, class Rounding>
bool repair_in_boxes(const Volume_view& volume, const Level_set& level_set, const Shape_simplification_options& opt,
                     const Rounding& rounding, std::uint64_t margin, int rounds, const Repair_constraints& keep,
                     Volume_simplification_result& r)
{
  std::vector<std::uint8_t> mask, stuck;
  stuck_mask(rounding, mask, stuck);
  const std::array<std::uint64_t, 4> n = volume.size;
  const bool cubes = level_set.connectivity == Connectivity::twenty_six;
  // Box b, or b framed by a layer of inside voxels where it is inside the
  // grid (f), with b's voxels from mask.
  const auto frame_of = [&](const Voxel_box<D>& b, bool framed) {
    Voxel_box<D> f = b;
    for(std::size_t a = 0; a < std::size_t(D) && framed; ++a) {
      f.lo[a] -= b.lo[a] > 0 ? 1 : 0;
      f.hi[a] += b.hi[a] + 1 < n[a] ? 1 : 0;
    }
    return f;
  };
  const auto voxels_of = [&](const Voxel_box<D>& b, const Voxel_box<D>& f) {
    std::vector<std::uint8_t> inside(std::size_t(f.voxels()));
    for_each_box_voxel<D>(f, n, [&](std::size_t k, std::size_t v, const std::array<std::uint64_t, std::size_t(D)>& x) {
      inside[k] = b.contains(x) ? mask[v] : 1;
    });
    return inside;
  };
  // Whether mask has, in box b framed or not, the Betti numbers of the
  // settled doubled voxels there.
  const auto matches_box = [&](const Voxel_box<D>& b, bool framed, const std::vector<std::size_t>& target) {
    const Voxel_box<D> f = frame_of(b, framed);
    std::array<std::uint64_t, std::size_t(D)> size;
    const auto fs = f.size();
    std::copy(fs.begin(), fs.begin() + D, size.begin());
    return voxel_grid_betti_numbers<D>(voxels_of(b, f), size, cubes) == target;
  };
  // The targets of the box being repaired, alone and framed, each counted
  // once (they read only its outer layer, which no try changes).
  std::vector<std::size_t> targets[2];
  const auto target_of = [&](const Voxel_box<D>& b, bool framed) -> const std::vector<std::size_t>& {
    if(targets[framed].empty())
      targets[framed] = rounding.box_betti_numbers(b.lo, b.hi, mask, framed);
    return targets[framed];
  };
  std::size_t routed = 0;  // boxes repaired routed
  std::uint64_t tried = 0; // voxels of the boxes simplified
  // Simplifies box b of mask on its own (framed or not, routed or not) to
  // its Betti numbers; when it reaches them and passes the checks below,
  // puts them into mask.
  const auto repair_box = [&](const Voxel_box<D>& b, bool framed, bool route) {
    const Voxel_box<D> f = frame_of(b, framed);
    tried += f.voxels();
    std::vector<std::uint8_t> protect(std::size_t(f.voxels())), frozen(protect.size());
    for_each_box_voxel<D>(f, n, [&](std::size_t k, std::size_t v, const std::array<std::uint64_t, std::size_t(D)>& x) {
      protect[k] = b.contains(x) && (stuck[v] || (!opt.protected_voxels.empty() && opt.protected_voxels[v])) ? 1 : 0;
      frozen[k] = on_or_beyond_inner_border<D>(b, n, x) || (!keep.frozen.empty() && keep.frozen[v]) ? 1 : 0;
    });
    const std::vector<std::size_t>& target = target_of(b, framed);
    const Volume_simplification_result again =
      simplify_mask_again<D>(voxels_of(b, f), f.size(), volume.spacing, level_set, opt, Target::betti_numbers(target),
                             std::move(protect), rounds - 1, Repair_constraints{true, std::move(frozen)}, route);
    const Simplified_voxels& w = again.voxels;
    if(!again.maximal || again.betti != target || w.grid != Simplified_voxels::Grid::input || !w.matches)
      return false;
    const std::vector<std::uint8_t> before = voxels_of(b, b);
    for_each_box_voxel<D>(f, n, [&](std::size_t k, std::size_t v, const std::array<std::uint64_t, std::size_t(D)>& x) {
      if(b.contains(x))
        mask[v] = w.inside[k];
    });
    // Unframed, the box may have tied the pieces of its border otherwise
    // than S'; routed, its detours may have, just beyond it.
    const Voxel_box<D> around = grown<D>(b, n, margin);
    const auto around_matches = [&](bool fr) {
      return matches_box(around, fr, rounding.box_betti_numbers(around.lo, around.hi, mask, fr));
    };
    if(route ? around_matches(false) && around_matches(true) : framed || matches_box(b, true, target_of(b, true))) {
      routed += route ? 1 : 0;
      return true;
    }
    for_each_box_voxel<D>(b, n, [&](std::size_t k, std::size_t v, const std::array<std::uint64_t, std::size_t(D)>&) {
      mask[v] = before[k];
    });
    return false;
  };
  std::vector<Voxel_box<D>> todo = boxes_around<D>(rounding.stuck_voxels(), n, margin), done;
  const std::string where = "again in " + std::to_string(todo.size()) + " boxes around the stuck voxels";
  std::size_t grown_boxes = 0;
  const std::uint64_t grid_voxels = n[0] * n[1] * n[2] * n[3];
  while(!todo.empty()) {
    Voxel_box<D> b = todo.back();
    todo.pop_back();
    targets[0].clear();
    targets[1].clear();
    // Unframed, a detour can join the pieces of a curve that a stuck voxel
    // broke; framed, that would be a new handle, which no simplification
    // makes. Framed, the box cannot join pieces that the frame joins.
    // Routed, last, when the cheapest repair was blocked.
    if(repair_box(b, false, false) || repair_box(b, true, false) || repair_box(b, false, true) ||
       repair_box(b, true, true)) {
      done.push_back(b);
      continue;
    }
    b = grown<D>(b, n, 2 * margin);
    ++grown_boxes;
    for(std::vector<Voxel_box<D>>* boxes : {&todo, &done})
      for(std::size_t i = 0; i < boxes->size();)
        if(b.overlaps((*boxes)[i])) {
          b.include((*boxes)[i]);
          (*boxes)[i] = boxes->back();
          boxes->pop_back();
        } else {
          ++i;
        }
    // Beyond a sixteenth of the grid per box, or tries on a quarter of it
    // in all, the whole grid is the better bet.
    if(16 * b.voxels() > grid_voxels || 4 * (tried + 4 * b.voxels()) > grid_voxels) {
      r.voxels.attempts.push_back(where + ": a box grew to " + std::to_string(b.voxels()) + " voxels and missed");
      return false;
    }
    todo.push_back(b);
  }
  std::uint64_t box_voxels = 0;
  for(const Voxel_box<D>& b : done)
    box_voxels += b.voxels();
  std::array<std::uint64_t, std::size_t(D)> size;
  std::copy(n.begin(), n.begin() + D, size.begin());
  const std::vector<std::size_t> betti =
    voxel_grid_betti_numbers<D>(mask, size, level_set.connectivity == Connectivity::twenty_six);
  const bool exact = betti == r.betti;
  r.voxels.attempts.push_back(where + " (" + std::to_string(grown_boxes) + " grown, " + std::to_string(routed) +
                              " routed; " + std::to_string(done.size()) + " boxes, " + std::to_string(box_voxels) +
                              " voxels): " + betti_text(betti) + (exact ? "" : ", no match"));
  if(exact)
    accept_repair(volume, level_set, std::move(mask), betti, r);
  return exact;
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_VOXEL_REPAIR_H
