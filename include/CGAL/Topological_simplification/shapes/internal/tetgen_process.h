// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// TetGen for `tetrahedralize_mesh()`: the conversion of its input (points,
// point sizes, the box and the constrained triangles) to a tetgenio and of
// TetGen's output back to flat arrays, and the process TetGen runs in.
//
// Why a child process: TetGen 1.5 frees its memory twice when it gives up in
// library mode (terminatetetgen frees it, then the destructor does), which
// crashes the process, so a failure must not happen in ours; and TetGen can
// loop for ever on some inputs (seen with its quality refinement). Where
// fork() is available, TetGen therefore runs in a child that sends the mesh
// back through a pipe and is killed after a time limit; elsewhere (or when
// no pipe or child can be made) it runs in this process.
//
// With tetrahedralize_mesh.h, this is the only header that needs <tetgen.h>.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TETGEN_PROCESS_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TETGEN_PROCESS_H

#include <CGAL/Topological_simplification/internal/phase_clock.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <tetgen.h>

#if defined(__unix__) || defined(__APPLE__)
#include <cerrno>
#include <csignal>
#include <poll.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {
namespace internal {

// The origin of a point that TetGen added (not an input point).
constexpr std::uint32_t added_point = std::numeric_limits<std::uint32_t>::max();

// Raw output of one TetGen run.
struct Tetgen_mesh
{
  std::vector<double> xyz;               // 3 per point
  std::vector<std::uint32_t> tetrahedra; // 4 per tetrahedron
  std::vector<std::uint32_t> origin;     // per point: its index among the input points, or added_point
  double tetgen_seconds = 0;             // inside tetrahedralize()

  void clear()
  {
    xyz.clear();
    tetrahedra.clear();
    origin.clear();
  }
};

// One TetGen input: points (3 coordinates each, the 8 box corners among
// them), a size per point (-m) or none, the constrained triangles.
struct Tetgen_input
{
  std::vector<double> xyz;
  std::vector<double> sizes; // empty, or one per point
  std::vector<Triangle_soup::Triangle> triangles;
  std::array<std::uint32_t, 8> corner{{0, 0, 0, 0, 0, 0, 0, 0}};
};

// A number in a TetGen switch (-q, -a).
inline std::string format_tetgen_number(double x)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.10g", x);
  return buffer;
}

inline void set_point_sizes(tetgenio& io, const std::vector<double>& sizes, double other)
{
  if(sizes.empty() || io.numberofpoints <= 0)
    return;
  delete[] io.pointmtrlist;
  io.numberofpointmtrs = 1;
  io.pointmtrlist = new REAL[std::size_t(io.numberofpoints)];
  for(std::size_t i = 0; i < std::size_t(io.numberofpoints); ++i)
    io.pointmtrlist[i] = i < sizes.size() ? sizes[i] : other;
}

// The facets of a PLC: the six sides of the box (corner bit a set: maximum
// along axis a; marker 1), then the triangles (marker 2).
inline void set_plc_facets(tetgenio& in, const Tetgen_input& input)
{
  static const int side[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  in.numberoffacets = int(6 + input.triangles.size());
  in.facetlist = new tetgenio::facet[std::size_t(in.numberoffacets)];
  in.facetmarkerlist = new int[std::size_t(in.numberoffacets)];
  for(int f = 0; f < in.numberoffacets; ++f) {
    tetgenio::facet& F = in.facetlist[f];
    tetgenio::init(&F);
    F.numberofpolygons = 1;
    F.polygonlist = new tetgenio::polygon[1];
    tetgenio::polygon& P = F.polygonlist[0];
    tetgenio::init(&P);
    const bool box = f < 6;
    P.numberofvertices = box ? 4 : 3;
    P.vertexlist = new int[std::size_t(P.numberofvertices)];
    for(int q = 0; q < P.numberofvertices; ++q)
      P.vertexlist[q] = box ? int(input.corner[std::size_t(side[f][q])])
                            : int(input.triangles[std::size_t(f - 6)][std::size_t(q)]);
    in.facetmarkerlist[f] = box ? 1 : 2;
  }
}

// TetGen's tetrahedralize() on `in` with `switches`: a PLC (-p) directly; a
// point set as a plain Delaunay tetrahedralization, then refined with the
// switches when they ask for it (-r), the sizes set again on the Delaunay
// mesh. Returns an empty string on success, else why it failed.
inline std::string call_tetgen(tetgenio& in, const std::string& switches, const std::vector<double>& sizes,
                               double far_size, tetgenio& out)
{
  // -J: no jettison. TetGen would otherwise drop the points it finds
  // duplicate or unused and renumber the others, and the input points must
  // keep their indices (their distances and inside verdicts are known).
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('J');
  sw.push_back('\0');
  tetgenio delaunay;
  try {
    if(switches.find('p') != std::string::npos) {
      tetrahedralize(sw.data(), &in, &out);
    } else {
      char plain[] = "QJ";
      if(switches.find('r') == std::string::npos) {
        tetrahedralize(plain, &in, &out);
      } else {
        tetrahedralize(plain, &in, &delaunay);
        set_point_sizes(delaunay, sizes, far_size);
        tetrahedralize(sw.data(), &delaunay, &out);
      }
    }
  } catch(int code) {
    return "TetGen failed with code " + std::to_string(code) +
           (code == 3 ? " (self-intersecting or overlapping facets)" : code == 1 ? " (out of memory)" : "");
  } catch(const std::exception& e) {
    return std::string("TetGen failed: ") + e.what();
  }
  return std::string();
}

// TetGen's output as flat arrays: only the points of some tetrahedron are
// kept (TetGen lists unused and duplicate input points too), renumbered in
// their order. Returns an empty string on success, else what is wrong.
inline std::string read_tetgen_output(const tetgenio& in, const tetgenio& out, Tetgen_mesh& result)
{
  if(out.numberoftetrahedra <= 0 || out.numberofcorners < 4)
    return "TetGen produced no tetrahedra";
  const std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> id(std::size_t(out.numberofpoints), unused);
  result.xyz.clear();
  result.origin.clear();
  result.xyz.reserve(3 * std::size_t(out.numberofpoints));
  result.tetrahedra.resize(4 * std::size_t(out.numberoftetrahedra));
  const int nc = out.numberofcorners;
  for(int t = 0; t < out.numberoftetrahedra; ++t)
    for(int q = 0; q < 4; ++q) {
      const int v = out.tetrahedronlist[std::size_t(t) * std::size_t(nc) + std::size_t(q)] - out.firstnumber;
      if(v < 0 || v >= out.numberofpoints)
        return "TetGen returned a tetrahedron with an invalid vertex";
      if(id[std::size_t(v)] == unused) {
        id[std::size_t(v)] = std::uint32_t(result.xyz.size() / 3);
        // An input point keeps its index (-J) and its coordinates; anything
        // else counts as a point TetGen added.
        const bool input_point = v < in.numberofpoints && std::equal(out.pointlist + 3 * std::size_t(v),
                                                                     out.pointlist + 3 * std::size_t(v) + 3,
                                                                     in.pointlist + 3 * std::size_t(v));
        result.origin.push_back(input_point ? std::uint32_t(v) : added_point);
        result.xyz.insert(result.xyz.end(), out.pointlist + 3 * std::size_t(v), out.pointlist + 3 * std::size_t(v) + 3);
      }
      result.tetrahedra[4 * std::size_t(t) + std::size_t(q)] = id[std::size_t(v)];
    }
  return std::string();
}

// Runs TetGen in this process; returns an empty string on success, else why
// it failed.
inline std::string run_tetgen_here(const Tetgen_input& input, const std::string& switches, Tetgen_mesh& result)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(input.xyz.size() / 3);
  in.pointlist = new REAL[input.xyz.size()];
  std::copy(input.xyz.begin(), input.xyz.end(), in.pointlist);
  const double far_size = input.sizes.empty() ? 0 : *std::max_element(input.sizes.begin(), input.sizes.end());
  set_point_sizes(in, input.sizes, far_size);
  if(switches.find('p') != std::string::npos)
    set_plc_facets(in, input);
  const Phase_clock tetgen;
  const std::string error = call_tetgen(in, switches, input.sizes, far_size, out);
  if(!error.empty())
    return error;
  result.tetgen_seconds = tetgen.seconds();
  return read_tetgen_output(in, out, result);
}

#if defined(__unix__) || defined(__APPLE__)
// Moves n bytes at p through a pipe, `step(p, n)` being one ::read or
// ::write (or 0 to give up): repeated until all are moved, and after EINTR.
template <class Step>
bool move_all(char* p, std::size_t n, Step&& step)
{
  while(n > 0) {
    const ssize_t moved = step(p, n);
    if(moved < 0 && errno == EINTR)
      continue;
    if(moved <= 0)
      return false;
    p += moved;
    n -= std::size_t(moved);
  }
  return true;
}

inline bool write_all(int fd, const void* data, std::size_t n)
{
  return move_all(static_cast<char*>(const_cast<void*>(data)), n,
                  [fd](char* p, std::size_t k) { return ::write(fd, p, k); });
}

// Reads n bytes unless the deadline passes first (then sets timed_out).
inline bool read_all(int fd, void* data, std::size_t n, std::chrono::steady_clock::time_point deadline,
                     bool& timed_out)
{
  return move_all(static_cast<char*>(data), n, [&](char* p, std::size_t k) -> ssize_t {
    for(;;) { // wait for data, re-checking the deadline every second
      const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if(left.count() <= 0) {
        timed_out = true;
        return 0;
      }
      pollfd pfd{fd, POLLIN, 0};
      const int ready = ::poll(&pfd, 1, int(std::min<long long>(left.count(), 1000)));
      if(ready > 0)
        return ::read(fd, p, k);
      if(ready < 0 && errno != EINTR)
        return -1;
    }
  });
}

// The child's side: default signal handling, TetGen, the result through
// `fd` (sizes, TetGen's time and the error message, then the mesh), exit.
[[noreturn]] inline void run_tetgen_child(int fd, const Tetgen_input& input, const std::string& switches,
                                          Tetgen_mesh& result)
{
  for(int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL})
    std::signal(sig, SIG_DFL);
  std::string error;
  try {
    error = run_tetgen_here(input, switches, result);
  } catch(...) {
    error = "TetGen failed (exception)";
  }
  if(!error.empty())
    result.clear();
  const std::uint64_t head[3] = {std::uint64_t(error.size()), std::uint64_t(result.xyz.size()),
                                 std::uint64_t(result.tetrahedra.size())};
  bool ok = write_all(fd, head, sizeof(head)) && write_all(fd, &result.tetgen_seconds, sizeof(double)) &&
            write_all(fd, error.data(), error.size());
  if(ok && error.empty())
    ok = write_all(fd, result.xyz.data(), result.xyz.size() * sizeof(double)) &&
         write_all(fd, result.tetrahedra.data(), result.tetrahedra.size() * sizeof(std::uint32_t)) &&
         write_all(fd, result.origin.data(), result.origin.size() * sizeof(std::uint32_t));
  ::close(fd);
  ::_exit(ok ? 0 : 1);
}

// This process's side: what the child sends, read until `deadline`. Returns
// whether all of it came; `error` is TetGen's.
inline bool receive_tetgen_mesh(int fd, std::chrono::steady_clock::time_point deadline, Tetgen_mesh& result,
                                std::string& error, bool& timed_out)
{
  std::uint64_t head[3] = {0, 0, 0};
  bool ok = read_all(fd, head, sizeof(head), deadline, timed_out) &&
            read_all(fd, &result.tetgen_seconds, sizeof(double), deadline, timed_out) &&
            head[0] < (std::uint64_t(1) << 20) && head[1] < (std::uint64_t(1) << 36) &&
            head[2] < (std::uint64_t(1) << 36);
  if(ok) {
    error.resize(std::size_t(head[0]));
    ok = read_all(fd, &error[0], error.size(), deadline, timed_out);
  }
  if(ok && error.empty()) {
    result.xyz.resize(std::size_t(head[1]));
    result.tetrahedra.resize(std::size_t(head[2]));
    result.origin.resize(std::size_t(head[1] / 3));
    ok = head[1] % 3 == 0 &&
         read_all(fd, result.xyz.data(), result.xyz.size() * sizeof(double), deadline, timed_out) &&
         read_all(fd, result.tetrahedra.data(), result.tetrahedra.size() * sizeof(std::uint32_t), deadline,
                  timed_out) &&
         read_all(fd, result.origin.data(), result.origin.size() * sizeof(std::uint32_t), deadline, timed_out);
  }
  return ok;
}

inline void wait_for_child(pid_t pid, int& status)
{
  while(::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}
#endif

// Runs TetGen in a child process where fork() is available (see the top of
// this header): the child is killed after `time_limit` seconds, not counting
// `while_waiting()`, which this process runs (on this thread, after the
// fork) while the child computes; where there is no child it runs first.
// Returns an empty string on success, else why TetGen failed.
template <class WhileWaiting>
std::string run_tetgen(const Tetgen_input& input, const std::string& switches, Tetgen_mesh& result,
                       double time_limit, WhileWaiting&& while_waiting)
{
#if defined(__unix__) || defined(__APPLE__)
  int fd[2];
  if(::pipe(fd) != 0) {
    while_waiting();
    return run_tetgen_here(input, switches, result);
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if(pid < 0) {
    ::close(fd[0]);
    ::close(fd[1]);
    while_waiting();
    return run_tetgen_here(input, switches, result);
  }
  if(pid == 0) {
    ::close(fd[0]);
    run_tetgen_child(fd[1], input, switches, result);
  }
  ::close(fd[1]);
  int status = 0;
  const auto started = std::chrono::steady_clock::now();
  try {
    while_waiting();
  } catch(...) {
    ::close(fd[0]);
    ::kill(pid, SIGKILL);
    wait_for_child(pid, status);
    throw;
  }
  const auto waited = std::chrono::steady_clock::now() - started;
  const auto deadline = started + waited +
                        std::chrono::milliseconds(static_cast<long long>(std::min(time_limit, 1e9) * 1000));
  bool timed_out = false;
  std::string error;
  const bool ok = receive_tetgen_mesh(fd[0], deadline, result, error, timed_out);
  ::close(fd[0]);
  if(timed_out)
    ::kill(pid, SIGKILL);
  wait_for_child(pid, status);
  if(timed_out) {
    char limit[32];
    std::snprintf(limit, sizeof(limit), "%g", time_limit);
    return std::string("TetGen did not finish within ") + limit + " s (stopped)";
  }
  if(WIFSIGNALED(status))
    return "TetGen gave up and crashed (signal " + std::to_string(WTERMSIG(status)) +
           "; it rejects self-intersecting or degenerate facets)";
  if(!ok)
    return "TetGen's process ended without a mesh";
  return error;
#else
  (void)time_limit;
  while_waiting();
  return run_tetgen_here(input, switches, result);
#endif
}

} // namespace internal
} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_INTERNAL_TETGEN_PROCESS_H
