// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Simplifies a shape carried by a Delaunay_triangulation_3 of random points:
// the scalar field at each vertex is the signed distance to a solid torus
// plus smooth noise, so the shape {field < 0} is a torus with spurious
// handles, tunnels, bubbles and specks. The finite part of the triangulation
// (the convex hull of the points, a ball) is the cell complex; its points are
// not copied. simplify_tetrahedral_shape() simplifies it, contours the result
// into a closed manifold mesh (Marching Tetrahedra on the triangulation) and
// checks that mesh; the mesh is written with its cut and fill labels.
//
//   simplify_triangulation_3 [b0 b1 b2 [OUT.ply]]
//   (default: 1 1 0, the clean torus, into simplify_triangulation_3.ply)

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/topological_simplification.h>
#include <CGAL/Topological_simplification/shapes/io/write_mesh.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Delaunay = CGAL::Delaunay_triangulation_3<Kernel>;

int main(int argc, char** argv)
{
  std::vector<std::size_t> target{1, 1, 0};
  std::string output = "simplify_triangulation_3.ply";
  if(argc == 4 || argc == 5) {
    for(int k = 0; k < 3; ++k)
      target[std::size_t(k)] = std::size_t(std::strtoul(argv[k + 1], nullptr, 10));
    if(argc == 5)
      output = argv[4];
  } else if(argc != 1) {
    std::cerr << "usage: simplify_triangulation_3 [b0 b1 b2 [OUT.ply]]\n";
    return 2;
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Delaunay::Point> points;
  for(int i = 0; i < 30000; ++i)
    points.emplace_back(u(rng), u(rng), u(rng));
  const Delaunay tr(points.begin(), points.end());
  const TS::Triangulation_3_complex<Delaunay> K(tr);
  std::cout << "Delaunay triangulation of " << tr.number_of_vertices() << " points: " << K.number_of_cells()
            << " finite simplices (" << K.number_of_cells(3) << " tetrahedra), Euler characteristic "
            << K.euler_characteristic() << "\n";

  // Field per vertex id: torus distance plus smooth noise.
  std::vector<double> field(std::size_t(K.number_of_vertices()));
  for(std::uint64_t v = 0; v < K.number_of_vertices(); ++v) {
    const Delaunay::Point& p = K.point(v);
    const double x = p.x(), y = p.y(), z = p.z();
    const double torus = std::hypot(std::hypot(x, y) - 0.55, z) - 0.25;
    const double noise = std::sin(11 * x + 2) * std::sin(13 * y + 1) * std::sin(12 * z + 3);
    field[std::size_t(v)] = torus + 0.1 * noise + 0.1 * u(rng);
  }
  // Steps 1 to 3 on the triangulation: the shape is {field < 0}.
  TS::Shape_simplification_options options;
  options.target = TS::Target::betti_numbers(target);
  const TS::Shape_simplification_result r = TS::simplify_tetrahedral_shape(K, field, TS::Level_set{}, options);
  auto text = [](const std::vector<std::size_t>& b) {
    return "(" + std::to_string(b[0]) + ", " + std::to_string(b[1]) + ", " + std::to_string(b[2]) + ")";
  };
  std::cout << "Betti numbers " << text(r.input_betti) << " -> " << text(r.betti) << ", " << r.cut_cells
            << " cells cut, " << r.filled_cells << " filled, in " << r.iterations << " iteration(s)\n"
            << "mesh: " << r.mesh_report.vertices << " vertices, " << r.mesh_report.faces << " faces, "
            << r.contouring.refined_cells << " tetrahedra refined; " << r.mesh_report.to_string() << "\n"
            << (r.success() ? "target reached, mesh verified" : "FAILED") << "\n";
  TS::write_mesh(output, r.mesh);
  std::cout << "wrote " << output << "\n";
  return r.success() ? 0 : 3;
}
