// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Two independent pieces of work on two threads, or one after the other:
// the phases that use a second thread (lower-star counting sort,
// persistence, skeletons, mesh checks, the queries of the tetrahedral path)
// share this, so that the fallback to one thread and the passing of
// exceptions are written once.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIDE_BY_SIDE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIDE_BY_SIDE_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// TOPOSIMP_THREADS=N in the environment (N >= 1, read once): the threads
// every phase may use, 1 for none besides the caller's; 0 when unset
// (automatic). Results never depend on it (the tests compare 1 and 2).
inline std::size_t thread_setting()
{
  static const std::size_t n = [] {
    const char* v = std::getenv("TOPOSIMP_THREADS");
    const long k = v ? std::strtol(v, nullptr, 10) : 0;
    return k >= 1 ? std::size_t(std::min(k, 64L)) : std::size_t(0);
  }();
  return n;
}

// The default choice of the phases that have a second thread: two when the
// work is large enough to pay for a thread (2^20 cells or more, by
// default) and the machine has two cores; `requested` (1, 2, ...) decides
// instead when it is not 0, else TOPOSIMP_THREADS when set.
inline bool use_second_thread(std::uint64_t cells, std::size_t requested = 0,
                              std::uint64_t threshold = std::uint64_t(1) << 20)
{
  if(requested != 0)
    return requested >= 2;
  if(thread_setting() != 0)
    return thread_setting() >= 2;
  return cells >= threshold && std::thread::hardware_concurrency() >= 2;
}

// Runs side() on a second thread while main() runs on this one when `two`
// holds (and TOPOSIMP_THREADS is not 1) and a thread can be created;
// otherwise main() and then side(). The
// two must not write data that the other reads. An exception of main() is
// rethrown once side() has ended; one of side() after main() has ended.
template <class Main, class Side>
void run_side_by_side(bool two, Main&& main, Side&& side)
{
  std::exception_ptr side_error;
  auto guarded_side = [&]() {
    try {
      side();
    } catch(...) {
      side_error = std::current_exception();
    }
  };
  std::thread helper;
  if(two && thread_setting() != 1) {
    try {
      helper = std::thread(guarded_side);
    } catch(const std::system_error&) { // no second thread: in turn below
    }
  }
  try {
    main();
  } catch(...) {
    if(helper.joinable())
      helper.join();
    throw;
  }
  if(helper.joinable())
    helper.join();
  else
    guarded_side();
  if(side_error)
    std::rethrow_exception(side_error);
}

// Calls f(begin, end) for [0, n/2) on this thread and [n/2, n) on a
// second one when `two` holds (see run_side_by_side()), otherwise f(0, n):
// for loops whose iterations are independent and write only their own
// results, so that the result does not depend on the split.
template <class F>
void for_two_halves(bool two, std::size_t n, F&& f)
{
  const std::size_t half = n / 2;
  if(!two || half == 0) {
    f(std::size_t(0), n);
    return;
  }
  run_side_by_side(true, [&]() { f(std::size_t(0), half); }, [&]() { f(half, n); });
}

// The indices 0..n-1, shared by two threads: one takes them from the front,
// the other from the back, until they meet. Whichever thread is done with
// its other work first takes more, and each thread's share is a contiguous
// run of indices (neighbouring items tend to need the same cached data).
class Two_ended_range
{
public:
  explicit Two_ended_range(std::size_t n) : back_(n) {}
  // The next index from the front (or the back); false when none is left.
  bool take(bool from_back, std::size_t& i)
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if(front_ == back_)
      return false;
    i = from_back ? --back_ : front_++;
    return true;
  }

private:
  std::mutex mutex_;
  std::size_t front_ = 0, back_;
};

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_INTERNAL_SIDE_BY_SIDE_H
