// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Step 1 for meshes, the tetrahedral path: a triangle soup becomes a
// tetrahedralized box (a ball, as the algorithms require) with one value per
// vertex, negative inside the solid.
//
// Method. The soup's triangles are the constrained facets of a PLC inside
// its bounding box enlarged by a margin (8 corners, 6 square facets), and
// TetGen 1.5 builds a constrained quality tetrahedralization of it (-p, -q
// radius-edge bound, -a maximum volume from `resolution`, -Q quiet), so the
// surface is made of faces of the complex. TetGen rejects self-intersecting
// or badly degenerate PLCs (in library mode it throws an int, and version
// 1.5 then crashes freeing its memory twice, so on POSIX systems TetGen runs
// in a forked child process that sends the mesh back through a pipe): then the
// surface points and the box are tetrahedralized without constraints
// (Delaunay with the same quality and volume bounds) and the result says
// which path was taken and why. Values: the unsigned distance to the soup
// (AABB tree of its triangles), negated where the caller's inside test says
// inside, minus a small offset so that vertices on the surface are inside.
//
// Cost: TetGen's, plus one AABB distance query per vertex and one call of
// the inside test on all vertices.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRALIZE_MESH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRALIZE_MESH_H

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <tetgen.h>

#if defined(__unix__) || defined(__APPLE__)
#include <cerrno>
#include <csignal>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `tetrahedralize_mesh()`.
struct Tetrahedralization_options
{
  /// Target number of tetrahedron edge lengths along the longest side of the
  /// enlarged box; the maximum tetrahedron volume is that of a regular
  /// tetrahedron of this edge length (at least 1).
  double resolution = 64;
  /// The box is the bounding box of the soup enlarged on every side by this
  /// fraction of its longest side (> 0).
  double margin = 0.1;
  /// TetGen's radius-edge ratio bound (-q); at least 1.1 (TetGen may not
  /// terminate below about 1.0).
  double radius_edge_ratio = 1.414;
  /// The offset subtracted from every value so that vertices on the surface
  /// are inside; negative (default) for `delta_fraction` times the mean edge
  /// length of the tetrahedralization.
  double delta = -1;
  /// See `delta` (> 0).
  double delta_fraction = 1e-2;
  /// Skip the constrained tetrahedralization and use the Delaunay fallback
  /// directly (for tests and for soups known to be self-intersecting).
  bool force_delaunay = false;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Which tetrahedralization `tetrahedralize_mesh()` built.
enum class Tetrahedralization_path
{
  constrained, ///< TetGen with the soup's triangles as constrained facets
  delaunay     ///< TetGen without constraints (the soup's points and the box)
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `tetrahedralize_mesh()` did.
struct Tetrahedralization_statistics
{
  std::size_t vertices = 0;                ///< vertices of the complex
  std::size_t tetrahedra = 0;              ///< tetrahedra of the complex
  std::size_t input_triangles = 0;         ///< non-degenerate soup triangles given to TetGen as facets
  double seconds = 0;                      ///< wall-clock time, all included
  Tetrahedralization_path path = Tetrahedralization_path::constrained; ///< the path taken
  std::string fallback_reason;             ///< why the Delaunay path was taken (empty otherwise)
  std::string switches;                    ///< the TetGen switches of the path taken (the Delaunay path refines a plain `Q` run with them)
  double delta = 0;                        ///< the offset subtracted from the values
  double mean_edge_length = 0;             ///< of the tetrahedralization
  std::array<double, 6> box{{0, 0, 0, 0, 0, 0}}; ///< the enlarged box: xmin, ymin, zmin, xmax, ymax, zmax
};

/// \ingroup PkgTopologicalSimplificationShapes
/// A tetrahedralized box with a value per vertex: the input of
/// `simplify_tetrahedral_shape()`.
struct Tetrahedral_shape
{
  /// The point type: EPICK points.
  using Point = Triangle_soup::Point;
  /// The complex type.
  using Complex = Simplicial_complex<Point>;

  /// Assembles a shape.
  Tetrahedral_shape(Complex c, std::vector<double> v, Tetrahedralization_statistics s)
    : complex(std::move(c)), values(std::move(v)), statistics(std::move(s))
  {}

  Complex complex;                          ///< the 3D complex (all faces), a triangulated ball
  std::vector<double> values;               ///< one per vertex, negative inside
  Tetrahedralization_statistics statistics; ///< what was done
};

namespace internal {

// Raw output of one TetGen run.
struct Tetgen_mesh
{
  std::vector<Triangle_soup::Point> points;
  std::vector<std::uint32_t> tetrahedra; // 4 per tetrahedron
};

// Runs TetGen in this process; returns an empty string on success, else why
// it failed.
inline std::string run_tetgen_here(const std::vector<double>& xyz, const std::vector<Triangle_soup::Triangle>& triangles,
                              const std::array<std::uint32_t, 8>& corner, const std::string& switches,
                              Tetgen_mesh& result)
{
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = int(xyz.size() / 3);
  in.pointlist = new REAL[xyz.size()];
  std::copy(xyz.begin(), xyz.end(), in.pointlist);
  const bool plc = switches.find('p') != std::string::npos;
  if(plc) {
    // The six sides of the box (corner bit a set: maximum along axis a) and the triangles.
    static const int side[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
    in.numberoffacets = int(6 + triangles.size());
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
        P.vertexlist[q] = box ? int(corner[std::size_t(side[f][q])]) : int(triangles[std::size_t(f - 6)][std::size_t(q)]);
      in.facetmarkerlist[f] = box ? 1 : 2;
    }
  }
  std::vector<char> sw(switches.begin(), switches.end());
  sw.push_back('\0');
  tetgenio delaunay;
  try {
    if(plc) {
      tetrahedralize(sw.data(), &in, &out);
    } else { // quality refinement (-r) of the Delaunay tetrahedralization
      char plain[] = "Q";
      tetrahedralize(plain, &in, &delaunay);
      tetrahedralize(sw.data(), &delaunay, &out);
    }
  } catch(int code) {
    return "TetGen failed with code " + std::to_string(code) +
           (code == 3 ? " (self-intersecting or overlapping facets)" : code == 1 ? " (out of memory)" : "");
  } catch(const std::exception& e) {
    return std::string("TetGen failed: ") + e.what();
  }
  if(out.numberoftetrahedra <= 0 || out.numberofcorners < 4)
    return "TetGen produced no tetrahedra";
  // Only the points of some tetrahedron are kept (TetGen lists unused and
  // duplicate input points too), renumbered in their order.
  const std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> id(std::size_t(out.numberofpoints), unused);
  result.points.clear();
  result.tetrahedra.resize(4 * std::size_t(out.numberoftetrahedra));
  const int nc = out.numberofcorners;
  for(int t = 0; t < out.numberoftetrahedra; ++t)
    for(int q = 0; q < 4; ++q) {
      const int v = out.tetrahedronlist[std::size_t(t) * std::size_t(nc) + std::size_t(q)] - out.firstnumber;
      if(v < 0 || v >= out.numberofpoints)
        return "TetGen returned a tetrahedron with an invalid vertex";
      if(id[std::size_t(v)] == unused) {
        id[std::size_t(v)] = std::uint32_t(result.points.size());
        result.points.emplace_back(out.pointlist[3 * v], out.pointlist[3 * v + 1], out.pointlist[3 * v + 2]);
      }
      result.tetrahedra[4 * std::size_t(t) + std::size_t(q)] = id[std::size_t(v)];
    }
  return std::string();
}

#if defined(__unix__) || defined(__APPLE__)
// Writes or reads all of a buffer through a pipe.
inline bool write_all(int fd, const void* data, std::size_t n)
{
  const char* p = static_cast<const char*>(data);
  while(n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if(w < 0 && errno == EINTR)
      continue;
    if(w <= 0)
      return false;
    p += w;
    n -= std::size_t(w);
  }
  return true;
}

inline bool read_all(int fd, void* data, std::size_t n)
{
  char* p = static_cast<char*>(data);
  while(n > 0) {
    const ssize_t r = ::read(fd, p, n);
    if(r < 0 && errno == EINTR)
      continue;
    if(r <= 0)
      return false;
    p += r;
    n -= std::size_t(r);
  }
  return true;
}
#endif

// Runs TetGen in a child process where fork() is available: TetGen 1.5
// frees its memory twice when it gives up in library mode (terminatetetgen
// frees it, then the destructor does), which crashes the process, so a
// failure must not happen in ours. The child sends the mesh through a pipe.
inline std::string run_tetgen(const std::vector<double>& xyz, const std::vector<Triangle_soup::Triangle>& triangles,
                              const std::array<std::uint32_t, 8>& corner, const std::string& switches,
                              Tetgen_mesh& result)
{
#if defined(__unix__) || defined(__APPLE__)
  int fd[2];
  if(::pipe(fd) != 0)
    return run_tetgen_here(xyz, triangles, corner, switches, result);
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if(pid < 0) {
    ::close(fd[0]);
    ::close(fd[1]);
    return run_tetgen_here(xyz, triangles, corner, switches, result);
  }
  if(pid == 0) { // the child: default signal handling, run, send, exit
    ::close(fd[0]);
    for(int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL})
      std::signal(sig, SIG_DFL);
    int status = 0;
    std::string error;
    try {
      error = run_tetgen_here(xyz, triangles, corner, switches, result);
    } catch(...) {
      error = "TetGen failed (exception)";
    }
    const std::uint64_t head[3] = {std::uint64_t(error.size()), std::uint64_t(result.points.size()),
                                   std::uint64_t(result.tetrahedra.size())};
    bool ok = write_all(fd[1], head, sizeof(head)) && write_all(fd[1], error.data(), error.size());
    if(ok && error.empty()) {
      std::vector<double> p(3 * result.points.size());
      for(std::size_t i = 0; i < result.points.size(); ++i)
        for(int a = 0; a < 3; ++a)
          p[3 * i + std::size_t(a)] = result.points[i][a];
      ok = write_all(fd[1], p.data(), p.size() * sizeof(double)) &&
           write_all(fd[1], result.tetrahedra.data(), result.tetrahedra.size() * sizeof(std::uint32_t));
    }
    status = ok ? 0 : 1;
    ::close(fd[1]);
    ::_exit(status);
  }
  ::close(fd[1]);
  std::uint64_t head[3] = {0, 0, 0};
  std::string error;
  bool ok = read_all(fd[0], head, sizeof(head)) && head[0] < (std::uint64_t(1) << 20);
  if(ok) {
    error.resize(std::size_t(head[0]));
    ok = read_all(fd[0], &error[0], error.size());
  }
  if(ok && error.empty()) {
    std::vector<double> p(std::size_t(3 * head[1]));
    result.tetrahedra.resize(std::size_t(head[2]));
    ok = read_all(fd[0], p.data(), p.size() * sizeof(double)) &&
         read_all(fd[0], result.tetrahedra.data(), result.tetrahedra.size() * sizeof(std::uint32_t));
    result.points.clear();
    result.points.reserve(std::size_t(head[1]));
    for(std::size_t i = 0; ok && i < std::size_t(head[1]); ++i)
      result.points.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  }
  ::close(fd[0]);
  int status = 0;
  while(::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if(WIFSIGNALED(status))
    return "TetGen gave up and crashed (signal " + std::to_string(WTERMSIG(status)) +
           "; it rejects self-intersecting or degenerate facets)";
  if(!ok)
    return "TetGen's process ended without a mesh";
  return error;
#else
  return run_tetgen_here(xyz, triangles, corner, switches, result);
#endif
}

inline std::string format_number(double x)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.10g", x);
  return buffer;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Tetrahedralizes the enlarged bounding box of `soup` with the soup's
/// triangles as constrained facets (TetGen), falling back to an
/// unconstrained Delaunay tetrahedralization of the soup's points and the box
/// when TetGen rejects the facets (see the top of this header), and computes
/// the value of every vertex: its distance to the soup, negated where
/// `inside` says inside, minus `delta`.
///
/// \tparam InsideTest a callable taking `const std::vector<Triangle_soup::Point>&`
///         and returning `std::vector<char>` of the same size (non-zero: inside
///         the solid), e.g. generalized winding numbers, or
///         `CGAL::Side_of_triangle_mesh` on a closed mesh.
/// \returns the complex (a triangulated ball: Euler characteristic 1), the
///          values and statistics, including the path taken.
/// \throws Invalid_input on an empty soup, an index out of range, a
///         non-finite point, a soup without a non-degenerate triangle, bad
///         options, an inside test returning the wrong number of answers, or
///         when both tetrahedralizations fail or the result is not a ball.
template <class InsideTest>
Tetrahedral_shape tetrahedralize_mesh(const Triangle_soup& soup, InsideTest inside,
                                      const Tetrahedralization_options& options = Tetrahedralization_options())
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point = Triangle_soup::Point;
  const auto t_start = std::chrono::steady_clock::now();
  const std::string who = "tetrahedralize_mesh: ";
  if(!(options.resolution >= 1) || !std::isfinite(options.resolution))
    throw Invalid_input(who + "resolution must be a finite number >= 1");
  if(!(options.margin > 0) || !std::isfinite(options.margin))
    throw Invalid_input(who + "margin must be a finite number > 0");
  if(!(options.radius_edge_ratio >= 1.1) || !std::isfinite(options.radius_edge_ratio))
    throw Invalid_input(who + "radius_edge_ratio must be a finite number >= 1.1");
  if(!(options.delta_fraction > 0) || !std::isfinite(options.delta_fraction))
    throw Invalid_input(who + "delta_fraction must be a finite number > 0");
  if(!std::isfinite(options.delta))
    throw Invalid_input(who + "delta must be finite");
  if(soup.points.empty() || soup.triangles.empty())
    throw Invalid_input(who + "the triangle soup is empty");
  if(soup.points.size() >= std::size_t(1) << 30)
    throw Invalid_input(who + "the soup has too many points for TetGen (" + std::to_string(soup.points.size()) + ")");

  // Bounding box and the enlarged box.
  double lo[3], hi[3];
  for(int a = 0; a < 3; ++a) {
    lo[a] = std::numeric_limits<double>::infinity();
    hi[a] = -lo[a];
  }
  for(std::size_t i = 0; i < soup.points.size(); ++i) {
    const Point& p = soup.points[i];
    for(int a = 0; a < 3; ++a) {
      const double x = CGAL::to_double(p[a]);
      if(!std::isfinite(x))
        throw Invalid_input(who + "point " + std::to_string(i) + " of the soup is not finite");
      lo[a] = std::min(lo[a], x);
      hi[a] = std::max(hi[a], x);
    }
  }
  double longest = 0;
  for(int a = 0; a < 3; ++a)
    longest = std::max(longest, hi[a] - lo[a]);
  if(!(longest > 0))
    throw Invalid_input(who + "all points of the soup coincide");
  Tetrahedralization_statistics stats;
  for(int a = 0; a < 3; ++a) {
    lo[a] -= options.margin * longest;
    hi[a] += options.margin * longest;
    stats.box[std::size_t(a)] = lo[a];
    stats.box[std::size_t(a) + 3] = hi[a];
  }
  const double box_longest = longest * (1 + 2 * options.margin);

  // Non-degenerate triangles (the facets and the distance primitives).
  std::vector<Triangle_soup::Triangle> triangles;
  std::vector<K::Triangle_3> primitives;
  triangles.reserve(soup.triangles.size());
  primitives.reserve(soup.triangles.size());
  for(std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto& T = soup.triangles[t];
    for(int q = 0; q < 3; ++q)
      if(std::size_t(T[std::size_t(q)]) >= soup.points.size())
        throw Invalid_input(who + "triangle " + std::to_string(t) + " has vertex " + std::to_string(T[std::size_t(q)]) +
                            ", out of range: the soup has " + std::to_string(soup.points.size()) + " points");
    const Point &p = soup.points[T[0]], &q = soup.points[T[1]], &r = soup.points[T[2]];
    if(CGAL::collinear(p, q, r))
      continue;
    triangles.push_back(T);
    primitives.emplace_back(p, q, r);
  }
  if(triangles.empty())
    throw Invalid_input(who + "every triangle of the soup is degenerate");
  stats.input_triangles = triangles.size();

  // TetGen input points: the soup's points, then the 8 box corners.
  std::vector<double> xyz;
  xyz.reserve(3 * (soup.points.size() + 8));
  for(const Point& p : soup.points)
    for(int a = 0; a < 3; ++a)
      xyz.push_back(CGAL::to_double(p[a]));
  std::array<std::uint32_t, 8> corner;
  for(std::uint32_t c = 0; c < 8; ++c) {
    corner[c] = std::uint32_t(xyz.size() / 3);
    for(int a = 0; a < 3; ++a)
      xyz.push_back((c >> a & 1u) ? hi[a] : lo[a]);
  }

  const double h = box_longest / options.resolution;
  const double max_volume = h * h * h / (6 * std::sqrt(2.0));
  const std::string quality = "q" + internal::format_number(options.radius_edge_ratio) + "a" +
                              internal::format_number(max_volume) + "Q";
  internal::Tetgen_mesh mesh;
  std::string error = "forced by the options";
  if(!options.force_delaunay) {
    stats.switches = "p" + quality;
    error = internal::run_tetgen(xyz, triangles, corner, stats.switches, mesh);
  }
  if(!error.empty()) {
    stats.path = Tetrahedralization_path::delaunay;
    stats.fallback_reason = error;
    stats.switches = "r" + quality;
    const std::string second = internal::run_tetgen(xyz, triangles, corner, stats.switches, mesh);
    if(!second.empty())
      throw Invalid_input(who + "the constrained tetrahedralization failed (" + error +
                          ") and so did the Delaunay fallback (" + second + ")");
  }

  // Values.
  using Primitive = CGAL::AABB_triangle_primitive<K, typename std::vector<K::Triangle_3>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Tree tree(primitives.cbegin(), primitives.cend());
  tree.accelerate_distance_queries();
  const std::vector<char> in = inside(static_cast<const std::vector<Point>&>(mesh.points));
  if(in.size() != mesh.points.size())
    throw Invalid_input(who + "the inside test returned " + std::to_string(in.size()) + " answers for " +
                        std::to_string(mesh.points.size()) + " points");
  double edge_sum = 0;
  static const int edge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for(std::size_t t = 0; t < mesh.tetrahedra.size(); t += 4)
    for(const auto& e : edge)
      edge_sum += std::sqrt(CGAL::to_double(
        CGAL::squared_distance(mesh.points[mesh.tetrahedra[t + std::size_t(e[0])]],
                               mesh.points[mesh.tetrahedra[t + std::size_t(e[1])]])));
  stats.mean_edge_length = edge_sum / double(6 * (mesh.tetrahedra.size() / 4));
  stats.delta = options.delta >= 0 ? options.delta : options.delta_fraction * stats.mean_edge_length;
  std::vector<double> values(mesh.points.size());
  for(std::size_t v = 0; v < mesh.points.size(); ++v) {
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(mesh.points[v])));
    values[v] = (in[v] ? -d : d) - stats.delta;
  }

  Simplex_array tets{3, std::move(mesh.tetrahedra)};
  Simplicial_complex<Point> complex(std::vector<Simplex_array>{std::move(tets)}, std::move(mesh.points));
  const long long chi = complex.euler_characteristic();
  if(chi != 1)
    throw Invalid_input(who + "the tetrahedralization is not a ball (Euler characteristic " + std::to_string(chi) +
                        ", expected 1)");
  stats.vertices = std::size_t(complex.number_of_vertices());
  stats.tetrahedra = std::size_t(complex.number_of_cells(3));
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return Tetrahedral_shape(std::move(complex), std::move(values), std::move(stats));
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_TETRAHEDRALIZE_MESH_H
