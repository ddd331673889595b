// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole pipeline for a scalar volume: Step 1 (pad the grid with one
// layer of outside, lower-star filtration of value - iso or iso - value, or
// the top-cell one for 26-connectivity),
// Step 2 (Algorithm 1 towards a target) and Step 3 (contouring the
// simplified shape complex into a closed manifold mesh), then the checks of
// the mesh, whose solid must have the Betti numbers of the shape complex.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_VOLUME_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_VOLUME_H

#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/exceptions.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/contour_cubical_shape.h>
#include <CGAL/Topological_simplification/shapes/internal/shape_pipeline.h>
#include <CGAL/Topological_simplification/shapes/internal/volume_grid.h>
#include <CGAL/Topological_simplification/shapes/internal/voxel_repair.h>
#include <CGAL/Topological_simplification/shapes/internal/voxels_of_shape.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/memory_estimate.h>
#include <CGAL/Topological_simplification/shapes/voxel_betti_numbers.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Topological_simplification {

namespace internal {

// The mesh, contoured in the grid's index frame, moved to the volume's
// world frame (Grid_frame::world_point()), with the tracks of its vertices
// when recorded; a left-handed frame would
// turn the faces inwards, so their orientation is reversed then.
template <class Mesh>
void to_world_frame(const Grid_frame& volume, Mesh& mesh, Contour_tracks* tracks = nullptr)
{
  using Point = typename Mesh::Point;
  for(auto v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    const std::array<double, 3> w = volume.world_point({{p.x(), p.y(), p.z()}});
    mesh.point(v) = Point(w[0], w[1], w[2]);
  }
  // An affine map keeps a point's place on its segment.
  if(tracks)
    for(auto& t : tracks->tracks) {
      t.from = volume.world_point(t.from);
      t.to = volume.world_point(t.to);
    }
  if(volume.direction_determinant() < 0)
    CGAL::Polygon_mesh_processing::reverse_face_orientations(mesh);
}

// The cells of K (3D or 4D) that hold a protected voxel: the 3^D cells
// around its vertex (6-connectivity) or its cube (26), in Khalimsky
// coordinates.
template <int D>
std::vector<bool> protected_cells_of_voxels(const Volume_view& volume, const Level_set& level_set,
                                            const Cubical_complex<D>& K, const std::vector<std::uint8_t>& voxels)
{
  using Coordinates = std::array<std::uint64_t, std::size_t(D)>;
  if(!voxels.empty() && voxels.size() != volume.number_of_samples())
    throw Invalid_input("simplify_volume: Shape_simplification_options::protected_voxels has " +
                        std::to_string(voxels.size()) + " values for " + std::to_string(volume.number_of_samples()) +
                        " voxels");
  const std::uint64_t odd = level_set.connectivity == Connectivity::twenty_six ? 1 : 0;
  // Whether input voxel (x - 3) / 2 of the cube at Khalimsky coordinates x
  // (26) is in the shape; the padding is not.
  const auto inside_cube = [&](const Coordinates& x) {
    std::array<std::uint64_t, 4> i{{0, 0, 0, 0}};
    for(std::size_t a = 0; a < std::size_t(D); ++a) {
      if(x[a] < 3 || (x[a] - 3) / 2 >= volume.size[a])
        return false;
      i[a] = (x[a] - 3) / 2;
    }
    return level_set.contains(volume.value(i[0], i[1], i[2], i[3]));
  };
  // With 26, whether the cell at Khalimsky coordinates c is a face of an
  // inside cube.
  const auto on_inside_cube = [&](const Coordinates& c) {
    bool inside = false;
    for_each_voxel_cell_of(c, K.khalimsky_sizes(), 1, [&](const Coordinates& w) { inside = inside || inside_cube(w); });
    return inside;
  };
  std::vector<bool> cells(std::size_t(K.number_of_cells()), false);
  if(voxels.empty())
    return cells;
  Coordinates n;
  for(std::size_t a = 0; a < std::size_t(D); ++a)
    n[a] = volume.size[a];
  std::size_t v = 0;
  for_each_grid_point(n, [&](const Coordinates& i) {
    if(voxels[v++] == 0)
      return;
    Coordinates centre;
    for(std::size_t a = 0; a < std::size_t(D); ++a)
      centre[a] = 2 * (i[a] + 1) + odd;
    // With 26, an outside voxel keeps out its cube and the faces of it that
    // are not in the shape; the faces it shares with inside cubes belong to
    // them and may be cut with them (a label beside another is then free
    // along it).
    const bool skip_shape = odd && !inside_cube(centre);
    for_each_offset<std::size_t(D)>(1, [&](std::size_t, const std::array<int, std::size_t(D)>& d) {
      Coordinates c;
      for(std::size_t a = 0; a < std::size_t(D); ++a)
        c[a] = std::uint64_t(std::int64_t(centre[a]) + d[a]);
      if(!skip_shape || !on_inside_cube(c))
        cells[std::size_t(K.cell(c))] = true;
    });
  });
  return cells;
}

// Steps 1 to 3 on the padded grid of a 3D view (with its mesh) or a 4D one
// (voxels only).
template <int D, class Index, class Measure>
void simplify_volume_impl(const Volume_view& volume, const Level_set& level_set,
                          const Shape_simplification_options& opt, const Measure& measure,
                          Volume_simplification_result& r, int repair_rounds, const Repair_constraints& keep)
{
  Phase_log log(r.phases, opt.progress);
  // Step 1: the padded grid.
  const Volume_grid<D> grid = volume_grid<D>(volume, level_set);
  const Cubical_complex<D>& K = grid.K;
  std::copy(K.vertex_counts().begin(), K.vertex_counts().end(), r.grid.begin());
  // Steps 1 (filtration), 2 and 3: contoured in the index frame, where the
  // topology is the same, then moved to the volume's world frame. With
  // 26-connectivity, f is per voxel and the contouring interpolates the
  // corners' times.
  const bool cubes = level_set.connectivity == Connectivity::twenty_six;
  // Protected voxels become protected cells of K.
  Shape_simplification_options options = opt;
  if constexpr(D != 3)
    options.contour = false; // a mesh is a 3D thing
  std::vector<bool> protected_cells;
  if(!opt.protected_voxels.empty() || keep.any()) {
    protected_cells = protected_cells_of_voxels<D>(volume, level_set, K, opt.protected_voxels);
    if(keep.padding)
      protect_padding_cells<D>(K, protected_cells);
    if(!keep.frozen.empty())
      protect_frozen_cells<D>(volume, level_set, K, keep.frozen, protected_cells);
    options.protected_cells = [&protected_cells](std::uint64_t c) { return bool(protected_cells[std::size_t(c)]); };
  }
  Shape_pipeline<Index, Cubical_complex<D>, Measure> pipeline(K, grid.values, level_set, options, measure, r, log);
  pipeline([&](const Shape_cells& G, const Contouring_options& copt, const std::vector<double>& f,
               Shape_simplification_result& out, Contour_tracks* tracks) -> std::string {
    if constexpr(D == 3) {
      out.contouring = contour_cubical_shape(K, G, cubes ? corner_times(K, f) : f, out.mesh, copt, tracks);
      const bool rotated = !volume.has_identity_direction();
      if(rotated)
        to_world_frame(volume, out.mesh, tracks);
      return std::to_string(out.contouring.vertices) + " vertices, " + std::to_string(out.contouring.faces) +
             " faces" + (rotated ? ", mapped to the volume's frame" : "");
    } else {
      (void)G, (void)copt, (void)f, (void)out, (void)tracks, (void)cubes;
      return "no mesh in " + std::to_string(D) + "D"; // not called: contour is off
    }
  },
  [&](const Simplification_result<Index>& s) {
    if(!opt.voxels)
      return;
    const std::vector<std::uint8_t> unchangeable = unchangeable_voxels(opt.protected_voxels, keep.frozen);
    Voxels_of_shape<D, Index> rounding(K, grid.values, level_set, s, r.betti, unchangeable);
    r.voxels = rounding();
    // Repairs, the cheap one first.
    if(!r.voxels.matches && !rounding.unsettled().empty() && repair_rounds > 0 && r.maximal &&
       !repair_in_boxes<D>(volume, level_set, opt, rounding, repair_box_margin, repair_rounds, keep, r))
      repair_on_input_grid<D>(volume, level_set, opt, rounding, repair_rounds, keep, r);
    if(!r.voxels.matches && !keep.any()) // the outermost run falls back on the doubled grid
      r.voxels = rounding.doubled(r.voxels);
    log.end_phase("voxels", r.voxels.attempts.back() + ", " + std::to_string(r.voxels.voxels_cut) + " voxels cut, " +
                              std::to_string(r.voxels.voxels_filled) + " filled");
  });
}

// The pipeline at the index type and measure the run needs; voxels that
// cannot be settled on the input grid get up to `repair_rounds` more rounds.
template <int D>
Volume_simplification_result run_simplify_volume(const Volume_view& volume, const Level_set& level_set,
                                                 const Shape_simplification_options& options, int repair_rounds,
                                                 const Repair_constraints& keep)
{
  Volume_simplification_result r;
  with_index_type(volume_grid_cells(volume, level_set.connectivity), [&](auto index_tag) {
    using Index = decltype(index_tag);
    with_measure(options, [&](const auto& measure) {
      simplify_volume_impl<D, Index>(volume, level_set, options, measure, r, repair_rounds, keep);
    });
  });
  return r;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the topology of the shape `level_set` selects in `volume`
/// (3D, or 4D with `D` = 4: see below): Step 1 pads the volume with one layer of outside voxels and builds
/// the filtration of `value - iso` (or `iso - value`): with
/// `Connectivity::six` the lower-star one on the grid of the samples, with
/// `Connectivity::twenty_six` the top-cell one on the grid of the voxel
/// corners, each voxel the cube of side `spacing` centred on its sample
/// point (`make_top_cell_filtration()`). Step 2 runs
/// Algorithm 1 towards `options.target`, Step 3 extracts a closed manifold
/// mesh of the result (`contour_cubical_shape()`), which is checked
/// (`check_mesh()`) and given in the volume's world frame (`origin`,
/// `spacing` and `direction`).
///
/// `D` is the view's dimension: 3 (the default), or 4: `simplify_volume<4>(view, ...)` runs
/// Steps 1 and 2 on the 4D grid (`Connectivity::six` joins samples through faces, 8
/// neighbours; `twenty_six` makes each sample a closed 4-cube, 80 neighbours) and gives the
/// voxels (`options.voxels`), Betti numbers b0 to b3; no mesh (`options.contour` is ignored)
/// and no frame (the result's voxels are on the view's grid). A template argument rather
/// than a run-time choice, so that programs of 3D volumes do not compile the 4D pipeline.
///
/// \tparam D 3 or 4, the dimension of `volume`
/// \param volume a view of the samples, of any type and strides: read in
///        place (Step 1 builds its padded grid from it), never copied
/// \param level_set the iso value and the side of it that is the shape
/// \param options target, measure, iterations, analysis only, contouring, progress
/// \throws Invalid_input for a view that is not of dimension `D` or fails `Volume_view::check()`,
///         a NaN or infinite sample, a non-finite iso value or a singular direction matrix;
///         `Insufficient_memory` (an `Invalid_input`) before allocating, when the estimated peak
///         exceeds `options.max_memory_bytes` or the memory available.
template <int D = 3>
Volume_simplification_result simplify_volume(const Volume_view& volume, const Level_set& level_set,
                                             const Shape_simplification_options& options = {})
{
  static_assert(D == 3 || D == 4, "simplify_volume<D>: D is 3 or 4");
  const std::string who = "simplify_volume: ";
  if(volume.dimension != D)
    throw Invalid_input(who + "a " + std::to_string(D) + "D volume is needed (this one is " +
                        std::to_string(volume.dimension) + "D" +
                        (volume.dimension == 4 ? "; a 4D view goes to simplify_volume<4>()" : "") + ")");
  volume.check(who);
  if(!std::isfinite(level_set.iso))
    throw Invalid_input(who + "the iso value is not finite");
  if(!(std::fabs(volume.direction_determinant()) > 1e-6))
    throw Invalid_input(who + "the volume's direction matrix is singular (its columns are the unit "
                        "vectors of the index axes)");
  const Memory_estimate memory = internal::check_memory<D>(volume, level_set, options, who);
  Volume_simplification_result r = internal::run_simplify_volume<D>(volume, level_set, options, 3, {});
  r.memory_estimate = memory;
  return r;
}

/// \ingroup PkgTopologicalSimplificationShapes
/// `simplify_volume(volume.view(), level_set, options)`.
/// \throws Invalid_input as that function, and when `values` are not one per voxel.
inline Volume_simplification_result simplify_volume(const Scalar_volume& volume, const Level_set& level_set,
                                                    const Shape_simplification_options& options = {})
{
  if(volume.dimension == 3 && volume.values.size() != volume.number_of_voxels())
    throw Invalid_input("simplify_volume: the volume has " + std::to_string(volume.values.size()) + " values for " +
                        std::to_string(volume.number_of_voxels()) + " voxels");
  return simplify_volume(volume.view(), level_set, options);
}

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif
/// \ingroup PkgTopologicalSimplificationShapes
/// \deprecated Use `simplify_volume(volume, Level_set{iso, inside}, options)`.
[[deprecated("use simplify_volume(volume, Level_set, Shape_simplification_options)")]] inline Volume_simplification_result
simplify_volume(const Scalar_volume& volume, const Volume_simplification_options& options)
{
  return simplify_volume(volume, Level_set{options.iso, options.inside}, options);
}
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

} // namespace Topological_simplification
} // namespace CGAL

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_SIMPLIFY_VOLUME_H
