// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline for a tetrahedral shape (a triangulated ball with a
// value per vertex, e.g. from tetrahedralize_mesh()): Step 1 (lower-star
// filtration of value - iso or iso - value), Step 2 (Algorithm 1 towards a
// target) and Step 3 (localized refinement and Marching Tetrahedra), then the
// checks of the mesh, whose solid must have the Betti numbers of the shape
// complex. It takes and returns the same option and result types as
// simplify_volume(), so both pipelines report alike.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H

#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/contour_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>
#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

template <class Index, class KPoint, class Measure>
void simplify_tetrahedral_impl(const Simplicial_complex<KPoint>& K, const std::vector<double>& values,
                               const Volume_simplification_options& opt, const Measure& measure,
                               Volume_simplification_result& r, Simplicial_contouring_statistics& cstats)
{
  Phase_report<Volume_simplification_options, Volume_simplification_result> phase(opt, r);
  // Steps 1 to 3; the tetrahedron counts go into the cube counters.
  run_shape_pipeline<Index>(K, values, opt, measure, r, phase,
                     [&](const Filtration<Index>& G, const Contouring_options& copt, const std::vector<double>& f,
                         Volume_simplification_result& out) {
                       cstats = contour_simplicial_shape(K, G, f, out.mesh, copt);
                       out.contouring.cubes_visited = cstats.tetrahedra_visited;
                       out.contouring.refined_cubes = cstats.refined_tetrahedra;
                       out.contouring.table_cubes = cstats.tetrahedra_visited - cstats.refined_tetrahedra;
                       out.contouring.nontrivial_cells = cstats.nontrivial_cells;
                       out.contouring.vertices = cstats.vertices;
                       out.contouring.faces = cstats.faces;
                       out.contouring.rejected_faces = cstats.rejected_faces;
                       return std::to_string(cstats.vertices) + " vertices, " + std::to_string(cstats.faces) +
                              " faces, " + std::to_string(cstats.nontrivial_cells) + " nontrivial cells refined";
                     });
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the topology of the shape {value < iso} (or > iso, see
/// `Volume_simplification_options::inside`) on a tetrahedral complex, e.g.
/// the output of `tetrahedralize_mesh()`, and extracts a closed manifold mesh
/// of the result with `contour_simplicial_shape()`, checked with
/// `check_mesh()`. The options and the result are those of
/// `simplify_volume()`, shared by both pipelines: `grid` stays zero, and the
/// cube counts of `Volume_simplification_result::contouring` hold the
/// tetrahedron counts (`cubes_visited`: tetrahedra with an inside vertex,
/// `refined_cubes`: refined tetrahedra, `table_cubes`: the others).
///
/// \param K a triangulated 3-ball (pure, every triangle in one or two tetrahedra)
/// \param values one value per vertex of `K`
/// \param options iso value and side, target, measure, iterations, phases
/// \param contouring_statistics when not null, receives the detailed counts of the contouring
/// \throws Invalid_input when `K` is not 3D, the number of values is not
///         the number of vertices, a value or the iso value is not finite, or
///         `K` is not a triangulated 3-ball as the contouring requires.
template <class KPoint>
Volume_simplification_result simplify_tetrahedral_shape(const Simplicial_complex<KPoint>& K,
                                                        const std::vector<double>& values,
                                                        const Volume_simplification_options& options,
                                                        Simplicial_contouring_statistics* contouring_statistics = nullptr)
{
  const std::string who = "simplify_tetrahedral_shape: ";
  if(K.dimension() != 3)
    throw Invalid_input(who + "a 3D complex is needed (this one has dimension " + std::to_string(K.dimension()) + ")");
  if(std::uint64_t(values.size()) != std::uint64_t(K.number_of_vertices()))
    throw Invalid_input(who + std::to_string(values.size()) + " values for " + std::to_string(K.number_of_vertices()) +
                        " vertices");
  for(std::size_t v = 0; v < values.size(); ++v)
    if(!std::isfinite(values[v]))
      throw Invalid_input(who + "the value of vertex " + std::to_string(v) + " is not finite");
  if(!std::isfinite(options.iso))
    throw Invalid_input(who + "the iso value is not finite");
  Volume_simplification_result r;
  Simplicial_contouring_statistics cstats;
  auto run = [&](auto index_tag) {
    using Index = decltype(index_tag);
    internal::with_measure(options.measure, [&](const auto& measure) {
      internal::simplify_tetrahedral_impl<Index>(K, values, options, measure, r, cstats);
    });
  };
  if(std::uint64_t(K.number_of_cells()) < std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
    run(std::uint32_t());
  else
    run(std::uint64_t());
  if(contouring_statistics)
    *contouring_statistics = cstats;
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H
