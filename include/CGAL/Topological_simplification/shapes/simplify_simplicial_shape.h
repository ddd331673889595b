// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline for a tetrahedral shape (a triangulated ball with a
// value per vertex: the output of tetrahedralize_mesh(), a CGAL
// Triangulation_3 through Triangulation_3_complex, any simplicial model of
// EmbeddedCellComplex): Step 1 (lower-star filtration of value - iso or
// iso - value), Step 2 (Algorithm 1 towards a target) and Step 3 (localized
// refinement and Marching Tetrahedra), then the checks of the mesh, whose
// solid must have the Betti numbers of the shape complex. It reports as
// simplify_volume() does (Shape_simplification_result).

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/contour_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

template <class Index, class Complex, class Measure>
void simplify_tetrahedral_impl(const Complex& K, const std::vector<double>& values, const Level_set& level_set,
                               const Shape_simplification_options& opt, const Measure& measure,
                               Shape_simplification_result& r, Simplicial_contouring_statistics& cstats)
{
  Phase_log log(r.phases, opt.progress);
  Shape_pipeline<Index, Complex, Measure> pipeline(K, values, level_set, opt, measure, r, log);
  pipeline([&](const Shape_cells& G, const Contouring_options& copt, const std::vector<double>& f,
               Shape_simplification_result& out, Contour_tracks* tracks) {
    cstats = contour_simplicial_shape(K, G, f, out.mesh, copt, tracks);
    out.contouring = cstats;
    return std::to_string(cstats.vertices) + " vertices, " + std::to_string(cstats.faces) + " faces, " +
           std::to_string(cstats.nontrivial_cells) + " nontrivial cells refined";
  });
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the topology of the shape `level_set` selects on a
/// tetrahedral complex (a triangulated 3-ball with a value per vertex, e.g.
/// the output of `tetrahedralize_mesh()` or a `Triangulation_3_complex`) and
/// extracts a closed manifold mesh of the result with
/// `contour_simplicial_shape()`, checked with `check_mesh()`. The result is
/// that of every shape pipeline; its contouring counts are in tetrahedra.
///
/// \tparam Complex a model of `EmbeddedCellComplex` whose cells are simplices
/// \param K a triangulated 3-ball (pure, every triangle in one or two tetrahedra)
/// \param values one value per vertex id of `K`
/// \param level_set the iso value and the side of it that is the shape
/// \param options target, measure, iterations, analysis only, contouring, progress
/// \param contouring_statistics when not null, receives the detailed counts of the contouring
/// \throws Invalid_input when `K` is not 3D, the number of values is not
///         the number of vertices, a value or the iso value is not finite,
///         `level_set.connectivity` is not `six`, or `K` is not a
///         triangulated 3-ball as the contouring requires.
template <class Complex>
Shape_simplification_result simplify_tetrahedral_shape(const Complex& K, const std::vector<double>& values,
                                                       const Level_set& level_set,
                                                       const Shape_simplification_options& options = {},
                                                       Simplicial_contouring_statistics* contouring_statistics = nullptr)
{
  check_embedded_cell_complex<Complex>();
  const std::string who = "simplify_tetrahedral_shape: ";
  if(K.dimension() != 3)
    throw Invalid_input(who + "a 3D complex is needed (this one has dimension " + std::to_string(K.dimension()) + ")");
  if(std::uint64_t(values.size()) != std::uint64_t(K.number_of_vertices()))
    throw Invalid_input(who + std::to_string(values.size()) + " values for " + std::to_string(K.number_of_vertices()) +
                        " vertices");
  for(std::size_t v = 0; v < values.size(); ++v)
    if(!std::isfinite(values[v]))
      throw Invalid_input(who + "the value of vertex " + std::to_string(v) + " is not finite");
  if(!std::isfinite(level_set.iso))
    throw Invalid_input(who + "the iso value is not finite");
  if(level_set.connectivity != Connectivity::six)
    throw Invalid_input(who + "Level_set::connectivity: twenty_six is a notion of voxel grids; a tetrahedral "
                              "shape is the lower-star one of its vertex values (six)");
  Shape_simplification_result r;
  Simplicial_contouring_statistics cstats;
  internal::with_index_type(std::uint64_t(K.number_of_cells()), [&](auto index_tag) {
    using Index = decltype(index_tag);
    internal::with_measure(options, [&](const auto& measure) {
      internal::simplify_tetrahedral_impl<Index>(K, values, level_set, options, measure, r, cstats);
    });
  });
  if(contouring_statistics)
    *contouring_statistics = cstats;
  return r;
}

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
/// \ingroup PkgTopologicalSimplificationShapes
/// \deprecated Use `simplify_tetrahedral_shape(K, values, Level_set{iso, inside}, options)`.
template <class Complex>
[[deprecated("use simplify_tetrahedral_shape(K, values, Level_set, Shape_simplification_options)")]]
Shape_simplification_result simplify_tetrahedral_shape(const Complex& K, const std::vector<double>& values,
                                                       const Volume_simplification_options& options,
                                                       Simplicial_contouring_statistics* contouring_statistics = nullptr)
{
  return simplify_tetrahedral_shape(K, values, Level_set{options.iso, options.inside}, options, contouring_statistics);
}
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_SIMPLICIAL_SHAPE_H
