// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Algorithm 1 of the paper on any CellComplex: persistence -> major and minor
// active pairs -> skeletons that protect the (co-)generators of the active
// pairs -> cuts and fills of the minor pairs -> conflict graph -> minimum
// cut -> migration, until no minor pair is left or none has a cut or a fill.
// Later iterations, with few minor pairs left, collapse the skeletons near
// those pairs only (partial collapses, see the parameter partial_skeletons()).
// After a migration, an exact count of the new shape's Betti numbers tells
// whether the target is reached, which spares the paper's last persistence
// computation (it would only confirm that no minor pair is left). The
// persistence lists the active pairs only (all pairs in iteration 1 for an
// input_persistence_callback()), and skips dimension 0 when Proposition 5.1
// says the shape is connected (or empty).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/persistence/internal/shape_betti_numbers.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>
#include <CGAL/Topological_simplification/simplification/Target.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/internal/bipartite_independent_set.h>
#include <CGAL/Topological_simplification/simplification/internal/conflict_graph.h>
#include <CGAL/Topological_simplification/simplification/internal/generating_sets.h>
#include <CGAL/Topological_simplification/simplification/internal/regions.h>
#include <CGAL/Topological_simplification/simplification/internal/skeleton.h>
#include <CGAL/Topological_simplification/simplification/parameters.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// Partial skeletons (see simplify()): at most this many minor pairs, and
// the cells within this many steps (facet or co-facet) of their birth and
// death cells.
constexpr std::size_t partial_skeleton_pairs = 256;
constexpr int partial_skeleton_radius = 32;

inline double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The major pairs of one persistence computation: in the first iteration the
// target decides how many of each dimension's ranked active pairs are kept;
// afterwards they are the same pairs (Proposition 5.1), found by their cells.
template <class Persistence, class Index>
std::vector<bool> choose_major_pairs(const Persistence& P, int n, const Target& target, bool first,
                                     std::vector<std::pair<Index, Index>>& major_cells,
                                     Simplification_result<Index>& result)
{
  const auto& pairs = P.pairs();
  std::vector<bool> major(pairs.size(), false);
  if(first) {
    result.target_betti.assign(std::size_t(n), 0);
    for(int k = 0; k < n; ++k) {
      const auto& active = P.active_pairs(k);
      bool clamped = false;
      const std::size_t keep = target[k].kept(
        active.size(), [&](std::size_t i) { return P.persistence(pairs[active[i]]); }, clamped);
      if(clamped)
        result.warnings.push_back("target b" + std::to_string(k) + " = " + target[k].description() +
                                  " is above the input's " + std::to_string(active.size()) + "; clamped to " +
                                  std::to_string(active.size()));
      result.target_betti[std::size_t(k)] = keep;
      for(std::size_t i = 0; i < keep; ++i) {
        major[active[i]] = true;
        major_cells.emplace_back(pairs[active[i]].birth, pairs[active[i]].death);
      }
    }
    std::sort(major_cells.begin(), major_cells.end());
    return major;
  }
  std::size_t found = 0;
  for(int k = 0; k < n; ++k)
    for(std::size_t i : P.active_pairs(k))
      if(std::binary_search(major_cells.begin(), major_cells.end(), std::make_pair(pairs[i].birth, pairs[i].death))) {
        major[i] = true;
        ++found;
      }
  if(found != major_cells.size())
    result.warnings.push_back("iteration " + std::to_string(result.iterations.size() + 1) + ": " +
                              std::to_string(major_cells.size() - found) + " major pairs changed (Proposition 5.1)");
  return major;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationSimplification
/// Simplifies the filtration `filtration` of `complex` so that its shape
/// {f < 0} keeps exactly the features chosen by `target` (Algorithm 1).
///
/// \param complex a model of `CellComplex` with trivial topology
/// \param filtration a filtration of `complex`; its shape is the set of cells of negative time
/// \param target what to keep in each dimension
/// \param np parameters built with `CGAL::parameters::geometric_measure()`,
///        `maximum_number_of_iterations()`, `iteration_visitor()`, `progress_callback()`,
///        `input_persistence_callback()`, `number_of_threads()`, `partial_skeletons()`.
/// \throws Invalid_input when the filtration is not one of the complex, or
///         the measure returns a negative or non-finite cost.
template <class Complex, class Index, class NP = Simplification_parameters<>>
Simplification_result<Index> simplify(const Complex& complex, const Filtration<Index>& filtration,
                                      const Target& target, const NP& np = NP())
{
  return simplify(complex, Filtration<Index>(filtration), target, np);
}

/// \ingroup PkgTopologicalSimplificationSimplification
/// The same as the overload above, with a filtration that the caller no
/// longer needs: it becomes the result's filtration without a copy (one
/// filtration in memory instead of two).
template <class Complex, class Index, class NP = Simplification_parameters<>>
Simplification_result<Index> simplify(const Complex& complex, Filtration<Index>&& filtration, const Target& target,
                                      const NP& np = NP())
{
  check_cell_complex<Complex>();
  using Measure = std::decay_t<decltype(np.measure)>;
  const auto t_start = std::chrono::steady_clock::now();
  if(np.validate_input)
    filtration.validate(complex);
  if(np.max_iterations == 0)
    throw Invalid_input("simplify: the maximum number of iterations must be at least 1");

  const int n = complex.dimension();
  Simplification_result<Index> result;
  result.filtration = std::move(filtration);
  Filtration<Index>& F = result.filtration;
  std::vector<std::pair<Index, Index>> major_cells;
  std::size_t expected_minor = std::size_t(-1); // after a migration, by Proposition 5.1
  // Whether the next persistence may skip dimension 0 (see
  // Iteration_report::skipped_dimension_0); never again once a prediction
  // of Proposition 5.1 failed.
  bool skip_dimension_0 = false, prediction_failed = false;
  const bool two_threads = internal::use_second_thread(F.size(), np.threads);
  using Skeleton = internal::Skeleton_for<Complex, Index>;
  // Kept from one iteration to the next: their arrays are reset, not
  // allocated (and faulted in) again.
  Skeleton S;
  Persistence_workspace<Index> workspace;

  for(std::size_t iteration = 1;; ++iteration) {
    Iteration_report<Index> report;
    report.iteration = iteration;
    // When Proposition 5.1 says nothing is left, skip the (co-)generators.
    const bool want_generators = expected_minor != 0;
    np.progress("iteration " + std::to_string(iteration) + ": persistence");
    auto t0 = std::chrono::steady_clock::now();
    // All pairs only for a caller who asked to see the input's persistence;
    // the algorithm reads the active ones.
    Persistence_options options{want_generators, want_generators, true, np.threads};
    options.all_pairs = iteration == 1 && !std::is_same<std::decay_t<decltype(np.input)>, internal::Ignore>::value;
    report.skipped_dimension_0 = skip_dimension_0 && want_generators && !prediction_failed && !options.all_pairs;
    options.dimension_0 = !report.skipped_dimension_0;
    // The skeletons' set-up needs only the filtration: with two threads its
    // two sides fill the persistence's wait for its slower thread of phase
    // 1 (each side on whichever thread is free; they write disjoint arrays).
    const bool skeleton_ready = want_generators && two_threads;
    if(skeleton_ready)
      options.beside_phase_1 = {[&]() {
                                  S.reset_partners(F);
                                  S.template prepare_side<internal::Shape_side>(complex, F);
                                },
                                [&]() { S.template prepare_side<internal::Background_side>(complex, F); }};
    Persistence<Complex, Index> P(complex, F, options, workspace); // its arrays come back for the next iteration
    report.seconds_persistence = internal::seconds_since(t0);
    if(iteration == 1) // only once: iteration 1 is never repeated
      np.input(static_cast<const Persistence<Complex, Index>&>(P));
    const auto& pairs = P.pairs();
    const std::vector<bool> major =
      internal::choose_major_pairs(P, n, target, iteration == 1, major_cells, result);
    auto betti = P.betti_numbers();
    betti.resize(std::size_t(n)); // b_n of a subcomplex of a contractible n-complex is 0
    if(iteration == 1) {
      result.input_betti = betti;
      bool higher = false;
      for(int k = 1; k < n; ++k)
        higher = higher || result.target_betti[std::size_t(k)] > 0;
      if(n > 0 && result.target_betti[0] == 0 && higher)
        result.warnings.push_back("the target keeps no component but keeps higher features: no shape has "
                                  "these Betti numbers, so the result cannot be maximal");
    }
    std::vector<std::size_t> minor_pairs;
    report.active.assign(std::size_t(n), 0);
    report.major.assign(std::size_t(n), 0);
    report.minor.assign(std::size_t(n), 0);
    for(int k = 0; k < n; ++k)
      for(std::size_t i : P.active_pairs(k)) {
        ++report.active[std::size_t(k)];
        if(major[i]) {
          ++report.major[std::size_t(k)];
          report.major_pairs.emplace_back(pairs[i].birth, pairs[i].death);
        } else {
          ++report.minor[std::size_t(k)];
          minor_pairs.push_back(i);
        }
      }
    result.betti = betti;
    // An iteration without dimension 0 ends the loop only once the shape's
    // exact b_0 confirms the prediction; otherwise it is redone with it.
    auto dimension_0_confirmed = [&]() {
      if(!report.skipped_dimension_0)
        return true;
      std::vector<std::size_t> exact;
      if(internal::shape_betti_numbers(complex, static_cast<const Filtration<Index>&>(F), exact, two_threads) &&
         exact[0] == betti[0])
        return true;
      prediction_failed = true;
      return false;
    };
    if((minor_pairs.empty() || iteration > np.max_iterations) && !dimension_0_confirmed()) {
      --iteration;
      continue;
    }
    if(minor_pairs.empty()) {
      result.maximal = true;
      result.iterations.push_back(std::move(report));
      break;
    }
    if(!want_generators) { // Proposition 5.1 failed to predict: compute them after all
      expected_minor = std::size_t(-1);
      prediction_failed = true;
      --iteration;
      continue;
    }
    if(iteration > np.max_iterations) {
      result.reason = std::to_string(minor_pairs.size()) + " minor pairs left after the maximum of " +
                      std::to_string(np.max_iterations) + " iterations";
      result.iterations.push_back(std::move(report));
      break;
    }

    // Skeletons that keep every cell of the (co-)generators of active pairs.
    np.progress("iteration " + std::to_string(iteration) + ": skeletons");
    t0 = std::chrono::steady_clock::now();
    if(!skeleton_ready)
      S.reset(F);
    {
      std::vector<Index> generator_cells, cogenerator_cells;
      for(int k = 0; k < n; ++k)
        for(std::size_t i : P.active_pairs(k)) {
          for(auto c : P.generator(i))
            generator_cells.push_back(Index(c));
          if(!pairs[i].is_essential())
            for(auto c : P.cogenerator(i))
              cogenerator_cells.push_back(Index(c));
        }
      // After a migration only the few minor pairs that the selection could
      // not take are left (Section 5.5): a partial collapse near their birth
      // and death cells gives cuts and fills as valid as the full one
      // (Proposition 5.1 needs simple pairs that avoid the generators, not
      // a maximal collapse) for a fraction of the sweep. The region around
      // a pair left with neither grows; when the regions grow too large, the
      // full collapse decides, so that "no cut and no fill" always means
      // the full skeletons.
      const bool always = np.partial == Partial_skeletons::always;
      if(iteration > 1 && np.partial != Partial_skeletons::never &&
         (always || minor_pairs.size() <= internal::partial_skeleton_pairs)) {
        internal::Cell_marker marker(F.size());
        std::vector<Index> shape_region, background_region;
        // Cells swept on each side over all rounds (automatic); `always`
        // stops when the regions hold every cell their seeds reach.
        std::size_t budget = always ? F.size() : F.size() / 8;
        std::vector<std::size_t> open = minor_pairs;
        for(int radius = internal::partial_skeleton_radius; !open.empty(); radius *= 2) {
          std::vector<std::size_t> births, deaths;
          for(std::size_t i : open) {
            births.push_back(std::size_t(pairs[i].birth));
            if(!pairs[i].is_essential())
              deaths.push_back(std::size_t(pairs[i].death));
          }
          bool whole_shape = false, whole_background = false;
          if(!internal::cells_near<internal::Shape_side>(complex, F, births, radius, budget, marker, shape_region,
                                                         &whole_shape) ||
             !internal::cells_near<internal::Background_side>(complex, F, deaths, radius, budget, marker,
                                                              background_region, &whole_background))
            break;
          if(!always)
            budget -= std::max(shape_region.size(), background_region.size());
          S.collapse_both_in_regions(complex, F, generator_cells, cogenerator_cells, shape_region, background_region,
                                     two_threads);
          std::vector<std::size_t> still_open;
          for(std::size_t i : open)
            if(!S.is_isolated(std::size_t(pairs[i].birth)) &&
               (pairs[i].is_essential() || !S.is_isolated(std::size_t(pairs[i].death))))
              still_open.push_back(i);
          open.swap(still_open);
          if(whole_shape && whole_background)
            break; // the regions hold every cell their seeds reach: a larger radius adds nothing
        }
        report.partial_skeletons = open.empty();
        if(!report.partial_skeletons)
          S.reset(F);
      }
      if(!report.partial_skeletons)
        S.collapse_both(complex, F, generator_cells, cogenerator_cells, two_threads);
    }
    report.seconds_skeletons = internal::seconds_since(t0);

    // Cuts of isolated birth cells, fills of isolated death cells.
    np.progress("iteration " + std::to_string(iteration) + ": cuts and fills");
    t0 = std::chrono::steady_clock::now();
    internal::Cell_sets<Index> cuts, fills;
    std::vector<std::size_t> cut_pair, fill_pair;
    {
      internal::Cell_marker marker(F.size());
      for(std::size_t i : minor_pairs) {
        const auto& pr = pairs[i];
        if(S.is_isolated(std::size_t(pr.birth))) {
          internal::append_generating_set<internal::Shape_side>(complex, F, S, std::size_t(pr.birth), marker, cuts);
          cut_pair.push_back(i);
        }
        if(!pr.is_essential() && S.is_isolated(std::size_t(pr.death))) {
          internal::append_generating_set<internal::Background_side>(complex, F, S, std::size_t(pr.death), marker,
                                                                     fills);
          fill_pair.push_back(i);
        }
      }
    }
    report.candidate_cuts = cuts.size();
    report.candidate_fills = fills.size();
    report.seconds_candidates = internal::seconds_since(t0);
    if(cuts.size() + fills.size() == 0) {
      if(!dimension_0_confirmed()) {
        --iteration;
        continue;
      }
      result.reason = std::to_string(minor_pairs.size()) + " minor pairs left, none of which has a cut or a fill";
      result.iterations.push_back(std::move(report));
      break;
    }

    // Weighted maximum independent set of the conflict graph.
    np.progress("iteration " + std::to_string(iteration) + ": selection");
    t0 = std::chrono::steady_clock::now();
    auto weigh = [&](Candidate_kind kind, std::size_t pair_index, const internal::Cell_sets<Index>& sets,
                     std::size_t j) {
      const auto& pr = pairs[pair_index];
      const Candidate<Index> c{kind, pr.dimension, pr.birth, pr.death, P.birth_time(pr), P.death_time(pr),
                               sets.begin(j), sets.end(j)};
      const double w = np.measure(c);
      if(!(w >= 0) || !std::isfinite(w))
        throw Invalid_input("simplify: the geometric measure returned " + std::to_string(w) +
                            " for a candidate; costs must be finite and >= 0");
      return w;
    };
    std::vector<double> cut_weight(cuts.size()), fill_weight(fills.size());
    for(std::size_t j = 0; j < cuts.size(); ++j)
      cut_weight[j] = weigh(Candidate_kind::cut, cut_pair[j], cuts, j);
    for(std::size_t j = 0; j < fills.size(); ++j)
      fill_weight[j] = weigh(Candidate_kind::fill, fill_pair[j], fills, j);
    if constexpr(internal::has_penalized_kind<Measure>::value) {
      double total = 1;
      for(double w : cut_weight)
        total += w;
      for(double w : fill_weight)
        total += w;
      for(double& w : Measure::penalized == Candidate_kind::cut ? cut_weight : fill_weight)
        w += total;
    }
    const auto edges = internal::conflict_edges(complex, F, cuts, cut_pair, fills, fill_pair);
    report.conflicts = edges.size();
    const internal::Independent_set chosen =
      internal::minimum_weight_maximum_independent_set(cut_weight, fill_weight, edges);
    report.flow = chosen.flow;
    report.seconds_selection = internal::seconds_since(t0);

    // Migration of the union of the chosen cuts and of the chosen fills.
    np.progress("iteration " + std::to_string(iteration) + ": migration");
    t0 = std::chrono::steady_clock::now();
    std::vector<Index> cut_cells, fill_cells;
    {
      internal::Cell_marker marker(F.size());
      auto take = [&](Candidate_kind kind, const internal::Cell_sets<Index>& sets, std::size_t j,
                      std::size_t pair_index, std::vector<Index>& cells, std::vector<Changed_cell<Index>>& log) {
        const auto& pr = pairs[pair_index];
        for(const Index* c = sets.begin(j); c != sets.end(j); ++c)
          if(!marker.test_and_set(std::size_t(*c))) {
            cells.push_back(*c);
            log.push_back({*c, kind, pr.dimension, pr.birth, pr.death, iteration});
          }
      };
      std::size_t selected_0 = 0; // of 0-pairs
      for(std::size_t j = 0; j < cuts.size(); ++j)
        if(chosen.left[j]) {
          ++report.selected_cuts;
          selected_0 += pairs[cut_pair[j]].dimension == 0 ? 1 : 0;
          take(Candidate_kind::cut, cuts, j, cut_pair[j], cut_cells, result.cut_cells);
        }
      for(std::size_t j = 0; j < fills.size(); ++j)
        if(chosen.right[j]) {
          ++report.selected_fills;
          selected_0 += pairs[fill_pair[j]].dimension == 0 ? 1 : 0;
          take(Candidate_kind::fill, fills, j, fill_pair[j], fill_cells, result.filled_cells);
        }
      // No minor 0-pair left (Proposition 5.1, per dimension) and at most
      // one major one, the essential class.
      skip_dimension_0 = (n == 2 || n == 3) && !np.final_persistence && report.minor[0] == selected_0 &&
                         result.target_betti[0] <= 1;
    }
    report.cells_cut = cut_cells.size();
    report.cells_filled = fill_cells.size();
    F.migrate(fill_cells, cut_cells, np.threads);
    report.seconds_migration = internal::seconds_since(t0);
    expected_minor = minor_pairs.size() - report.selected_cuts - report.selected_fills;

    // Exact final check. In the new filtration the active k-pairs number
    // b_k of the new shape and include the major k-pairs (Proposition 5.1),
    // so Betti numbers equal to the major counts mean that no minor pair is
    // left: the persistence of the next iteration would find nothing to do.
    // Only when Proposition 5.1 predicts that none is left (otherwise the
    // counts could not match and the next iteration needs its persistence).
    bool reached = false;
    std::vector<std::size_t> final_betti;
    if(!np.final_persistence && expected_minor == 0) {
      np.progress("iteration " + std::to_string(iteration) + ": Betti numbers");
      t0 = std::chrono::steady_clock::now();
      if(internal::shape_betti_numbers(complex, static_cast<const Filtration<Index>&>(F), final_betti,
                                       two_threads)) {
        reached = final_betti == result.target_betti;
        if(!reached) {
          expected_minor = std::size_t(-1); // minor pairs are left after all: compute their generators
          prediction_failed = true;
        }
      }
      report.seconds_betti_check = internal::seconds_since(t0);
    }
    np.visitor(static_cast<const Iteration_report<Index>&>(report), static_cast<const Filtration<Index>&>(F));
    result.iterations.push_back(std::move(report));
    if(reached) {
      Iteration_report<Index> last;
      last.iteration = iteration + 1;
      last.from_betti_numbers = true;
      last.active = final_betti;
      last.major = final_betti;
      last.minor.assign(std::size_t(n), 0);
      last.major_pairs = major_cells;
      result.iterations.push_back(std::move(last));
      result.betti = final_betti;
      result.maximal = true;
      break;
    }
  }
  result.seconds = internal::seconds_since(t_start);
  return result;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_H
