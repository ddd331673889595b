// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the shape pipelines (simplify_volume() on grids,
// simplify_tetrahedral_shape() on tetrahedra) share once they have a complex
// and its lower-star filtration: the input's diagram and Betti numbers (from
// the first iteration of Step 2, so persistence is not computed twice), Step
// 2, Step 3 through the caller's contouring function, the mesh checks, and
// the timed phases reported through the progress callback. The option and
// result types are template parameters (Volume_simplification_options and
// Volume_simplification_result) so that this header does not depend on the
// pipeline headers that define them.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SHAPE_PIPELINE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SHAPE_PIPELINE_H

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/internal/phase_clock.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/contour_cubical_shape.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Wall-clock phases: each call closes the phase that started at the previous
// one, records it and reports "name: detail (s)".
template <class Options, class Result>
class Phase_report
{
public:
  Phase_report(const Options& opt, Result& r) : opt_(opt), r_(r) {}
  void operator()(const std::string& name, const std::string& detail)
  {
    const double s = clock_.seconds();
    r_.phases.push_back({name, s});
    if(opt_.progress) {
      const std::string t = std::to_string(s);
      opt_.progress(name + ": " + detail + " (" + t.substr(0, t.find('.') + 3) + " s)");
    }
    clock_.restart();
  }

private:
  const Options& opt_;
  Result& r_;
  Phase_clock clock_;
};

inline std::string betti_text(const std::vector<std::size_t>& b)
{
  std::string s = "(";
  for(std::size_t k = 0; k < b.size(); ++k)
    s += (k ? ", " : "") + std::to_string(b[k]);
  return s + ")";
}

// Calls run(measure) with the measure `kind` names.
template <class Kind, class Run>
void with_measure(Kind kind, Run run)
{
  switch(kind) {
  case Kind::size: run(Size_measure()); break;
  case Kind::prefer_cut: run(Prefer_cut_measure()); break;
  case Kind::prefer_fill: run(Prefer_fill_measure()); break;
  default: run(Time_measure());
  }
}

// Step 1 (the lower-star filtration of `values`, one per vertex of the 3D
// complex K), Steps 2 and 3 and the checks.
// `contour(filtration, contouring_options, f, result)` extracts the mesh
// into result.mesh, fills result.contouring and returns the detail of the
// "contouring" phase; f is value - iso (or iso - value), negative inside.
template <class Index, class Complex, class Options, class Result, class Measure, class Contour>
void run_shape_pipeline(const Complex& K, const std::vector<double>& values, const Options& opt, const Measure& measure,
                        Result& r, Phase_report<Options, Result>& phase, Contour contour)
{
  r.cells = K.number_of_cells();
  Filtration<Index> F = make_lower_star_filtration<Index>(K, values, opt.iso, opt.inside);
  phase("filtration", std::to_string(r.cells) + " cells, " + std::to_string(F.number_of_negative_cells()) +
                        " in the shape");

  // The input's diagram and Betti numbers, from the persistence that the
  // first iteration of Step 2 computes anyway (with generators; the pairs
  // do not depend on them).
  auto record_input = [&](const auto& P) {
    for(const auto& p : P.pairs())
      if(p.is_essential() || P.death_time(p) > P.birth_time(p))
        r.input_pairs.emplace_back(p.dimension, P.birth_time(p), P.death_time(p), P.is_active(p));
    r.input_betti = P.betti_numbers();
    r.input_betti.resize(3);
    phase("persistence", "Betti numbers " + betti_text(r.input_betti));
  };
  if(!opt.simplify) {
    record_input(Persistence<Complex, Index>(K, F, Persistence_options{false, false}));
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
              })
              .input_persistence_callback(record_input);
  const auto s = simplify(K, std::move(F), opt.target, np); // F is not needed after
  r.target_betti = s.target_betti;
  r.betti = s.betti;
  r.maximal = s.maximal;
  r.reason = s.reason;
  r.warnings = s.warnings;
  r.iterations = s.iterations.size();
  r.cut_cells = s.cut_cells.size();
  r.filled_cells = s.filled_cells.size();
  for(const auto& it : s.iterations)
    r.iteration_reports.emplace_back(it);
  phase("simplification", std::to_string(r.iterations) + " iteration(s), " + std::to_string(r.cut_cells) +
                            " cells cut, " + std::to_string(r.filled_cells) + " filled, Betti numbers " +
                            betti_text(r.betti) + (r.maximal ? "" : ", NOT maximal: " + r.reason));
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
  phase("contouring", contour(s.filtration, copt, f, r));
  r.mesh_report = check_mesh(r.mesh);
  r.mesh_matches = r.mesh_report.betti_valid && r.betti.size() == 3 &&
                   std::equal(r.betti.begin(), r.betti.end(), r.mesh_report.betti.begin());
  phase("checks", r.mesh_matches ? "closed, manifold, outward, no self-intersection, solid Betti numbers match"
                                 : "FAILED: " + r.mesh_report.to_string());
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_SHAPE_PIPELINE_H
