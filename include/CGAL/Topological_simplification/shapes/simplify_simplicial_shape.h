// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline for a tetrahedral shape (a triangulated ball with a
// value per vertex, e.g. from tetrahedralize_mesh()): Step 1 (lower-star
// filtration of value - iso or iso - value), Step 2 (Algorithm 1 towards a
// target) and Step 3 (localized refinement and Marching Tetrahedra), then the
// checks of the mesh, whose solid must have the Betti numbers of the shape
// complex. It takes and returns the same option and result types as
// simplify_volume(), so both pipelines report alike.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/contour_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

template <class Index, class KPoint, class Measure>
void simplify_tetrahedral_impl(const Simplicial_complex<KPoint>& K, const std::vector<double>& values,
                               const Volume_simplification_options& opt, const Measure& measure,
                               Volume_simplification_result& r, Simplicial_contouring_statistics& cstats)
{
  using Clock = std::chrono::steady_clock;
  using Complex = Simplicial_complex<KPoint>;
  auto t0 = Clock::now();
  auto phase = [&](const std::string& name, const std::string& detail) {
    const double s = internal::seconds_since(t0);
    r.phases.push_back({name, s});
    if(opt.progress)
      opt.progress(name + ": " + detail + " (" + std::to_string(s).substr(0, std::to_string(s).find('.') + 3) + " s)");
    t0 = Clock::now();
  };
  // Step 1.
  r.cells = K.number_of_cells();
  const Filtration<Index> F = make_lower_star_filtration<Index>(K, values, opt.iso, opt.inside);
  phase("filtration", std::to_string(r.cells) + " cells, " + std::to_string(F.number_of_negative_cells()) +
                        " in the shape");

  // The input's diagram and Betti numbers.
  {
    const Persistence<Complex, Index> P(K, F, Persistence_options{false, false});
    for(const auto& p : P.pairs())
      if(p.is_essential() || P.death_time(p) > P.birth_time(p))
        r.input_pairs.emplace_back(p.dimension, P.birth_time(p), P.death_time(p), P.is_active(p));
    r.input_betti = P.betti_numbers();
    r.input_betti.resize(3);
    phase("persistence", "Betti numbers (" + std::to_string(r.input_betti[0]) + ", " +
                           std::to_string(r.input_betti[1]) + ", " + std::to_string(r.input_betti[2]) + ")");
  }
  if(!opt.simplify) {
    r.betti = r.input_betti;
    r.maximal = true;
    return;
  }

  // Step 2.
  auto np = CGAL::parameters::geometric_measure(measure)
              .maximum_number_of_iterations(opt.max_iterations)
              .validate_input_filtration(false)
              .progress_callback([&](const std::string& m) {
                if(opt.progress)
                  opt.progress("  " + m);
              });
  const auto s = simplify(K, F, opt.target, np);
  r.target_betti = s.target_betti;
  r.betti = s.betti;
  r.maximal = s.maximal;
  r.reason = s.reason;
  r.warnings = s.warnings;
  r.iterations = s.iterations.size();
  r.cut_cells = s.cut_cells.size();
  r.filled_cells = s.filled_cells.size();
  for(const auto& it : s.iterations) {
    Iteration_report<std::uint64_t> c;
    c.iteration = it.iteration;
    c.active = it.active;
    c.major = it.major;
    c.minor = it.minor;
    c.candidate_cuts = it.candidate_cuts;
    c.candidate_fills = it.candidate_fills;
    c.conflicts = it.conflicts;
    c.selected_cuts = it.selected_cuts;
    c.selected_fills = it.selected_fills;
    c.cells_cut = it.cells_cut;
    c.cells_filled = it.cells_filled;
    c.flow = it.flow;
    c.seconds_persistence = it.seconds_persistence;
    c.seconds_skeletons = it.seconds_skeletons;
    c.seconds_candidates = it.seconds_candidates;
    c.seconds_selection = it.seconds_selection;
    c.seconds_migration = it.seconds_migration;
    r.iteration_reports.push_back(std::move(c));
  }
  phase("simplification", std::to_string(r.iterations) + " iteration(s), " + std::to_string(r.cut_cells) +
                            " cells cut, " + std::to_string(r.filled_cells) + " filled, Betti numbers (" +
                            std::to_string(r.betti[0]) + ", " + std::to_string(r.betti[1]) + ", " +
                            std::to_string(r.betti[2]) + ")" + (r.maximal ? "" : ", NOT maximal: " + r.reason));
  if(!opt.contour)
    return;

  // Step 3 and the checks.
  Contouring_options copt;
  for(const auto& c : s.cut_cells)
    copt.cut_cells.push_back(std::uint64_t(c.cell));
  for(const auto& c : s.filled_cells)
    copt.filled_cells.push_back(std::uint64_t(c.cell));
  std::vector<double> f(values.size());
  for(std::size_t v = 0; v < values.size(); ++v)
    f[v] = opt.inside == Inside::below ? values[v] - opt.iso : opt.iso - values[v];
  cstats = contour_simplicial_shape(K, s.filtration, f, r.mesh, copt);
  r.contouring.cubes_visited = cstats.tetrahedra_visited;
  r.contouring.refined_cubes = cstats.refined_tetrahedra;
  r.contouring.table_cubes = cstats.tetrahedra_visited - cstats.refined_tetrahedra;
  r.contouring.nontrivial_cells = cstats.nontrivial_cells;
  r.contouring.vertices = cstats.vertices;
  r.contouring.faces = cstats.faces;
  r.contouring.rejected_faces = cstats.rejected_faces;
  phase("contouring", std::to_string(cstats.vertices) + " vertices, " + std::to_string(cstats.faces) + " faces, " +
                        std::to_string(cstats.nontrivial_cells) + " nontrivial cells refined");
  r.mesh_report = check_mesh(r.mesh);
  r.mesh_matches = r.mesh_report.betti_valid && r.betti.size() == 3 &&
                   std::equal(r.betti.begin(), r.betti.end(), r.mesh_report.betti.begin());
  phase("checks", r.mesh_matches ? "closed, manifold, outward, no self-intersection, solid Betti numbers match"
                                 : "FAILED: " + r.mesh_report.to_string());
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the topology of the shape {value < iso} (or > iso, see
/// `Volume_simplification_options::inside`) on a tetrahedral complex, e.g.
/// the output of `tetrahedralize_mesh()`, and extracts a closed manifold mesh
/// of the result with `contour_simplicial_shape()`, checked with
/// `check_mesh()`. The options and the result are those of
/// `simplify_volume()`, shared by both pipelines: `grid` stays zero, and the
/// cube counts of `Volume_simplification_result::contouring` hold the
/// tetrahedron counts (`cubes_visited`: tetrahedra with an inside vertex,
/// `refined_cubes`: refined tetrahedra, `table_cubes`: the others).
///
/// \param K a triangulated 3-ball (pure, every triangle in one or two tetrahedra)
/// \param values one value per vertex of `K`
/// \param options iso value and side, target, measure, iterations, phases
/// \param contouring_statistics when not null, receives the detailed counts of the contouring
/// \throws Invalid_input when `K` is not 3D, the number of values is not
///         the number of vertices, a value or the iso value is not finite, or
///         `K` is not a triangulated 3-ball as the contouring requires.
template <class KPoint>
Volume_simplification_result simplify_tetrahedral_shape(const Simplicial_complex<KPoint>& K,
                                                        const std::vector<double>& values,
                                                        const Volume_simplification_options& options,
                                                        Simplicial_contouring_statistics* contouring_statistics = nullptr)
{
  const std::string who = "simplify_tetrahedral_shape: ";
  if(K.dimension() != 3)
    throw Invalid_input(who + "a 3D complex is needed (this one has dimension " + std::to_string(K.dimension()) + ")");
  if(std::uint64_t(values.size()) != std::uint64_t(K.number_of_vertices()))
    throw Invalid_input(who + std::to_string(values.size()) + " values for " + std::to_string(K.number_of_vertices()) +
                        " vertices");
  for(std::size_t v = 0; v < values.size(); ++v)
    if(!std::isfinite(values[v]))
      throw Invalid_input(who + "the value of vertex " + std::to_string(v) + " is not finite");
  if(!std::isfinite(options.iso))
    throw Invalid_input(who + "the iso value is not finite");
  Volume_simplification_result r;
  Simplicial_contouring_statistics cstats;
  auto run = [&](auto index_tag) {
    using Index = decltype(index_tag);
    switch(options.measure) {
    case Measure_kind::size: internal::simplify_tetrahedral_impl<Index>(K, values, options, Size_measure(), r, cstats); break;
    case Measure_kind::prefer_cut:
      internal::simplify_tetrahedral_impl<Index>(K, values, options, Prefer_cut_measure(), r, cstats);
      break;
    case Measure_kind::prefer_fill:
      internal::simplify_tetrahedral_impl<Index>(K, values, options, Prefer_fill_measure(), r, cstats);
      break;
    default: internal::simplify_tetrahedral_impl<Index>(K, values, options, Time_measure(), r, cstats);
    }
  };
  if(std::uint64_t(K.number_of_cells()) < std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
    run(std::uint32_t());
  else
    run(std::uint64_t());
  if(contouring_statistics)
    *contouring_statistics = cstats;
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H
