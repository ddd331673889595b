// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Umbrella header: the public API of the Topological_simplification package.
// It compiles without TetGen; tetrahedralize_mesh() (the tetrahedral route
// for meshes) is included when the build links TetGen, which the target
// CGAL::Topological_simplification says by defining
// CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_H

#include <CGAL/Topological_simplification/exceptions.h>

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>
#include <CGAL/Topological_simplification/complexes/Simplicial_complex.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_adapter_base.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_2_complex.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_3_complex.h>
#include <CGAL/Topological_simplification/complexes/Triangulation_dD_complex.h>

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/Shape_cells.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>
#include <CGAL/Topological_simplification/filtration/top_cell_filtration.h>
#include <CGAL/Topological_simplification/filtration/signed_distance.h>

#include <CGAL/Topological_simplification/persistence/Persistence_pair.h>
#include <CGAL/Topological_simplification/persistence/Persistence.h>

#include <CGAL/Topological_simplification/simplification/Target.h>
#include <CGAL/Topological_simplification/simplification/geometric_measures.h>
#include <CGAL/Topological_simplification/simplification/parameters.h>
#include <CGAL/Topological_simplification/simplification/Simplification_result.h>
#include <CGAL/Topological_simplification/simplification/simplify.h>

#include <CGAL/Topological_simplification/persistence/Persistence_diagram_svg.h>

#include <CGAL/Topological_simplification/shapes/io/file_formats.h>
#include <CGAL/Topological_simplification/shapes/io/read_volume.h>
#include <CGAL/Topological_simplification/shapes/io/write_volume.h>
#include <CGAL/Topological_simplification/shapes/io/Staged_file.h>
#include <CGAL/Topological_simplification/shapes/io/read_mesh.h>
#include <CGAL/Topological_simplification/shapes/repair_triangle_soup.h>
#include <CGAL/Topological_simplification/shapes/winding_number.h>
#include <CGAL/Topological_simplification/shapes/mesh_to_volume.h>

#include <CGAL/Topological_simplification/shapes/Contouring_options.h>
#include <CGAL/Topological_simplification/shapes/Shape_simplification.h>
#include <CGAL/Topological_simplification/shapes/contour_cubical_shape.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>
#include <CGAL/Topological_simplification/shapes/render_mesh_views.h>
#include <CGAL/Topological_simplification/shapes/smooth_changed_regions.h>
#include <CGAL/Topological_simplification/shapes/mesh_roughness.h>
#include <CGAL/Topological_simplification/shapes/io/write_html_report.h>
#include <CGAL/Topological_simplification/shapes/io/write_png.h>

#include <CGAL/Topological_simplification/shapes/simplify_volume.h>
#include <CGAL/Topological_simplification/shapes/memory_estimate.h>
#include <CGAL/Topological_simplification/shapes/simplify_label_map.h>
#include <CGAL/Topological_simplification/shapes/Simplified_voxels.h>
#include <CGAL/Topological_simplification/shapes/voxel_betti_numbers.h>
#include <CGAL/Topological_simplification/shapes/voxel_topology.h>
#include <CGAL/Topological_simplification/shapes/mask_filtration.h>
#include <CGAL/Topological_simplification/shapes/Tetrahedral_shape.h>
#ifdef CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN
#include <CGAL/Topological_simplification/shapes/tetrahedralize_mesh.h> // the tetrahedral route: needs TetGen
#endif
#include <CGAL/Topological_simplification/shapes/contour_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/simplify_simplicial_shape.h>
#include <CGAL/Topological_simplification/shapes/simplify_mesh.h>

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_H
