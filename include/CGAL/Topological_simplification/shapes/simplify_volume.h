// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline for a scalar volume: Step 1 (pad the grid with one
// layer of outside, lower-star filtration of value - iso or iso - value),
// Step 2 (Algorithm 1 towards a target) and Step 3 (contouring the
// simplified shape complex into a closed manifold mesh), then the checks of
// the mesh, whose solid must have the Betti numbers of the shape complex.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_VOLUME_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>
#include <CGAL/Topological_simplification/shapes/contour_cubical_shape.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

/// \ingroup PkgTopologicalSimplificationShapes
/// The geometric measures selectable at run time (the tool's `--measure`).
enum class Measure_kind
{
  time,        ///< `Time_measure`, the paper's default
  size,        ///< `Size_measure`
  prefer_cut,  ///< `Prefer_cut_measure`
  prefer_fill  ///< `Prefer_fill_measure`
};

/// \ingroup PkgTopologicalSimplificationShapes
/// Options of `simplify_volume()`.
struct Volume_simplification_options
{
  double iso = 0;                         ///< iso value
  Inside inside = Inside::below;          ///< which side of `iso` is the shape
  Target target;                          ///< what to keep (default: everything)
  Measure_kind measure = Measure_kind::time; ///< cost of cuts and fills
  std::size_t max_iterations = 1000;      ///< of Algorithm 1
  bool simplify = true;                   ///< false: only the input's persistence (analysis)
  bool contour = true;                    ///< extract and check the mesh
  /// Called with a line of progress at the end of each phase.
  std::function<void(const std::string&)> progress;
};

/// \ingroup PkgTopologicalSimplificationShapes
/// One timed phase of the pipeline.
struct Pipeline_phase
{
  std::string name; ///< e.g. "filtration", "simplification", "contouring", "checks"
  double seconds;   ///< wall-clock time
};

/// \ingroup PkgTopologicalSimplificationShapes
/// What `simplify_volume()` returns.
struct Volume_simplification_result
{
  /// The mesh point type: EPICK points.
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  /// The output mesh type.
  using Mesh = CGAL::Surface_mesh<Point>;

  std::uint64_t cells = 0;                     ///< cells of the padded grid complex
  std::array<std::uint64_t, 3> grid{{0, 0, 0}}; ///< vertices per axis of the padded grid
  std::vector<std::size_t> input_betti;        ///< Betti numbers of the input shape
  std::vector<std::size_t> target_betti;       ///< what the target keeps (after clamping)
  std::vector<std::size_t> betti;              ///< Betti numbers of the simplified shape complex
  bool maximal = false;                        ///< no minor pair left
  std::string reason;                          ///< why not maximal
  std::vector<std::string> warnings;           ///< e.g. clamped targets
  std::size_t iterations = 0;                  ///< of Algorithm 1 (including the final check)
  std::size_t cut_cells = 0;                   ///< cells removed from the shape
  std::size_t filled_cells = 0;                ///< cells added to the shape
  std::vector<Iteration_report<std::uint64_t>> iteration_reports; ///< per iteration
  /// (dimension, birth time, death time, active) of every pair of positive
  /// persistence and every essential class of the input (for diagrams).
  std::vector<std::tuple<int, double, double, bool>> input_pairs;
  Mesh mesh;                                   ///< the output surface in the volume's world frame, with face property `f:label`
  Contouring_statistics contouring;            ///< what the contouring did
  Mesh_check_report mesh_report;               ///< the checks of the mesh
  bool mesh_matches = false;                   ///< the mesh's solid has exactly `betti`
  std::vector<Pipeline_phase> phases;          ///< time per phase

  /// The target is reached and the mesh passed every check with the right topology.
  bool success() const { return maximal && (mesh_report.faces == 0 || mesh_matches) && mesh_matches; }
};

namespace internal {

// The volume padded by one layer of vertices strictly outside the shape.
template <class Index>
std::vector<double> padded_values(const Scalar_volume& v, double iso, Inside inside, std::array<std::uint64_t, 3>& n)
{
  for(int a = 0; a < 3; ++a)
    n[std::size_t(a)] = v.size[std::size_t(a)] + 2;
  double lo = iso, hi = iso;
  for(double x : v.values) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  const double outside = inside == Inside::below ? hi + 1 : lo - 1;
  std::vector<double> out(std::size_t(n[0] * n[1] * n[2]), outside);
  for(std::uint64_t k = 0; k < v.size[2]; ++k)
    for(std::uint64_t j = 0; j < v.size[1]; ++j)
      for(std::uint64_t i = 0; i < v.size[0]; ++i)
        out[std::size_t((i + 1) + n[0] * ((j + 1) + n[1] * (k + 1)))] = v.value(i, j, k);
  return out;
}

// The mesh, contoured in the grid's index frame, moved to the volume's
// world frame (Scalar_volume::world_point()); a left-handed frame would
// turn the faces inwards, so their orientation is reversed then.
template <class Mesh>
void to_world_frame(const Scalar_volume& volume, Mesh& mesh)
{
  using Point = typename Mesh::Point;
  for(auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    const std::array<double, 3> w = volume.world_point({{p.x(), p.y(), p.z()}});
    mesh.point(v) = Point(w[0], w[1], w[2]);
  }
  if(volume.direction_determinant() < 0)
    CGAL::Polygon_mesh_processing::reverse_face_orientations(mesh);
}

template <class Index, class Measure>
void simplify_volume_impl(const Scalar_volume& volume, const Volume_simplification_options& opt, const Measure& measure,
                          Volume_simplification_result& r)
{
  Phase_report<Volume_simplification_options, Volume_simplification_result> phase(opt, r);
  // Step 1: the padded grid.
  std::array<std::uint64_t, 3> n;
  const std::vector<double> values = padded_values<Index>(volume, opt.iso, opt.inside, n);
  const Cubical_complex<3> K(n, volume.spacing,
                             {volume.origin[0] - volume.spacing[0], volume.origin[1] - volume.spacing[1],
                              volume.origin[2] - volume.spacing[2]});
  r.grid = n;
  // Steps 1 (filtration), 2 and 3.
  run_shape_pipeline<Index>(K, values, opt, measure, r, phase,
                     [&](const Filtration<Index>& G, const Contouring_options& copt, const std::vector<double>& f,
                         Volume_simplification_result& out) {
                       out.contouring = contour_cubical_shape(K, G, f, out.mesh, copt);
                       const bool rotated = !volume.has_identity_direction();
                       if(rotated)
                         to_world_frame(volume, out.mesh);
                       return std::to_string(out.contouring.vertices) + " vertices, " +
                              std::to_string(out.contouring.faces) + " faces" +
                              (rotated ? ", mapped to the volume's frame" : "");
                     });
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the topology of the iso-surface of `volume` (3D) and extracts
/// a closed manifold mesh of the result, checked, in the volume's world frame
/// (`origin`, `spacing` and `direction`).
/// \throws Invalid_input for a 2D volume or invalid options.
inline Volume_simplification_result simplify_volume(const Scalar_volume& volume,
                                                    const Volume_simplification_options& options)
{
  if(volume.dimension != 3)
    throw Invalid_input("simplify_volume: a 3D volume is needed (this one is " + std::to_string(volume.dimension) +
                        "D)");
  if(!std::isfinite(options.iso))
    throw Invalid_input("simplify_volume: the iso value is not finite");
  for(double x : volume.direction)
    if(!std::isfinite(x))
      throw Invalid_input("simplify_volume: the volume's direction matrix is not finite");
  if(!(std::fabs(volume.direction_determinant()) > 1e-6))
    throw Invalid_input("simplify_volume: the volume's direction matrix is singular (its columns are the unit "
                        "vectors of the index axes)");
  Volume_simplification_result r;
  std::uint64_t cells = 1;
  for(int a = 0; a < 3; ++a)
    cells *= 2 * (volume.size[std::size_t(a)] + 2) - 1;
  auto run = [&](auto index_tag) {
    using Index = decltype(index_tag);
    internal::with_measure(options.measure, [&](const auto& measure) {
      internal::simplify_volume_impl<Index>(volume, options, measure, r);
    });
  };
  if(cells < std::uint64_t(std::numeric_limits<std::uint32_t>::max()))
    run(std::uint32_t());
  else
    run(std::uint64_t());
  return r;
}

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_VOLUME_H
