// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Algorithm 1 as named steps, run by simplify(). One iteration: the
// persistence of the current filtration; its major and minor active pairs;
// the skeletons that protect the (co-)generators of the active pairs (full,
// or partial near the few minor pairs of a later iteration); the candidate
// cuts and fills of the minor pairs; the selection (a weighted maximum
// independent set of the conflict graph, by minimum cut); the migration of
// the chosen cells; and, when Proposition 5.1 predicts that no minor pair
// is left, an exact count of the new shape's Betti numbers that spares the
// paper's last persistence computation. After each of persistence and
// candidates the iteration may end the run, or be redone with dimension 0
// when a persistence without it mispredicted (see dimension_0_confirmed()).
// Protected cells (protected_cells()) are kept by the skeletons like the
// generators; a minor pair that they leave without a cut or a fill stays
// minor and is tried again, until an iteration has no candidate at all.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIMPLIFIER_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIMPLIFIER_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/internal/phase_clock.h>
#include <CGAL/Topological_simplification/internal/side_by_side.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/persistence/internal/shape_betti_numbers.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>
#include <CGAL/Topological_simplification/simplification/Target.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/internal/bipartite_independent_set.h>
#include <CGAL/Topological_simplification/simplification/internal/conflict_graph.h>
#include <CGAL/Topological_simplification/simplification/internal/generating_sets.h>
#include <CGAL/Topological_simplification/simplification/internal/protected_cells.h>
#include <CGAL/Topological_simplification/simplification/internal/regions.h>
#include <CGAL/Topological_simplification/simplification/internal/skeleton.h>
#include <CGAL/Topological_simplification/simplification/parameters.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// Partial skeletons (see Simplifier::skeletons()): at most this many minor
// pairs, and the cells within this many steps (facet or co-facet) of their
// birth and death cells.
constexpr std::size_t partial_skeleton_pairs = 256;
constexpr int partial_skeleton_radius = 32;

template <class Complex, class Index, class NP>
class Simplifier
{
public:
  // `filtration` becomes the result's filtration.
  Simplifier(const Complex& complex, Filtration<Index>&& filtration, const Target& target, const NP& np)
    : K_(complex), target_(target), np_(np), n_(complex.dimension())
  {
    if(np.validate_input)
      filtration.validate(complex);
    if(np.max_iterations == 0)
      throw Invalid_input("simplify: the maximum number of iterations must be at least 1");
    result_.filtration = std::move(filtration);
    two_threads_ = use_second_thread(F_.size(), np.threads);
    if constexpr(protecting)
      protected_ = Protected_cells(F_.size(), np.is_protected);
  }

  // Iterations until no minor pair is left or none has a cut or a fill.
  Simplification_result<Index> operator()()
  {
    for(std::size_t iteration = 1;; ++iteration) {
      Iteration it;
      it.report.iteration = iteration;
      persistence(it);
      major_and_minor_pairs(it);
      Next next = after_pairs(it);
      if(next == Next::iterate) {
        skeletons(it);
        candidates(it);
        next = after_candidates(it);
      }
      if(next == Next::iterate) {
        selection(it);
        migration(it);
        betti_check(it);
        next = after_migration(it);
      }
      if(next == Next::stop)
        break;
      if(next == Next::redo)
        --iteration;
    }
    result_.seconds = clock_.total_seconds();
    return std::move(result_);
  }

private:
  using P = Persistence<Complex, Index>;
  using Measure = std::decay_t<decltype(std::declval<const NP&>().measure)>;
  static constexpr bool protecting =
    !std::is_same<std::decay_t<decltype(std::declval<const NP&>().is_protected)>, No_protected_cells>::value;

  // How an iteration goes on after a step: to the next step, again (the
  // same iteration number, with dimension 0 or the generators it lacked),
  // or not at all (the result is complete).
  enum class Next
  {
    iterate,
    redo,
    stop
  };

  // What one iteration computes, step by step.
  struct Iteration
  {
    Iteration_report<Index> report;
    bool want_generators = false, skeleton_ready = false;
    std::optional<P> persistence;
    std::vector<bool> major;
    std::vector<std::size_t> betti, minor_pairs;
    Cell_sets<Index> cuts, fills;
    std::vector<std::size_t> cut_pair, fill_pair; // the pair of each cut, of each fill
    Independent_set chosen;
    bool reached = false; // the Betti check found the target
    std::vector<std::size_t> final_betti;
  };

  void progress(const Iteration& it, const char* step) const
  {
    np_.progress("iteration " + std::to_string(it.report.iteration) + ": " + step);
  }
  const std::vector<Persistence_pair<Index>>& pairs(const Iteration& it) const { return it.persistence->pairs(); }

  // The active pairs only (all pairs in iteration 1 for a caller who asked
  // to see the input's persistence), without dimension 0 when Proposition
  // 5.1 says the shape is connected (or empty), and without (co-)generators
  // when it says that no minor pair is left. The skeletons' set-up needs
  // only the filtration: with two threads its two sides fill the
  // persistence's wait for its slower thread of phase 1 (each side on
  // whichever thread is free; they write disjoint arrays).
  void persistence(Iteration& it)
  {
    Iteration_report<Index>& report = it.report;
    it.want_generators = expected_minor_ != 0;
    progress(it, "persistence");
    clock_.restart();
    Persistence_options options{it.want_generators, it.want_generators, true, np_.threads};
    options.all_pairs = report.iteration == 1 && !std::is_same<std::decay_t<decltype(np_.input)>, Ignore>::value;
    report.skipped_dimension_0 = skip_dimension_0_ && it.want_generators && !prediction_failed_ && !options.all_pairs;
    Persistence_hooks hooks;
    hooks.dimension_0 = !report.skipped_dimension_0;
    it.skeleton_ready = it.want_generators && two_threads_;
    if(it.skeleton_ready)
      hooks.beside_phase_1 = {[this]() {
                                skeleton_.reset_partners(F_);
                                skeleton_.template prepare_side<Shape_side>(K_, F_);
                              },
                              [this]() { skeleton_.template prepare_side<Background_side>(K_, F_); }};
    it.persistence.emplace(K_, F_, options, hooks, &workspace_); // its arrays come back for the next iteration
    report.seconds_persistence = clock_.lap();
    if(report.iteration == 1) // only once: iteration 1 is never repeated
      np_.input(static_cast<const P&>(*it.persistence));
  }

  // The major pairs, the Betti numbers of the shape, the minor pairs.
  void major_and_minor_pairs(Iteration& it)
  {
    const P& per = *it.persistence;
    Iteration_report<Index>& report = it.report;
    it.major = choose_major_pairs(per, report.iteration == 1);
    it.betti = per.betti_numbers();
    it.betti.resize(std::size_t(n_)); // b_n of a subcomplex of a contractible n-complex is 0
    if(report.iteration == 1) {
      result_.input_betti = it.betti;
      bool higher = false;
      for(int k = 1; k < n_; ++k)
        higher = higher || result_.target_betti[std::size_t(k)] > 0;
      if(n_ > 0 && result_.target_betti[0] == 0 && higher)
        result_.warnings.push_back("the target keeps no component but keeps higher features: no shape has "
                                   "these Betti numbers, so the result cannot be maximal");
    }
    report.active.assign(std::size_t(n_), 0);
    report.major.assign(std::size_t(n_), 0);
    report.minor.assign(std::size_t(n_), 0);
    for(int k = 0; k < n_; ++k)
      for(std::size_t i : per.active_pairs(k)) {
        ++report.active[std::size_t(k)];
        if(it.major[i]) {
          ++report.major[std::size_t(k)];
          report.major_pairs.emplace_back(pairs(it)[i].birth, pairs(it)[i].death);
        } else {
          ++report.minor[std::size_t(k)];
          it.minor_pairs.push_back(i);
        }
      }
    result_.betti = it.betti;
  }

  // In the first iteration the target decides how many of each dimension's
  // ranked active pairs are kept; afterwards they are the same pairs
  // (Proposition 5.1), found by their cells.
  std::vector<bool> choose_major_pairs(const P& per, bool first)
  {
    const auto& pairs = per.pairs();
    std::vector<bool> major(pairs.size(), false);
    if(first) {
      result_.target_betti.assign(std::size_t(n_), 0);
      for(int k = 0; k < n_; ++k) {
        const auto& active = per.active_pairs(k);
        bool clamped = false;
        const std::size_t keep = target_[k].kept(
          active.size(), [&](std::size_t i) { return per.persistence(pairs[active[i]]); }, clamped);
        result_.target_clamped = result_.target_clamped || clamped;
        if(clamped)
          result_.warnings.push_back("target b" + std::to_string(k) + " = " + target_[k].description() +
                                     " is above the input's " + std::to_string(active.size()) + "; clamped to " +
                                     std::to_string(active.size()));
        result_.target_betti[std::size_t(k)] = keep;
        for(std::size_t i = 0; i < keep; ++i) {
          major[active[i]] = true;
          major_cells_.emplace_back(pairs[active[i]].birth, pairs[active[i]].death);
        }
      }
      std::sort(major_cells_.begin(), major_cells_.end());
      return major;
    }
    std::size_t found = 0;
    for(int k = 0; k < n_; ++k)
      for(std::size_t i : per.active_pairs(k))
        if(std::binary_search(major_cells_.begin(), major_cells_.end(),
                              std::make_pair(pairs[i].birth, pairs[i].death))) {
          major[i] = true;
          ++found;
        }
    if(found != major_cells_.size())
      result_.warnings.push_back("iteration " + std::to_string(result_.iterations.size() + 1) + ": " +
                                 std::to_string(major_cells_.size() - found) +
                                 " major pairs changed (Proposition 5.1)");
    return major;
  }

  // An iteration without dimension 0 ends the run only once the shape's
  // exact b_0 confirms the prediction; otherwise it is redone with it.
  bool dimension_0_confirmed(const Iteration& it)
  {
    if(!it.report.skipped_dimension_0)
      return true;
    std::vector<std::size_t> exact;
    if(shape_betti_numbers(K_, static_cast<const Filtration<Index>&>(F_), exact, two_threads_) &&
       exact[0] == it.betti[0])
      return true;
    prediction_failed_ = true;
    return false;
  }

  // The run ends when no minor pair is left or after the last iteration;
  // the iteration is redone when it lacks what it needs to go on.
  Next after_pairs(Iteration& it)
  {
    const bool last = it.report.iteration > np_.max_iterations;
    if((it.minor_pairs.empty() || last) && !dimension_0_confirmed(it))
      return Next::redo;
    if(it.minor_pairs.empty()) {
      result_.maximal = true;
      result_.iterations.push_back(std::move(it.report));
      return Next::stop;
    }
    if(!it.want_generators) { // Proposition 5.1 failed to predict: compute them after all
      expected_minor_ = std::size_t(-1);
      prediction_failed_ = true;
      return Next::redo;
    }
    if(last) {
      result_.reason = std::to_string(it.minor_pairs.size()) + " minor pairs left after the maximum of " +
                       std::to_string(np_.max_iterations) + " iterations";
      result_.iterations.push_back(std::move(it.report));
      return Next::stop;
    }
    return Next::iterate;
  }

  // Skeletons that keep every cell of the (co-)generators of active pairs.
  void skeletons(Iteration& it)
  {
    progress(it, "skeletons");
    clock_.restart();
    if(!it.skeleton_ready)
      skeleton_.reset(F_);
    std::vector<Index> generator_cells, cogenerator_cells;
    active_generator_cells(it, generator_cells, cogenerator_cells);
    // Pairs that protected cells left without a candidate stay so near
    // them: partial regions would only grow to the full collapse.
    if(it.report.iteration > 1 && np_.partial != Partial_skeletons::never && !left_without_candidate_ &&
       (np_.partial == Partial_skeletons::always || it.minor_pairs.size() <= partial_skeleton_pairs)) {
      it.report.partial_skeletons = partial_skeletons(it, generator_cells, cogenerator_cells);
      if(!it.report.partial_skeletons)
        skeleton_.reset(F_);
    }
    if(!it.report.partial_skeletons)
      skeleton_.collapse_both(K_, F_, kept<Shape_side>(generator_cells), kept<Background_side>(cogenerator_cells),
                              two_threads_);
    it.report.seconds_skeletons = clock_.lap();
  }

  // The cells of the generators and co-generators of the active pairs.
  void active_generator_cells(const Iteration& it, std::vector<Index>& generator_cells,
                              std::vector<Index>& cogenerator_cells) const
  {
    const P& per = *it.persistence;
    for(int k = 0; k < n_; ++k)
      for(std::size_t i : per.active_pairs(k)) {
        for(auto c : per.generator(i))
          generator_cells.push_back(Index(c));
        if(!pairs(it)[i].is_essential())
          for(auto c : per.cogenerator(i))
            cogenerator_cells.push_back(Index(c));
      }
  }

  // The cells that the collapse of the side `Side` keeps: `cells`, the
  // (co-)generators, and the protected cells of the side.
  template <class Side>
  decltype(auto) kept(const std::vector<Index>& cells) const
  {
    if constexpr(protecting)
      return Protected_on_side<Side, Index>(cells, protected_, F_);
    else
      return (cells);
  }

  // After a migration only the few minor pairs that the selection could
  // not take are left (Section 5.5): a partial collapse near their birth
  // and death cells gives cuts and fills as valid as the full one
  // (Proposition 5.1 needs simple pairs that avoid the generators, not a
  // maximal collapse) for a fraction of the sweep. The region around a pair
  // left with neither grows; when the regions grow too large, the full
  // collapse decides, so that "no cut and no fill" always means the full
  // skeletons. Returns whether every minor pair has a cut or a fill.
  bool partial_skeletons(const Iteration& it, const std::vector<Index>& generator_cells,
                         const std::vector<Index>& cogenerator_cells)
  {
    const bool always = np_.partial == Partial_skeletons::always;
    Cell_marker marker(F_.size());
    std::vector<Index> shape_region, background_region;
    // Cells swept on each side over all rounds (automatic); `always` stops
    // when the regions hold every cell their seeds reach.
    std::size_t budget = always ? F_.size() : F_.size() / 8;
    std::vector<std::size_t> open = it.minor_pairs;
    for(int radius = partial_skeleton_radius; !open.empty(); radius *= 2) {
      std::vector<std::size_t> births, deaths;
      for(std::size_t i : open) {
        births.push_back(std::size_t(pairs(it)[i].birth));
        if(!pairs(it)[i].is_essential())
          deaths.push_back(std::size_t(pairs(it)[i].death));
      }
      bool whole_shape = false, whole_background = false;
      if(!cells_near<Shape_side>(K_, F_, births, radius, budget, marker, shape_region, &whole_shape) ||
         !cells_near<Background_side>(K_, F_, deaths, radius, budget, marker, background_region, &whole_background))
        break;
      if(!always)
        budget -= std::max(shape_region.size(), background_region.size());
      skeleton_.collapse_both_in_regions(K_, F_, kept<Shape_side>(generator_cells),
                                         kept<Background_side>(cogenerator_cells), shape_region, background_region,
                                         two_threads_);
      std::vector<std::size_t> still_open;
      for(std::size_t i : open)
        if(!skeleton_.is_isolated(std::size_t(pairs(it)[i].birth)) &&
           (pairs(it)[i].is_essential() || !skeleton_.is_isolated(std::size_t(pairs(it)[i].death))))
          still_open.push_back(i);
      open.swap(still_open);
      if(whole_shape && whole_background)
        break; // the regions hold every cell their seeds reach: a larger radius adds nothing
    }
    return open.empty();
  }

  // Cuts of isolated birth cells, fills of isolated death cells. The cells
  // of a generating set other than its seed are removed ones, never
  // protected; a protected seed has no candidate.
  void candidates(Iteration& it)
  {
    progress(it, "cuts and fills");
    clock_.restart();
    Cell_marker marker(F_.size());
    left_without_candidate_ = false;
    for(std::size_t i : it.minor_pairs) {
      const auto& pr = pairs(it)[i];
      bool any = false;
      if(skeleton_.is_isolated(std::size_t(pr.birth)) && !is_protected(std::size_t(pr.birth))) {
        append_generating_set<Shape_side>(K_, F_, skeleton_, std::size_t(pr.birth), marker, it.cuts);
        it.cut_pair.push_back(i);
        any = true;
      }
      if(!pr.is_essential() && skeleton_.is_isolated(std::size_t(pr.death)) && !is_protected(std::size_t(pr.death))) {
        append_generating_set<Background_side>(K_, F_, skeleton_, std::size_t(pr.death), marker, it.fills);
        it.fill_pair.push_back(i);
        any = true;
      }
      left_without_candidate_ = left_without_candidate_ || (protecting && !any);
    }
    it.report.candidate_cuts = it.cuts.size();
    it.report.candidate_fills = it.fills.size();
    it.report.seconds_candidates = clock_.lap();
  }

  // The run ends when no minor pair has a cut or a fill.
  Next after_candidates(Iteration& it)
  {
    if(it.cuts.size() + it.fills.size() > 0)
      return Next::iterate;
    if(!dimension_0_confirmed(it))
      return Next::redo;
    std::size_t without = it.minor_pairs.size();
    if constexpr(protecting)
      without -= blocked_pairs(it);
    if(!result_.blocked_pairs.empty())
      result_.reason = std::to_string(result_.blocked_pairs.size()) + " pair(s) blocked by protected cells";
    if(without > 0)
      result_.reason += (result_.reason.empty() ? "" : "; ") + std::to_string(without) +
                        " minor pairs left, none of which has a cut or a fill";
    result_.iterations.push_back(std::move(it.report));
    return Next::stop;
  }

  bool is_protected(std::size_t c) const
  {
    if constexpr(protecting)
      return protected_.contains(c);
    else
      return (void)c, false;
  }

  // Which of the minor pairs, none of which has a candidate, the protection
  // blocked: those with a cut or a fill in the full skeletons collapsed
  // without it (the run ends here: the skeletons are not needed after).
  // Lists them in the result and returns how many there are.
  std::size_t blocked_pairs(const Iteration& it)
  {
    std::vector<Index> generator_cells, cogenerator_cells;
    active_generator_cells(it, generator_cells, cogenerator_cells);
    skeleton_.reset(F_);
    skeleton_.collapse_both(K_, F_, generator_cells, cogenerator_cells, two_threads_);
    for(std::size_t i : it.minor_pairs) {
      const auto& pr = pairs(it)[i];
      const bool cut = skeleton_.is_isolated(std::size_t(pr.birth));
      const bool fill = !pr.is_essential() && skeleton_.is_isolated(std::size_t(pr.death));
      if(cut || fill)
        result_.blocked_pairs.push_back({pr.dimension, pr.birth, pr.death, it.persistence->birth_time(pr),
                                         it.persistence->death_time(pr), cut, fill});
    }
    return result_.blocked_pairs.size();
  }

  // Weighted maximum independent set of the conflict graph.
  void selection(Iteration& it)
  {
    progress(it, "selection");
    clock_.restart();
    std::vector<double> cut_weight(it.cuts.size()), fill_weight(it.fills.size());
    for(std::size_t j = 0; j < it.cuts.size(); ++j)
      cut_weight[j] = weight(it, Candidate_kind::cut, it.cut_pair[j], it.cuts, j);
    for(std::size_t j = 0; j < it.fills.size(); ++j)
      fill_weight[j] = weight(it, Candidate_kind::fill, it.fill_pair[j], it.fills, j);
    if constexpr(has_penalized_kind<Measure>::value) {
      double total = 1;
      for(double w : cut_weight)
        total += w;
      for(double w : fill_weight)
        total += w;
      for(double& w : Measure::penalized == Candidate_kind::cut ? cut_weight : fill_weight)
        w += total;
    }
    const auto edges = conflict_edges(K_, F_, it.cuts, it.cut_pair, it.fills, it.fill_pair);
    it.report.conflicts = edges.size();
    it.chosen = minimum_weight_maximum_independent_set(cut_weight, fill_weight, edges);
    it.report.flow = it.chosen.flow;
    it.report.seconds_selection = clock_.lap();
  }

  // The cost of candidate j of `sets`, of pair `pair_index`.
  double weight(const Iteration& it, Candidate_kind kind, std::size_t pair_index, const Cell_sets<Index>& sets,
                std::size_t j) const
  {
    const auto& pr = pairs(it)[pair_index];
    const Candidate<Index> c{kind,
                             pr.dimension,
                             pr.birth,
                             pr.death,
                             it.persistence->birth_time(pr),
                             it.persistence->death_time(pr),
                             sets.begin(j),
                             sets.end(j)};
    const double w = np_.measure(c);
    if(!(w >= 0) || !std::isfinite(w))
      throw Invalid_input("simplify: the geometric measure returned " + std::to_string(w) +
                          " for a candidate; costs must be finite and >= 0");
    return w;
  }

  // Migration of the union of the chosen cuts and of the chosen fills.
  void migration(Iteration& it)
  {
    progress(it, "migration");
    clock_.restart();
    Iteration_report<Index>& report = it.report;
    std::vector<Index> cut_cells, fill_cells;
    Cell_marker marker(F_.size());
    auto take = [&](Candidate_kind kind, const Cell_sets<Index>& sets, std::size_t j, std::size_t pair_index,
                    std::vector<Index>& cells, std::vector<Changed_cell<Index>>& log) {
      const auto& pr = pairs(it)[pair_index];
      for(const Index* c = sets.begin(j); c != sets.end(j); ++c)
        if(!marker.test_and_set(std::size_t(*c))) {
          cells.push_back(*c);
          log.push_back({*c, kind, pr.dimension, pr.birth, pr.death, report.iteration});
        }
    };
    std::size_t selected_0 = 0; // of 0-pairs
    for(std::size_t j = 0; j < it.cuts.size(); ++j)
      if(it.chosen.left[j]) {
        ++report.selected_cuts;
        selected_0 += pairs(it)[it.cut_pair[j]].dimension == 0 ? 1 : 0;
        take(Candidate_kind::cut, it.cuts, j, it.cut_pair[j], cut_cells, result_.cut_cells);
      }
    for(std::size_t j = 0; j < it.fills.size(); ++j)
      if(it.chosen.right[j]) {
        ++report.selected_fills;
        selected_0 += pairs(it)[it.fill_pair[j]].dimension == 0 ? 1 : 0;
        take(Candidate_kind::fill, it.fills, j, it.fill_pair[j], fill_cells, result_.filled_cells);
      }
    // No minor 0-pair left (Proposition 5.1, per dimension) and at most one
    // major one, the essential class.
    skip_dimension_0_ = (n_ == 2 || n_ == 3) && !np_.final_persistence && report.minor[0] == selected_0 &&
                        result_.target_betti[0] <= 1;
    report.cells_cut = cut_cells.size();
    report.cells_filled = fill_cells.size();
    F_.migrate(fill_cells, cut_cells, np_.threads);
    report.seconds_migration = clock_.lap();
    expected_minor_ = it.minor_pairs.size() - report.selected_cuts - report.selected_fills;
  }

  // Exact final check. In the new filtration the active k-pairs number b_k
  // of the new shape and include the major k-pairs (Proposition 5.1), so
  // Betti numbers equal to the major counts mean that no minor pair is
  // left: the persistence of the next iteration would find nothing to do.
  // Only when Proposition 5.1 predicts that none is left (otherwise the
  // counts could not match and the next iteration needs its persistence).
  void betti_check(Iteration& it)
  {
    if(np_.final_persistence || expected_minor_ != 0)
      return;
    progress(it, "Betti numbers");
    clock_.restart();
    if(shape_betti_numbers(K_, static_cast<const Filtration<Index>&>(F_), it.final_betti, two_threads_)) {
      it.reached = it.final_betti == result_.target_betti;
      if(!it.reached) {
        expected_minor_ = std::size_t(-1); // minor pairs are left after all: compute their generators
        prediction_failed_ = true;
      }
    }
    it.report.seconds_betti_check = clock_.lap();
  }

  // The visitor sees the iteration; when the Betti check found the target,
  // the run ends with a last report made from the Betti numbers.
  Next after_migration(Iteration& it)
  {
    np_.visitor(static_cast<const Iteration_report<Index>&>(it.report), static_cast<const Filtration<Index>&>(F_));
    const std::size_t iteration = it.report.iteration;
    result_.iterations.push_back(std::move(it.report));
    if(!it.reached)
      return Next::iterate;
    Iteration_report<Index> last;
    last.iteration = iteration + 1;
    last.from_betti_numbers = true;
    last.active = it.final_betti;
    last.major = it.final_betti;
    last.minor.assign(std::size_t(n_), 0);
    last.major_pairs = major_cells_;
    result_.iterations.push_back(std::move(last));
    result_.betti = it.final_betti;
    result_.maximal = true;
    return Next::stop;
  }

  Phase_clock clock_; // first member: the total time includes the validation
  const Complex& K_;
  const Target& target_;
  const NP& np_;
  const int n_;
  Simplification_result<Index> result_;
  Filtration<Index>& F_ = result_.filtration;
  bool two_threads_ = false;
  std::vector<std::pair<Index, Index>> major_cells_;
  std::size_t expected_minor_ = std::size_t(-1); // after a migration, by Proposition 5.1
  // Whether the next persistence may skip dimension 0 (see
  // Iteration_report::skipped_dimension_0); never again once a prediction
  // of Proposition 5.1 failed.
  bool skip_dimension_0_ = false, prediction_failed_ = false;
  // Kept from one iteration to the next: their arrays are reset, not
  // allocated (and faulted in) again.
  Skeleton_for<Complex, Index> skeleton_;
  Persistence_workspace<Index> workspace_;
  Protected_cells protected_; // empty without protected_cells()
  bool left_without_candidate_ = false; // a minor pair of the last candidates() had none (protection only)
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIMPLIFIER_H
