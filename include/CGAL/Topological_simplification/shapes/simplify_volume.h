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
#include <CGAL/Topological_simplification/shapes/internal/voxels_of_shape.h>
#include <CGAL/Topological_simplification/shapes/io/Scalar_volume.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>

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
// world frame (Grid_frame::world_point()); a left-handed frame would
// turn the faces inwards, so their orientation is reversed then.
template <class Mesh>
void to_world_frame(const Grid_frame& volume, Mesh& mesh)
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

// The cells of K that hold a protected voxel: the 27 cells around its
// vertex (6-connectivity) or its cube (26), in Khalimsky coordinates.
inline std::vector<bool> protected_cells_of_voxels(const Volume_view& volume, const Level_set& level_set,
                                                   const Cubical_complex<3>& K, const std::vector<std::uint8_t>& voxels)
{
  if(!voxels.empty() && voxels.size() != volume.number_of_samples())
    throw Invalid_input("simplify_volume: Shape_simplification_options::protected_voxels has " +
                        std::to_string(voxels.size()) + " values for " + std::to_string(volume.number_of_samples()) +
                        " voxels");
  const std::uint64_t odd = level_set.connectivity == Connectivity::twenty_six ? 1 : 0;
  const auto inside_voxel = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    if(i < 0 || j < 0 || k < 0 || i >= std::int64_t(volume.size[0]) || j >= std::int64_t(volume.size[1]) ||
       k >= std::int64_t(volume.size[2]))
      return false; // the padding
    const double x = volume.value(std::uint64_t(i), std::uint64_t(j), std::uint64_t(k));
    return level_set.contains(x);
  };
  // With 26, whether the cell at Khalimsky coordinates c is a face of an
  // inside cube (input voxel i is the cube at 2 i + 3 on each axis).
  const auto on_inside_cube = [&](const std::array<std::uint64_t, 3>& c) {
    bool inside = false;
    for_each_voxel_cell_of(c, K.khalimsky_sizes(), 1, [&](const std::array<std::uint64_t, 3>& w) {
      inside = inside || inside_voxel((std::int64_t(w[0]) - 3) / 2, (std::int64_t(w[1]) - 3) / 2,
                                      (std::int64_t(w[2]) - 3) / 2);
    });
    return inside;
  };
  std::vector<bool> cells(std::size_t(K.number_of_cells()), false);
  if(voxels.empty())
    return cells;
  std::size_t v = 0;
  for(std::uint64_t k = 0; k < volume.size[2]; ++k)
    for(std::uint64_t j = 0; j < volume.size[1]; ++j)
      for(std::uint64_t i = 0; i < volume.size[0]; ++i, ++v)
        if(voxels[v] != 0) {
          // With 26, an outside voxel keeps out its cube and the faces of
          // it that are not in the shape; the faces it shares with inside
          // cubes belong to them and may be cut with them (a label beside
          // another is then free along it).
          const bool skip_shape = odd && !inside_voxel(std::int64_t(i), std::int64_t(j), std::int64_t(k));
          for(std::uint64_t dz = 0; dz < 3; ++dz)
            for(std::uint64_t dy = 0; dy < 3; ++dy)
              for(std::uint64_t dx = 0; dx < 3; ++dx) {
                const std::array<std::uint64_t, 3> c{{2 * (i + 1) + odd + dx - 1, 2 * (j + 1) + odd + dy - 1,
                                                      2 * (k + 1) + odd + dz - 1}};
                if(!skip_shape || !on_inside_cube(c))
                  cells[std::size_t(K.cell(c))] = true;
              }
        }
  return cells;
}

Volume_simplification_result run_simplify_volume(const Volume_view& volume, const Level_set& level_set,
                                                 const Shape_simplification_options& options, int repair_rounds,
                                                 bool protect_padding);

// When S' could not be written on the input grid (an extra cell could not
// be settled), its unsettled voxels, with the stuck ones changed (one per
// extra cell left: a vertex taken out with 6-connectivity, a cube put in
// with 26), are simplified again to S'`s Betti numbers, with their own
// distance filtration, the same protection, the stuck voxels protected too
// (else the cheapest repair would be the same cell-thin cut or fill again)
// and the padding protected (so that no fill goes beyond the border), in at
// most `rounds` nested rounds; the first exact input-grid answer replaces
// the doubled grid, with the changes counted against the input.
inline void repair_on_input_grid(const Volume_view& volume, const Level_set& level_set,
                                 const Shape_simplification_options& opt, const std::vector<std::uint8_t>& unsettled,
                                 const std::vector<std::size_t>& stuck, std::uint8_t stuck_state, int rounds,
                                 Volume_simplification_result& r)
{
  Scalar_volume mask;
  mask.size = {{volume.size[0], volume.size[1], volume.size[2]}};
  mask.spacing = volume.spacing;
  mask.values.assign(unsettled.begin(), unsettled.end());
  Shape_simplification_options o = opt;
  if(o.protected_voxels.empty())
    o.protected_voxels.assign(unsettled.size(), 0);
  for(std::size_t v : stuck) {
    mask.values[v] = stuck_state;
    o.protected_voxels[v] = 1;
  }
  o.target = Target::betti_numbers(r.betti);
  o.contour = false;
  o.progress = nullptr;
  const Scalar_volume distance = mask_distance_field(mask, Level_set{0.5, Inside::above});
  const Volume_simplification_result again =
    run_simplify_volume(distance.view(), Level_set{0, Inside::below, level_set.connectivity}, o, rounds - 1, true);
  const Simplified_voxels& w = again.voxels;
  const bool exact = again.maximal && again.betti == r.betti && w.grid == Simplified_voxels::Grid::input && w.matches;
  r.voxels.attempts.push_back("again on the unsettled voxels: " + (w.attempts.empty() ? std::string("no voxels") :
                              w.attempts.back()) + (exact ? "" : ", kept the doubled grid"));
  if(!exact)
    return;
  const std::vector<std::string> attempts = r.voxels.attempts;
  r.voxels = w;
  r.voxels.attempts = attempts;
  count_voxel_changes(r.voxels, [&](std::uint64_t x, std::uint64_t y, std::uint64_t z) {
    return level_set.contains(volume.value(x, y, z));
  });
}

// The cells of K with a vertex in the padding (Khalimsky coordinate 0 or
// the last on some axis).
inline void protect_padding_cells(const Cubical_complex<3>& K, std::vector<bool>& cells)
{
  const auto& m = K.khalimsky_sizes();
  std::size_t c = 0;
  for(std::uint64_t z = 0; z < m[2]; ++z)
    for(std::uint64_t y = 0; y < m[1]; ++y)
      for(std::uint64_t x = 0; x < m[0]; ++x, ++c)
        if(x <= 1 || y <= 1 || z <= 1 || x + 2 >= m[0] || y + 2 >= m[1] || z + 2 >= m[2])
          cells[c] = true;
}

template <class Index, class Measure>
void simplify_volume_impl(const Volume_view& volume, const Level_set& level_set,
                          const Shape_simplification_options& opt, const Measure& measure,
                          Volume_simplification_result& r, int repair_rounds, bool protect_padding)
{
  Phase_log log(r.phases, opt.progress);
  // Step 1: the padded grid.
  const Volume_grid grid = volume_grid(volume, level_set);
  const Cubical_complex<3>& K = grid.K;
  r.grid = K.vertex_counts();
  // Steps 1 (filtration), 2 and 3: contoured in the index frame, where the
  // topology is the same, then moved to the volume's world frame. With
  // 26-connectivity, f is per voxel and the contouring interpolates the
  // corners' times.
  const bool cubes = level_set.connectivity == Connectivity::twenty_six;
  // Protected voxels become protected cells of K.
  Shape_simplification_options options = opt;
  std::vector<bool> protected_cells;
  if(!opt.protected_voxels.empty() || protect_padding) {
    protected_cells = protected_cells_of_voxels(volume, level_set, K, opt.protected_voxels);
    if(protect_padding)
      protect_padding_cells(K, protected_cells);
    options.protected_cells = [&protected_cells](std::uint64_t c) { return bool(protected_cells[std::size_t(c)]); };
  }
  Shape_pipeline<Index, Cubical_complex<3>, Measure> pipeline(K, grid.values, level_set, options, measure, r, log);
  pipeline([&](const Filtration<Index>& G, const Contouring_options& copt, const std::vector<double>& f,
               Shape_simplification_result& out) {
    out.contouring = contour_cubical_shape(K, G, cubes ? corner_times(K, f) : f, out.mesh, copt);
    const bool rotated = !volume.has_identity_direction();
    if(rotated)
      to_world_frame(volume, out.mesh);
    return std::to_string(out.contouring.vertices) + " vertices, " + std::to_string(out.contouring.faces) + " faces" +
           (rotated ? ", mapped to the volume's frame" : "");
  },
  [&](const Simplification_result<Index>& s) {
    if(!opt.voxels)
      return;
    Voxels_of_shape<Index> rounding(K, grid.values, level_set, s, r.betti, opt.protected_voxels);
    r.voxels = rounding();
    if(!r.voxels.matches && !rounding.unsettled().empty() && repair_rounds > 0 && r.maximal)
      repair_on_input_grid(volume, level_set, opt, rounding.unsettled(), rounding.stuck_voxels(),
                           rounding.stuck_state(), repair_rounds, r);
    if(!r.voxels.matches && !protect_padding) // the outermost run falls back on the doubled grid
      r.voxels = rounding.doubled(r.voxels);
    log.end_phase("voxels", r.voxels.attempts.back() + ", " + std::to_string(r.voxels.voxels_cut) + " voxels cut, " +
                              std::to_string(r.voxels.voxels_filled) + " filled");
  });
}

// The pipeline at the index type and measure the run needs; voxels that
// cannot be settled on the input grid get up to `repair_rounds` more rounds.
inline Volume_simplification_result run_simplify_volume(const Volume_view& volume, const Level_set& level_set,
                                                        const Shape_simplification_options& options, int repair_rounds,
                                                        bool protect_padding)
{
  Volume_simplification_result r;
  with_index_type(volume_grid_cells(volume, level_set.connectivity), [&](auto index_tag) {
    using Index = decltype(index_tag);
    with_measure(options, [&](const auto& measure) {
      simplify_volume_impl<Index>(volume, level_set, options, measure, r, repair_rounds, protect_padding);
    });
  });
  return r;
}

} // namespace internal

/// \ingroup PkgTopologicalSimplificationShapes
/// Simplifies the topology of the shape `level_set` selects in `volume`
/// (3D): Step 1 pads the volume with one layer of outside voxels and builds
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
/// \param volume a 3D view of the samples, of any type and strides: read in
///        place (Step 1 builds its padded grid from it), never copied
/// \param level_set the iso value and the side of it that is the shape
/// \param options target, measure, iterations, analysis only, contouring, progress
/// \throws Invalid_input for a view that is not 3D or fails `Volume_view::check()`,
///         a NaN or infinite sample, a non-finite iso value or a singular direction matrix.
inline Volume_simplification_result simplify_volume(const Volume_view& volume, const Level_set& level_set,
                                                    const Shape_simplification_options& options = {})
{
  const std::string who = "simplify_volume: ";
  if(volume.dimension != 3)
    throw Invalid_input(who + "a 3D volume is needed (this one is " + std::to_string(volume.dimension) + "D)");
  volume.check(who);
  if(!std::isfinite(level_set.iso))
    throw Invalid_input(who + "the iso value is not finite");
  if(!(std::fabs(volume.direction_determinant()) > 1e-6))
    throw Invalid_input(who + "the volume's direction matrix is singular (its columns are the unit "
                        "vectors of the index axes)");
  return internal::run_simplify_volume(volume, level_set, options, 3, false);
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
