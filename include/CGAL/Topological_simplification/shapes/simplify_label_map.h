// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Every chosen label of a label map simplified in turn, each on its own
// bounding box plus a margin, with the signed distance filtration of its
// voxels and every other label's voxels protected: a fill takes only
// background voxels and a cut gives voxels to the background, so no two
// labels ever overlap. Each label's voxels are verified on its box, which
// holds all of them, so the count is that of the whole map.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFY_LABEL_MAP_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFY_LABEL_MAP_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// What `simplify_label_map()` does.
struct Label_map_simplification_options
{
  /// The labels to simplify, each with its target, in this order (a label
  /// simplified later sees the earlier ones' results).
  std::vector<std::pair<long long, Target>> labels;
  /// Voxels added around each label's bounding box (clipped to the map):
  /// fills can only use the background inside the box and margin.
  std::uint64_t margin = 3;
  Connectivity connectivity = Connectivity::six; ///< of each label's voxels
  Measure_kind measure = Measure_kind::time;     ///< cost of cuts and fills
  std::size_t max_iterations = 1000;             ///< of Algorithm 1, per label
  bool protect_other_labels = true;              ///< fills take background voxels only
  /// Voxels of the map that no label may change (nonzero), x fastest (empty: none).
  std::vector<std::uint8_t> protected_voxels;
  /// Called with a line of progress per phase and label.
  std::function<void(const std::string&)> progress;
  /// The most memory one label's run may add (see `Shape_simplification_options::max_memory_bytes`).
  std::uint64_t max_memory_bytes = 0;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// One label's part of `simplify_label_map()`.
struct Label_simplification
{
  long long label = 0;                               ///< the label
  std::array<std::uint64_t, 3> box_first{{0, 0, 0}}; ///< first voxel of the region worked on
  std::array<std::uint64_t, 3> box_size{{0, 0, 0}};  ///< its size in voxels
  /// The run on that region (voxels on its grid, no mesh).
  Volume_simplification_result result;
  bool written = false; ///< the changes are in the map (voxels on the input grid and verified)
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `simplify_label_map()` returns.
struct Label_map_simplification_result
{
  Scalar_volume labels;                  ///< the simplified label map (same grid, frame and type)
  std::vector<Label_simplification> per_label; ///< in the order of the options
  /// Every label reached its target and was written verified.
  bool success() const
  {
    for(const auto& l : per_label)
      if(!l.written || !l.result.success())
        return false;
    return true;
  }
};

namespace internal {

// The steps for one label: its box, the region cut out of the current map,
// the run, and the changes written back.
class Label_map_simplifier
{
public:
  Label_map_simplifier(const Label_map_simplification_options& options, Scalar_volume& map)
    : opt_(options), map_(map)
  {
    bounding_boxes();
  }

  Label_simplification operator()(long long label, const Target& target)
  {
    Label_simplification out;
    out.label = label;
    if(!box_with_margin(label, out))
      throw Invalid_input("simplify_label_map: label " + std::to_string(label) + " has no voxel");
    const Scalar_volume region = cut_out(out);
    out.result = simplify_volume(label_distance_field(region, label), Level_set{0, Inside::below, opt_.connectivity},
                                 options(region, out, label, target));
    out.written = out.result.voxels.grid == Simplified_voxels::Grid::input && out.result.voxels.matches;
    if(out.written)
      write_back(out);
    return out;
  }

private:
  std::size_t at(std::uint64_t i, std::uint64_t j, std::uint64_t k) const { return map_.index(i, j, k); }

  // The box of every label asked for, in one pass. A label's voxels do not
  // change before its turn: the others' fills take background voxels only,
  // their cuts give voxels to the background.
  void bounding_boxes()
  {
    for(const auto& lt : opt_.labels)
      boxes_.emplace(lt.first, Box{map_.size, {{0, 0, 0}}, false});
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < map_.size[2]; ++k)
      for(std::uint64_t j = 0; j < map_.size[1]; ++j)
        for(std::uint64_t i = 0; i < map_.size[0]; ++i, ++v) {
          if(map_.values[v] == 0)
            continue;
          const auto it = boxes_.find((long long)(map_.values[v]));
          if(it == boxes_.end())
            continue;
          const std::uint64_t p[3] = {i, j, k};
          for(std::size_t a = 0; a < 3; ++a) {
            it->second.lo[a] = std::min(it->second.lo[a], p[a]);
            it->second.hi[a] = std::max(it->second.hi[a], p[a]);
          }
          it->second.any = true;
        }
  }

  // The label's box plus the margin, clipped to the map.
  bool box_with_margin(long long label, Label_simplification& out) const
  {
    const Box& b = boxes_.at(label);
    for(std::size_t a = 0; a < 3; ++a) {
      out.box_first[a] = b.lo[a] > opt_.margin ? b.lo[a] - opt_.margin : 0;
      out.box_size[a] = std::min(map_.size[a] - 1, b.hi[a] + opt_.margin) - out.box_first[a] + 1;
    }
    return b.any;
  }

  // The region of the current map, in the map's frame.
  Scalar_volume cut_out(const Label_simplification& out) const
  {
    Scalar_volume r;
    r.dimension = 3;
    r.size = out.box_size;
    r.spacing = map_.spacing;
    r.direction = map_.direction;
    r.source_type = map_.source_type;
    std::array<double, 3> shift;
    for(std::size_t a = 0; a < 3; ++a)
      shift[a] = double(out.box_first[a]) * map_.spacing[a];
    r.origin = map_.world_point({{map_.origin[0] + shift[0], map_.origin[1] + shift[1], map_.origin[2] + shift[2]}});
    r.values.resize(std::size_t(r.size[0] * r.size[1] * r.size[2]));
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < r.size[2]; ++k)
      for(std::uint64_t j = 0; j < r.size[1]; ++j)
        for(std::uint64_t i = 0; i < r.size[0]; ++i, ++v)
          r.values[v] = map_.values[at(i + out.box_first[0], j + out.box_first[1], k + out.box_first[2])];
    return r;
  }

  Shape_simplification_options options(const Scalar_volume& region, const Label_simplification& box, long long label,
                                       const Target& target) const
  {
    Shape_simplification_options o;
    o.target = target;
    o.measure = opt_.measure;
    o.max_iterations = opt_.max_iterations;
    o.max_memory_bytes = opt_.max_memory_bytes;
    o.contour = false;
    o.voxels = true;
    if(opt_.progress)
      o.progress = [this, label](const std::string& line) { opt_.progress("label " + std::to_string(label) + ": " + line); };
    if(!opt_.protect_other_labels && opt_.protected_voxels.empty())
      return o;
    o.protected_voxels.assign(region.values.size(), 0);
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < box.box_size[2]; ++k)
      for(std::uint64_t j = 0; j < box.box_size[1]; ++j)
        for(std::uint64_t i = 0; i < box.box_size[0]; ++i, ++v) {
          const bool other = opt_.protect_other_labels && region.values[v] != 0 && region.values[v] != double(label);
          const bool asked = !opt_.protected_voxels.empty() &&
                             opt_.protected_voxels[at(i + box.box_first[0], j + box.box_first[1], k + box.box_first[2])];
          o.protected_voxels[v] = other || asked ? 1 : 0;
        }
    return o;
  }

  // Cut voxels go to the background, filled ones to the label.
  void write_back(const Label_simplification& out)
  {
    const std::vector<std::uint8_t>& c = out.result.voxels.changes;
    std::size_t v = 0;
    for(std::uint64_t k = 0; k < out.box_size[2]; ++k)
      for(std::uint64_t j = 0; j < out.box_size[1]; ++j)
        for(std::uint64_t i = 0; i < out.box_size[0]; ++i, ++v)
          if(c[v] != 0)
            map_.values[at(i + out.box_first[0], j + out.box_first[1], k + out.box_first[2])] =
              c[v] == 1 ? 0.0 : double(out.label);
  }

  struct Box
  {
    std::array<std::uint64_t, 3> lo, hi;
    bool any;
  };
  const Label_map_simplification_options& opt_;
  Scalar_volume& map_;
  std::unordered_map<long long, Box> boxes_;
};

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the labels `options.labels` of the 3D label map `labels`
/// (integer values, 0 the background), each towards its target, one after
/// the other. Each label is worked on its bounding box plus
/// `options.margin` voxels, with the signed distance filtration of its
/// voxels (`label_distance_field()`); with `protect_other_labels` the other
/// labels' voxels are protected, so a fill takes only background voxels and a
/// cut gives its voxels to the background. A label's changes are written into
/// the map when its voxels are on the input grid and verified
/// (`Simplified_voxels::matches`); otherwise the label is left as it was and
/// `Label_simplification::written` is false.
///
/// \throws Invalid_input when `labels` is not a 3D label map, a label is
///         not in it, or is 0.
inline Label_map_simplification_result simplify_label_map(const Scalar_volume& labels,
                                                          const Label_map_simplification_options& options)
{
  if(labels.dimension != 3)
    throw Invalid_input("simplify_label_map: a 3D label map is needed");
  if(!options.protected_voxels.empty() && options.protected_voxels.size() != labels.values.size())
    throw Invalid_input("simplify_label_map: protected_voxels has " + std::to_string(options.protected_voxels.size()) +
                        " values for " + std::to_string(labels.values.size()) + " voxels");
  (void)labels_present(labels); // every value an integer label
  Label_map_simplification_result r;
  r.labels = labels;
  internal::Label_map_simplifier step(options, r.labels);
  for(const auto& lt : options.labels) {
    if(lt.first == 0)
      throw Invalid_input("simplify_label_map: label 0 is the background");
    r.per_label.push_back(step(lt.first, lt.second));
  }
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFY_LABEL_MAP_H
