// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one wall-clock timer of the package: every layer that reports the
// time of its phases (persistence, Algorithm 1, the shape pipelines, the
// tetrahedralization) measures them with it, so that "a phase" means the
// same interval everywhere (from the end of the previous one).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_PHASE_CLOCK_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_PHASE_CLOCK_H

#include <chrono>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

class Phase_clock
{
  using Clock = std::chrono::steady_clock;

public:
  Phase_clock() : start_(Clock::now()), phase_start_(start_) {}

  // Seconds since the current phase began.
  double seconds() const { return since(phase_start_); }
  // Seconds since the clock was made.
  double total_seconds() const { return since(start_); }
  // Begins a new phase now, without counting the time since the last one.
  void restart() { phase_start_ = Clock::now(); }
  // Ends the current phase: returns its seconds, and the next one begins.
  double lap()
  {
    const Clock::time_point now = Clock::now();
    const double s = std::chrono::duration<double>(now - phase_start_).count();
    phase_start_ = now;
    return s;
  }

private:
  static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  Clock::time_point start_, phase_start_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_PHASE_CLOCK_H
