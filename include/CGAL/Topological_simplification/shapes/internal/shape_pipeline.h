// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the shape pipelines (simplify_volume() on grids,
// simplify_tetrahedral_shape() on tetrahedra) share once they have a complex
// and a value per vertex, as named steps: the filtration (Step 1), the
// input's diagram and Betti numbers (from the first iteration of Step 2, so
// that persistence is not computed twice), Step 2, Step 3 through the
// caller's contouring, and the checks of the mesh. Each step is one timed
// phase, reported through the progress callback. Also the phase log that
// simplify_mesh() shares with them, and the choice of measure and of index
// type that every pipeline makes at run time.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SHAPE_PIPELINE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SHAPE_PIPELINE_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/Shape_cells.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/internal/phase_clock.h>
#include <CGAL/Topological_simplification/internal/resident_memory.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/internal/level_set_filtration.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The phases of a pipeline: each end_phase() closes the phase that began
// at the previous one, records it and reports "name: detail (s)".
class Phase_log
{
public:
  Phase_log(std::vector<Pipeline_phase>& phases, const std::function<void(const std::string&)>& progress)
    : phases_(phases), progress_(progress)
  {}

  void end_phase(const std::string& name, const std::string& detail)
  {
    const double s = clock_.lap();
    phases_.push_back({name, s, peak_resident_bytes()});
    if(progress_) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f", s);
      progress_(name + ": " + detail + " (" + buf + " s)");
    }
  }

private:
  std::vector<Pipeline_phase>& phases_;
  const std::function<void(const std::string&)>& progress_;
  Phase_clock clock_;
};

inline std::string betti_text(const std::vector<std::size_t>& b)
{
  std::string s = "(";
  for(std::size_t k = 0; k < b.size(); ++k)
    s += (k ? ", " : "") + std::to_string(b[k]);
  return s + ")";
}

// Shape_simplification_options::custom_measure as a measure of the
// pipeline's index type: 32-bit cell ids are copied to 64-bit ones.
struct Custom_measure
{
  const std::function<double(const Candidate<std::uint64_t>&)>* cost;

  template <class Index>
  double operator()(const Candidate<Index>& c) const
  {
    if constexpr(std::is_same_v<Index, std::uint64_t>) {
      return (*cost)(c);
    } else {
      thread_local std::vector<std::uint64_t> cells;
      cells.assign(c.begin(), c.end());
      const std::uint64_t death = c.death == std::numeric_limits<Index>::max()
                                    ? std::numeric_limits<std::uint64_t>::max()
                                    : std::uint64_t(c.death);
      const Candidate<std::uint64_t> wide{c.kind,        c.dimension,  std::uint64_t(c.birth),
                                          death,         c.birth_time, c.death_time,
                                          cells.data(), cells.data() + cells.size()};
      return (*cost)(wide);
    }
  }
};

// Calls run(measure) with the measure the options name: the custom one
// when set, else the one `measure` names.
template <class Run>
void with_measure(const Shape_simplification_options& options, Run run)
{
  if(options.custom_measure) {
    run(Custom_measure{&options.custom_measure});
    return;
  }
  switch(options.measure) {
  case Measure_kind::size: run(Size_measure()); break;
  case Measure_kind::prefer_cut: run(Prefer_cut_measure()); break;
  case Measure_kind::prefer_fill: run(Prefer_fill_measure()); break;
  default: run(Time_measure());
  }
}

// Calls run(Index()) with the narrowest filtration index type that holds
// `cells` (32 bits when it can: half the memory of the filtration).
template <class Run>
void with_index_type(std::uint64_t cells, Run run)
{
  if(cells < std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
    run(std::uint32_t());
  else
    run(std::uint64_t());
}

// Steps 1 to 3 and the checks on the complex K with one value per vertex
// (Step 3 and the checks in 3D only).
// `contour(shape_cells, contouring_options, f, result, tracks)` extracts the
// mesh into result.mesh, fills result.contouring and, when `tracks` is not
// null, the tracks of its vertices in the mesh's final coordinates (for the
// smoothing), and returns the detail of the "contouring" phase; f is
// value - iso (or iso - value), negative inside.
// `after_step_2(simplification_result)`, when given, sees Step 2's result
// before Step 3 (the volume pipeline makes its voxels from it).
template <class Index, class Complex, class Measure>
class Shape_pipeline
{
public:
  // `log` times the phases from the caller's start (its set-up, such as
  // padding a grid, goes into the first phase, "filtration").
  Shape_pipeline(const Complex& K, const std::vector<double>& values, const Level_set& level_set,
                 const Shape_simplification_options& options, const Measure& measure, Shape_simplification_result& r,
                 Phase_log& log)
    : K_(K), values_(values), level_set_(level_set), opt_(options), measure_(measure), r_(r), log_(log)
  {}

  template <class Contour, class After_step_2 = Ignore>
  void operator()(Contour&& contour, After_step_2 after_step_2 = After_step_2())
  {
    Filtration<Index> F = filtration();
    if(!opt_.simplify) {
      analysis(F);
      return;
    }
    Simplification_result<Index> s = simplification(std::move(F));
    after_step_2(s);
    if(!opt_.contour)
      return;
    // Step 3 reads only the shape's cells and the changed ones: Step 2's
    // filtration (8 to 16 bytes per cell) goes before the mesh is made.
    Contouring_options copt = change_labels(s);
    copt.track_margin = std::size_t(opt_.smoothing.ring) + 1;
    const bool smooth = opt_.smoothing.enabled && !(copt.cut_cells.empty() && copt.filled_cells.empty());
    const Shape_cells shape(s.filtration);
    s = Simplification_result<Index>();
    Contour_tracks tracks;
    contouring(shape, copt, contour, smooth ? &tracks : nullptr);
    if(smooth)
      smoothing(tracks);
    checks();
  }

private:
  // Step 1: the filtration of the values (lower-star, or top-cell for 26-connectivity).
  Filtration<Index> filtration()
  {
    r_.cells = K_.number_of_cells();
    Filtration<Index> F = level_set_filtration<Index>(K_, values_, level_set_);
    log_.end_phase("filtration", std::to_string(r_.cells) + " cells, " + std::to_string(F.number_of_negative_cells()) +
                                   " in the shape");
    return F;
  }

  // The input's diagram and Betti numbers, from a persistence computation
  // (the first iteration's, with generators: the pairs do not depend on them).
  template <class Persistence>
  void record_input(const Persistence& P)
  {
    for(const auto& p : P.pairs())
      if(p.is_essential() || P.death_time(p) > P.birth_time(p))
        r_.input_pairs.emplace_back(p.dimension, P.birth_time(p), P.death_time(p), P.is_active(p));
    r_.input_betti = P.betti_numbers();
    // b0, b1, b2 (b0 to b3 on a 4D grid): b_D of a shape in a box is 0.
    r_.input_betti.resize(std::size_t(std::max(3, int(K_.dimension()))));
    log_.end_phase("persistence", "Betti numbers " + betti_text(r_.input_betti));
  }

  // Without simplification: the input's persistence only.
  void analysis(const Filtration<Index>& F)
  {
    Persistence_options no_generators;
    no_generators.generators = no_generators.cogenerators = false;
    record_input(Persistence<Complex, Index>(K_, F, no_generators));
    r_.betti = r_.input_betti;
    r_.maximal = true;
  }

  // Step 2, which takes the filtration over (it is not needed after).
  Simplification_result<Index> simplification(Filtration<Index>&& F)
  {
    auto np = CGAL::parameters::geometric_measure(measure_)
                .maximum_number_of_iterations(opt_.max_iterations)
                .validate_input_filtration(false)
                .progress_callback([this](const std::string& m) {
                  if(opt_.progress)
                    opt_.progress("  " + m);
                })
                .input_persistence_callback([this](const auto& P) { this->record_input(P); });
    Simplification_result<Index> s =
      opt_.protected_cells
        ? simplify(K_, std::move(F), opt_.target,
                   np.protected_cells([this](std::uint64_t c) { return opt_.protected_cells(c); }))
        : simplify(K_, std::move(F), opt_.target, np);
    r_.target_betti = s.target_betti;
    r_.betti = s.betti;
    r_.maximal = s.maximal;
    r_.reason = s.reason;
    r_.warnings = s.warnings;
    r_.target_clamped = s.target_clamped;
    r_.iterations = s.iterations.size();
    r_.cut_cells = s.cut_cells.size();
    r_.filled_cells = s.filled_cells.size();
    for(const auto& b : s.blocked_pairs) { // an essential class keeps the maximum id as its death cell
      const bool essential = b.death == std::numeric_limits<Index>::max();
      r_.blocked_pairs.push_back({b.dimension, std::uint64_t(b.birth),
                                  essential ? std::numeric_limits<std::uint64_t>::max() : std::uint64_t(b.death),
                                  b.birth_time, b.death_time, b.cut_blocked, b.fill_blocked});
    }
    for(const auto& it : s.iterations)
      r_.iteration_reports.emplace_back(it);
    log_.end_phase("simplification", std::to_string(r_.iterations) + " iteration(s), " + std::to_string(r_.cut_cells) +
                                       " cells cut, " + std::to_string(r_.filled_cells) + " filled, Betti numbers " +
                                       betti_text(r_.betti) + (r_.maximal ? "" : ", NOT maximal: " + r_.reason));
    return s;
  }

  // The changed cells, the label source of Step 3.
  static Contouring_options change_labels(const Simplification_result<Index>& s)
  {
    Contouring_options copt;
    for(const auto& c : s.cut_cells)
      copt.cut_cells.push_back(std::uint64_t(c.cell));
    for(const auto& c : s.filled_cells)
      copt.filled_cells.push_back(std::uint64_t(c.cell));
    return copt;
  }

  // Step 3 on the simplified shape's cells.
  template <class Contour>
  void contouring(const Shape_cells& shape, const Contouring_options& copt, Contour& contour, Contour_tracks* tracks)
  {
    std::vector<double> f(values_.size());
    for(std::size_t v = 0; v < values_.size(); ++v)
      f[v] = level_set_.signed_value(values_[v]);
    const std::string detail = contour(shape, copt, f, r_, tracks);
    r_.contoured = true;
    log_.end_phase("contouring", detail);
  }

  // The cuts and fills faired.
  void smoothing(Contour_tracks& tracks)
  {
    r_.smoothing = smooth_changed_regions(r_.mesh, tracks, opt_.smoothing, &moved_from_);
    tracks = Contour_tracks(); // freed before the checks
    const Smoothing_statistics& s = r_.smoothing;
    std::ostringstream detail;
    detail.precision(3);
    detail << s.moved_vertices << " of " << s.region_vertices << " vertices moved (" << s.rejected_moves
           << " moves undone by the guard)";
    if(opt_.smoothing.measure_roughness) // else the roughness is not measured
      detail << ", changed faces " << s.changed_roughness_before << " -> " << s.changed_roughness_after << " deg";
    log_.end_phase("smoothing", detail.str());
  }

  // The mesh's own checks, and its solid's Betti numbers against the shape's;
  // a smoothed mesh that fails them gets its contoured positions back.
  void checks()
  {
    check_once();
    if(!r_.mesh_matches && !moved_from_.empty()) {
      for(const auto& m : moved_from_)
        r_.mesh.point(m.first) = m.second;
      moved_from_.clear();
      r_.smoothing.reverted = true;
      check_once();
    }
    log_.end_phase("checks", std::string(r_.smoothing.reverted ? "smoothing undone, " : "") +
                               (r_.mesh_matches ? "closed, manifold, outward, no self-intersection, solid Betti numbers match"
                                                : "FAILED: " + r_.mesh_report.to_string()));
  }

  void check_once()
  {
    r_.mesh_report = check_mesh(r_.mesh);
    r_.mesh_matches = r_.mesh_report.betti_valid && r_.betti.size() == 3 &&
                      std::equal(r_.betti.begin(), r_.betti.end(), r_.mesh_report.betti.begin());
  }

  const Complex& K_;
  const std::vector<double>& values_;
  const Level_set& level_set_;
  const Shape_simplification_options& opt_;
  const Measure& measure_;
  Shape_simplification_result& r_;
  Phase_log& log_;
  std::vector<std::pair<Shape_simplification_result::Mesh::Vertex_index, Shape_simplification_result::Point>> moved_from_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SHAPE_PIPELINE_H
