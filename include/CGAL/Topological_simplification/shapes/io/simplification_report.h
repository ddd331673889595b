// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The result of a shape pipeline as JSON: the part of topo_simplify's
// report (`--report`) that describes the run, shared by the tool and the
// Python module (`Result.report`), so both say the same thing in the same
// words. Needs nlohmann-json (Debian `nlohmann-json3-dev`); nothing else in
// the library does.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SIMPLIFICATION_REPORT_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SIMPLIFICATION_REPORT_H

#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/Simplified_voxels.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Per iteration of Algorithm 1: pairs, candidates, selections, cells changed and the seconds of
/// each step.
inline nlohmann::json iteration_reports_json(const Shape_simplification_result& r)
{
  nlohmann::json per_iteration = nlohmann::json::array();
  for(const auto& it : r.iteration_reports)
    per_iteration.push_back({{"iteration", it.iteration},
                             {"active", it.active},
                             {"minor", it.minor},
                             {"candidate_cuts", it.candidate_cuts},
                             {"candidate_fills", it.candidate_fills},
                             {"selected_cuts", it.selected_cuts},
                             {"selected_fills", it.selected_fills},
                             {"cells_cut", it.cells_cut},
                             {"cells_filled", it.cells_filled},
                             {"from_betti_numbers", it.from_betti_numbers},
                             {"partial_skeletons", it.partial_skeletons},
                             {"seconds",
                              {{"persistence", it.seconds_persistence},
                               {"skeletons", it.seconds_skeletons},
                               {"candidates", it.seconds_candidates},
                               {"selection", it.seconds_selection},
                               {"migration", it.seconds_migration},
                               {"betti_check", it.seconds_betti_check}}}});
  return per_iteration;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The checks of the output mesh (`Shape_simplification_result::mesh_report`).
inline nlohmann::json mesh_check_json(const Shape_simplification_result& r)
{
  const auto& m = r.mesh_report;
  return {{"vertices", m.vertices},
          {"faces", m.faces},
          {"closed", m.closed},
          {"manifold", m.edge_manifold && m.vertex_manifold},
          {"oriented_outward", m.oriented_outward},
          {"self_intersections", m.self_intersecting_pairs},
          {"components", m.components},
          {"betti", m.betti},
          {"betti_match_shape", r.mesh_matches},
          {"refined_cells", r.contouring.refined_cells}};
}

/// \ingroup PkgTopologicalSimplificationShapes
/// What the smoothing of Step 3 did (`Shape_simplification_result::smoothing`).
inline nlohmann::json smoothing_json(const Smoothing_statistics& s)
{
  nlohmann::json j = {{"changed_faces", s.changed_faces},
                      {"region_vertices", s.region_vertices},
                      {"movable_vertices", s.movable_vertices},
                      {"moved_vertices", s.moved_vertices},
                      {"moves_undone_by_guard", s.rejected_moves},
                      {"largest_move", s.largest_move},
                      {"undone_after_failed_check", s.reverted},
                      {"moved_vertices_off_their_cell_edges", s.off_track_vertices}};
  if(s.seconds_measuring > 0 || s.changed_roughness_before > 0)
    j["changed_roughness_degrees"] = {{"before", s.changed_roughness_before}, {"after", s.changed_roughness_after}};
  return j;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The simplified shape as voxels: grid, Betti numbers counted on them, voxels changed, and how
/// they were settled.
inline nlohmann::json voxels_json(const Simplified_voxels& w)
{
  return {{"grid", w.grid == Simplified_voxels::Grid::input ? "input" : "doubled"},
          {"size", std::vector<std::uint64_t>(w.size.begin(), w.size.begin() + w.dimension)},
          {"betti", w.betti},
          {"betti_match_shape", w.matches},
          {"voxels_cut", w.voxels_cut},
          {"voxels_filled", w.voxels_filled},
          {"extra_cells", w.extra_cells},
          {"voxels_settled", w.voxels_settled},
          {"voxels_detoured", w.voxels_detoured},
          {"attempts", w.attempts}};
}

/// \ingroup PkgTopologicalSimplificationShapes
/// What failed, one line each: the target not reached, or not reachable as asked (more
/// features asked for than the input has), the mesh or the voxels not verified.
/// Empty for a run that succeeded.
inline std::vector<std::string> failures_of(const Shape_simplification_result& r, bool mesh_expected,
                                            const Simplified_voxels& voxels)
{
  std::vector<std::string> failures;
  if(!r.maximal)
    failures.push_back("target not reached: " + r.reason);
  if(r.target_clamped) // simplification removes features, it cannot add them
    failures.push_back("target not reachable as asked: it asks for more features than the input has" +
                       std::string(r.warnings.empty() ? "" : " (" + r.warnings.front() + ")"));
  if(mesh_expected && !r.mesh_matches)
    failures.push_back("mesh check failed: " + r.mesh_report.to_string());
  if(voxels.grid != Simplified_voxels::Grid::none && !voxels.matches)
    failures.push_back("volume check failed: the written voxels have other Betti numbers (" + voxels.attempts.back() +
                       ")");
  return failures;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The run as topo_simplify's report gives it: `input.betti` and `cells`, `target.betti`,
/// `achieved.betti`, `maximal`, `reason`, `warnings`, `iterations`, `cuts`, `fills`,
/// `iteration_reports`, `mesh` (when contoured), `smoothing` (when it ran), `timings` (the
/// pipeline's phases, seconds).
/// The caller adds what it alone knows (files, the target's rule, reading and writing).
inline nlohmann::json simplification_report(const Shape_simplification_result& r)
{
  nlohmann::json report;
  report["input"] = {{"cells", r.cells}, {"betti", r.input_betti}};
  report["target"] = {{"betti", r.target_betti}};
  report["achieved"] = {{"betti", r.betti}};
  report["maximal"] = r.maximal;
  report["reason"] = r.reason;
  report["warnings"] = r.warnings;
  report["iterations"] = r.iterations;
  report["cuts"] = r.cut_cells;
  report["fills"] = r.filled_cells;
  report["iteration_reports"] = iteration_reports_json(r);
  if(r.contoured)
    report["mesh"] = mesh_check_json(r);
  if(r.smoothing.ran)
    report["smoothing"] = smoothing_json(r.smoothing);
  nlohmann::json timings = nlohmann::json::object();
  for(const auto& ph : r.phases)
    timings[ph.name] = ph.seconds;
  report["timings"] = timings;
  return report;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_IO_SIMPLIFICATION_REPORT_H
