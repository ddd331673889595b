// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Umbrella header: the public API of the Topological_simplification package.

#ifndef CGAL_TOPOLOGICAL_SIMPLIFICATION_H
#define CGAL_TOPOLOGICAL_SIMPLIFICATION_H

#include <CGAL/Topological_simplification/exceptions.h>

#include <CGAL/Topological_simplification/complexes/cell_complex_traits.h>
#include <CGAL/Topological_simplification/complexes/Cubical_complex.h>

#include <CGAL/Topological_simplification/filtration/Filtration.h>
#include <CGAL/Topological_simplification/filtration/lower_star_filtration.h>

#include <CGAL/Topological_simplification/shapes/contour_cubical_shape.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>
#include <CGAL/Topological_simplification/shapes/mesh_checks.h>

#endif // CGAL_TOPOLOGICAL_SIMPLIFICATION_H
