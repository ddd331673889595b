// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tetrahedral path for a mesh, step by step (simplify_mesh() does all of
// this in one call): reads a mesh file into a triangle soup (or builds a
// torus when no file is given), repairs it, takes its generalized winding
// number as the inside test, tetrahedralizes its box with TetGen,
// simplifies the solid to a ball (Betti numbers (1,0,0)) and writes the
// checked mesh.
//
//   simplify_mesh_tetgen [input.off|.obj|.ply|.stl [output.ply [resolution [refine|uniform]]]]
//
// (`refine`: TetGen's quality refinement instead of graded Steiner points;
// `uniform`: that with one volume bound everywhere, as before.)

#include <CGAL/topological_simplification.h>


#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

static TS::Triangle_soup torus(double R, double r, int nu, int nv)
{
  TS::Triangle_soup s;
  const double pi = std::acos(-1.0);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      s.points.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v));
    }
  auto id = [&](int i, int j) { return std::uint32_t(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      s.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      s.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return s;
}

int main(int argc, char** argv)
{
  try {
    TS::Triangle_soup soup;
    if(argc > 1) {
      TS::Mesh_read_report read;
      soup = TS::read_mesh(argv[1], &read);
      std::cout << read.to_string() << "\n";
    } else {
      soup = torus(2.0, 0.7, 48, 24);
    }
    const std::string output = argc > 2 ? argv[2] : "simplified_tetgen.ply";
    TS::Tetrahedralization_options topt;
    if(argc > 3)
      topt.resolution = std::strtod(argv[3], nullptr);
    topt.uniform_size = argc > 4 && std::string(argv[4]) == "uniform";
    topt.tetgen_refinement = argc > 4 && std::string(argv[4]) == "refine";

    std::cout << "repair: " << TS::repair_triangle_soup(soup).to_string() << "\n";
    // The inside test: generalized winding number at least 1/2, sensible for
    // open, self-intersecting and non-manifold soups too.
    const TS::Fast_winding_number winding(soup);
    auto inside = [&](const std::vector<Point>& q) {
      const std::vector<double> w = winding(q);
      std::vector<char> in(q.size());
      for(std::size_t i = 0; i < q.size(); ++i)
        in[i] = w[i] >= 0.5;
      return in;
    };

    const TS::Tetrahedral_shape shape = TS::tetrahedralize_mesh(soup, inside, topt);
    const auto& st = shape.statistics;
    std::cout << "tetrahedralization: " << st.vertices << " vertices, " << st.tetrahedra << " tetrahedra, "
              << (st.path == TS::Tetrahedralization_path::constrained ? "constrained" : "Delaunay fallback: " + st.fallback_reason)
              << ", " << st.seconds << " s\n"
              << "  " << st.intersecting_pairs << " intersecting triangle pairs, " << st.dropped_triangles
              << " triangles left out of the constraints, " << st.constrained_triangles << " constrained, switches " << st.switches << "\n"
              << "  prepare " << st.seconds_prepare << " s, Steiner points " << st.steiner_points << " in " << st.seconds_steiner << " s, self-intersections " << st.seconds_self_intersections
              << " s, TetGen " << st.seconds_tetgen << " s (" << st.tetgen_runs << " runs), transfer "
              << st.seconds_transfer << " s, distances " << st.seconds_distances << " s, inside "
              << st.seconds_inside << " s, complex " << st.seconds_complex << " s\n";

    TS::Shape_simplification_options opt;
    opt.target = TS::Target::betti_numbers({1, 0, 0});
    opt.progress = [](const std::string& line) { std::cout << line << "\n"; };
    const auto r = TS::simplify_tetrahedral_shape(shape.complex, shape.values, TS::Level_set{}, opt);
    TS::write_mesh(output, r.mesh);
    std::cout << "wrote " << output << ": " << r.mesh.number_of_vertices() << " vertices, "
              << r.mesh.number_of_faces() << " faces; " << (r.success() ? "success" : "FAILED") << "\n";
    return r.success() ? 0 : 1;
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
