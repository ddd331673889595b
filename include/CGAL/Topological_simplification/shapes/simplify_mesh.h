// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline for a triangle soup: repair a copy of the soup, build
// its generalized winding number once (the inside test: w >= 1/2), build the
// complex of the chosen kind around it (a TetGen tetrahedralization of the
// enlarged bounding box, or a signed distance grid), then run the matching
// pipeline (simplify_tetrahedral_shape() or simplify_volume()) with iso 0 and
// Inside::below. The solid is the winding-number solid, so open,
// self-intersecting and non-manifold soups still have one.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFY_MESH_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFY_MESH_H

#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>
#include <CGAL/Topological_simplification/shapes/io/Triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/mesh_to_volume.h>
#include <CGAL/Topological_simplification/shapes/repair_triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/simplify_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/shapes/Tetrahedral_shape.h>
#include <CGAL/Topological_simplification/shapes/winding_number.h>
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
#include <CGAL/Topological_simplification/shapes/tetrahedralize_mesh.h>
#endif

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The cell complex `simplify_mesh()` builds around a triangle soup.
enum class Mesh_complex
{
  tetrahedral, ///< a TetGen tetrahedralization of the enlarged bounding box (`tetrahedralize_mesh()`)
  cubical      ///< a signed distance grid (`signed_distance_volume()`)
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Whether this build has the tetrahedral route: TetGen was found and is
/// linked (the target `CGAL::Topological_simplification` then defines
/// `CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN`).
constexpr bool has_tetrahedral_mesh_route()
{
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
  return true;
#else
  return false;
#endif
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The default complex of `simplify_mesh()`: tetrahedral when the build has
/// TetGen (`has_tetrahedral_mesh_route()`), cubical otherwise.
constexpr Mesh_complex default_mesh_complex()
{
  return has_tetrahedral_mesh_route() ? Mesh_complex::tetrahedral : Mesh_complex::cubical;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// The name of a `Mesh_complex`: "tetrahedral" or "cubical".
inline std::string to_string(Mesh_complex c) { return c == Mesh_complex::cubical ? "cubical" : "tetrahedral"; }

/// \ingroup PkgTopologicalSimplificationShapes
/// The default `Mesh_simplification_options::resolution` of a complex: 64
/// for `Mesh_complex::tetrahedral` (tetrahedron edge lengths along the
/// longest side of the enlarged box, `Tetrahedralization_options::resolution`)
/// and 128 for `Mesh_complex::cubical` (grid cells along the longest side of
/// the soup's box, `Signed_distance_options::resolution`).
inline double default_mesh_resolution(Mesh_complex c) { return c == Mesh_complex::cubical ? 128 : 64; }

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `simplify_mesh()`.
struct Mesh_simplification_options
{
  /// The complex built around the soup (default: `default_mesh_complex()`).
  Mesh_complex complex = default_mesh_complex();
  /// The sampling density along the longest side of the box; 0 (default)
  /// for `default_mesh_resolution(complex)`. Tetrahedral: tetrahedron edge
  /// lengths, a finite number >= 1; cubical: grid cells, an integer from 2
  /// to 4096. It overrides the `resolution` of `tetrahedralization` and
  /// `signed_distance`.
  double resolution = 0;
  /// Accuracy of the generalized winding number (see `Fast_winding_number`);
  /// it overrides `signed_distance.beta`.
  double beta = 2;
  /// The repair of the copy of the soup.
  Soup_repair_options repair;
  /// The other options of the tetrahedral path (margin, quality, offset, forced Delaunay).
  Tetrahedralization_options tetrahedralization;
  /// The other options of the cubical path (margin cells, band width).
  Signed_distance_options signed_distance;
  /// Target, measure, iterations, analysis only (`simplify = false`),
  /// contouring and progress, shared by both pipelines (their level set is
  /// fixed: the values are negative inside the solid, iso 0, below).
  Shape_simplification_options simplification;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `simplify_mesh()` returns.
struct Mesh_simplification_result
{
  /// The result of the pipeline: Betti numbers of the input solid and of
  /// the simplified one, the mesh and its checks.
  Shape_simplification_result simplification;
  /// What the repair of the soup did.
  Soup_repair_report repair;
  /// The complex used.
  Mesh_complex complex = default_mesh_complex();
  /// The resolution used (after the default was applied).
  double resolution = 0;
  /// Nodes of the winding number hierarchy.
  std::size_t winding_nodes = 0;
  /// Tetrahedral path: what the tetrahedralization did, including the path taken.
  Tetrahedralization_statistics tetrahedralization;
  /// Cubical path: what the signed distance grid computation did.
  Signed_distance_report signed_distance;
  /// Cubical path: points per axis of the signed distance grid (before padding).
  std::array<std::uint64_t, 3> grid{{0, 0, 0}};
  /// Time per phase: "repair", "winding number", "tetrahedralization" or
  /// "signed distance", then the phases of the pipeline.
  std::vector<Pipeline_phase> phases;

  /// The target is reached and the mesh passed every check with the right topology.
  bool success() const { return simplification.success(); }
};

namespace internal {

// The options against their ranges and this build; the resolution with its
// default applied.
inline double checked_mesh_resolution(const Triangle_soup& soup, const Mesh_simplification_options& options)
{
  const std::string who = "simplify_mesh: ";
  if(options.complex == Mesh_complex::tetrahedral && !has_tetrahedral_mesh_route())
    throw Invalid_input(who + "the tetrahedral complex needs TetGen, and this program was built without TetGen; "
                              "use the cubical complex (Mesh_complex::cubical, --complex cubical)");
  const double resolution = options.resolution == 0 ? default_mesh_resolution(options.complex) : options.resolution;
  if(!std::isfinite(resolution) || resolution < 0)
    throw Invalid_input(who + "the resolution must be a finite number >= 0 (0: the default)");
  if(options.complex == Mesh_complex::cubical &&
     (resolution < 2 || resolution > 4096 || resolution != std::floor(resolution)))
    throw Invalid_input(who + "the resolution of the cubical complex must be an integer from 2 to 4096");
  if(options.complex == Mesh_complex::tetrahedral && resolution < 1)
    throw Invalid_input(who + "the resolution of the tetrahedral complex must be at least 1");
  if(!(options.beta > 0) || !std::isfinite(options.beta))
    throw Invalid_input(who + "beta must be finite and positive");
  if(soup.points.empty() || soup.triangles.empty())
    throw Invalid_input(who + "the triangle soup is empty");
  return resolution;
}

// The solid's values are negative inside: iso 0, below.
inline Level_set solid_level_set() { return Level_set{0, Inside::below}; }

#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
// The tetrahedral route: TetGen's tetrahedralization of the enlarged box,
// with the winding number as inside test, then the tetrahedral pipeline.
inline void simplify_mesh_on_tetrahedra(const Triangle_soup& repaired, const Fast_winding_number& winding,
                                        const Mesh_simplification_options& options, Mesh_simplification_result& r,
                                        Phase_log& log)
{
  Tetrahedralization_options topt = options.tetrahedralization;
  topt.resolution = r.resolution;
  auto inside = [&winding](const std::vector<Triangle_soup::Point>& points) {
    const std::vector<double> w = winding(points); // the batch: two threads on many points
    std::vector<char> in(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      in[i] = w[i] >= 0.5 ? 1 : 0;
    return in;
  };
  const Tetrahedral_shape shape = tetrahedralize_mesh(repaired, inside, topt);
  r.tetrahedralization = shape.statistics;
  const auto& st = shape.statistics;
  log.end_phase("tetrahedralization",
                std::to_string(st.vertices) + " vertices, " + std::to_string(st.tetrahedra) + " tetrahedra, " +
                  (st.path == Tetrahedralization_path::constrained ? std::string("constrained")
                                                                   : "Delaunay fallback (" + st.fallback_reason + ")"));
  r.simplification = simplify_tetrahedral_shape(shape.complex, shape.values, solid_level_set(), options.simplification);
}
#endif

// The cubical route: a signed distance grid, then the volume pipeline.
inline void simplify_mesh_on_grid(const Triangle_soup& repaired, const Fast_winding_number& winding,
                                  const Mesh_simplification_options& options, Mesh_simplification_result& r,
                                  Phase_log& log)
{
  Signed_distance_options sopt = options.signed_distance;
  sopt.resolution = std::uint64_t(r.resolution);
  sopt.beta = options.beta;
  const Scalar_volume volume = signed_distance_volume(repaired, winding, sopt, &r.signed_distance);
  r.grid = volume.size;
  log.end_phase("signed distance", std::to_string(r.grid[0]) + "x" + std::to_string(r.grid[1]) + "x" +
                                     std::to_string(r.grid[2]) + " grid, " +
                                     std::to_string(r.signed_distance.exact_distances) + " exact distances, " +
                                     std::to_string(r.signed_distance.inside_points) + " points inside");
  r.simplification = simplify_volume(volume, solid_level_set(), options.simplification);
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the topology of the solid bounded by a triangle soup (its
/// generalized winding number is at least 1/2) and extracts a closed
/// manifold mesh of the result, checked. A copy of `soup` is repaired with
/// `repair_triangle_soup()`; the winding number hierarchy of the repaired
/// soup is built once and used as the inside test of
/// `tetrahedralize_mesh()` (tetrahedral) or `signed_distance_volume()`
/// (cubical); then `simplify_tetrahedral_shape()` or `simplify_volume()`
/// runs with iso 0 and `Inside::below`. Every phase is timed and reported
/// through `options.simplification.progress`.
/// \param soup any triangle soup (open, non-manifold, self-intersecting, badly oriented)
/// \param options complex, resolution, winding number accuracy and the options of each step
/// \throws Invalid_input when the soup is empty or has no triangle of non-zero
///         area, an option is out of range, both tetrahedralizations fail, or
///         the tetrahedral complex is asked of a build without TetGen
///         (`has_tetrahedral_mesh_route()`).
inline Mesh_simplification_result simplify_mesh(const Triangle_soup& soup, const Mesh_simplification_options& options)
{
  Mesh_simplification_result r;
  r.complex = options.complex;
  r.resolution = internal::checked_mesh_resolution(soup, options);
  internal::Phase_log log(r.phases, options.simplification.progress);

  Triangle_soup repaired = soup;
  r.repair = repair_triangle_soup(repaired, options.repair);
  log.end_phase("repair", r.repair.to_string());
  if(repaired.triangles.empty())
    throw Invalid_input("simplify_mesh: no triangle of non-zero area is left after the repair");

  const Fast_winding_number winding(repaired, options.beta);
  r.winding_nodes = winding.number_of_nodes();
  log.end_phase("winding number",
                std::to_string(r.winding_nodes) + " nodes, beta " + std::to_string(options.beta).substr(0, 4));

  if(options.complex == Mesh_complex::cubical)
    internal::simplify_mesh_on_grid(repaired, winding, options, r, log);
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
  else
    internal::simplify_mesh_on_tetrahedra(repaired, winding, options, r, log);
#endif
  for(const auto& p : r.simplification.phases)
    r.phases.push_back(p);
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SHAPES_SIMPLIFY_MESH_H
