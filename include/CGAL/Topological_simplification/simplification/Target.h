// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What to keep, per dimension: a number of features (exact Betti numbers),
// the features of persistence at least T, the top x % most persistent, or
// everything. The kept (major) pairs of a dimension are always a prefix of
// its active pairs ranked by persistence, so every target reduces to a count.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_TARGET_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_TARGET_H

#include <CGAL/Topological_simplification/exceptions.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationSimplification
/// How the features of one dimension are chosen.
struct Dimension_target
{
  /// The rule.
  enum Kind
  {
    keep_all,         ///< keep every feature (nothing removed in this dimension)
    keep_count,       ///< keep the `value` most persistent features (an exact Betti number)
    keep_persistence, ///< keep the features of persistence at least `value`
    keep_percent      ///< keep the top `value` % most persistent features (rounded to nearest)
  };
  Kind kind = keep_all; ///< the rule
  double value = 0;     ///< its parameter

  /// Keep exactly `n` features (fewer if there are fewer: clamped, with a warning).
  static Dimension_target count(std::size_t n) { return {keep_count, double(n)}; }
  /// Keep the features whose persistence is at least `threshold` (>= 0).
  static Dimension_target persistence_at_least(double threshold)
  {
    if(!(threshold >= 0) || std::isnan(threshold))
      throw Invalid_input("target: the persistence threshold must be a number >= 0");
    return {keep_persistence, threshold};
  }
  /// Keep the top `percent` % (in [0, 100]) most persistent features.
  static Dimension_target top_percent(double percent)
  {
    if(!(percent >= 0 && percent <= 100))
      throw Invalid_input("target: the percentage must be in [0, 100]");
    return {keep_percent, percent};
  }
  /// Keep everything.
  static Dimension_target all() { return {keep_all, 0}; }

  /// The number of features kept among `active` ones whose persistences,
  /// most persistent first, are `persistence[0..active)`. `clamped` is set
  /// when a count above `active` had to be lowered.
  template <class PersistenceAt>
  std::size_t kept(std::size_t active, PersistenceAt persistence, bool& clamped) const
  {
    clamped = false;
    switch(kind) {
    case keep_count:
      if(value > double(active)) {
        clamped = true;
        return active;
      }
      return std::size_t(value);
    case keep_persistence: {
      std::size_t k = 0;
      while(k < active && persistence(k) >= value)
        ++k;
      return k;
    }
    case keep_percent:
      return std::size_t(std::floor(double(active) * value / 100.0 + 0.5));
    case keep_all:
    default:
      return active;
    }
  }

  /// Human-readable form, e.g. "2", ">= 0.5", "10%", "all".
  std::string description() const
  {
    std::ostringstream s;
    switch(kind) {
    case keep_count: s << std::size_t(value); break;
    case keep_persistence: s << "persistence >= " << value; break;
    case keep_percent: s << value << "%"; break;
    default: s << "all";
    }
    return s.str();
  }
};

/// \ingroup PkgTopologicalSimplificationSimplification
/// A target topology: one `Dimension_target` per dimension; dimensions not
/// set follow the default rule (keep everything unless said otherwise).
class Target
{
public:
  /// Keeps everything in every dimension.
  Target() = default;

  /// Exact Betti numbers `(b_0, ..., b_{m-1})`; dimensions from m on keep everything.
  static Target betti_numbers(const std::vector<std::size_t>& betti)
  {
    Target t;
    for(std::size_t k = 0; k < betti.size(); ++k)
      t.set(int(k), Dimension_target::count(betti[k]));
    return t;
  }
  /// Features of persistence at least `threshold`, in every dimension.
  static Target persistence_threshold(double threshold)
  {
    Target t;
    t.default_ = Dimension_target::persistence_at_least(threshold);
    return t;
  }
  /// The top `percent` % most persistent features of each dimension.
  static Target top_percent(double percent)
  {
    Target t;
    t.default_ = Dimension_target::top_percent(percent);
    return t;
  }

  /// Sets the rule of dimension `k` (a mix: e.g. b_1 = 2, no voids, components of persistence >= T).
  Target& set(int k, const Dimension_target& rule)
  {
    if(k < 0)
      throw Invalid_input("target: negative dimension");
    if(dims_.size() <= std::size_t(k))
      dims_.resize(std::size_t(k) + 1, default_);
    dims_[std::size_t(k)] = rule;
    return *this;
  }
  /// The rule of dimension `k`.
  const Dimension_target& operator[](int k) const
  {
    return std::size_t(k) < dims_.size() ? dims_[std::size_t(k)] : default_;
  }
  /// E.g. "(1, 0, all)" for dimensions 0..n-1.
  std::string description(int n) const
  {
    std::string s = "(";
    for(int k = 0; k < n; ++k)
      s += (k ? ", " : "") + (*this)[k].description();
    return s + ")";
  }

private:
  std::vector<Dimension_target> dims_;
  Dimension_target default_;
};

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_TARGET_H
