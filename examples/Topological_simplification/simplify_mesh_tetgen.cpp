// Copyright (c) 2026 The Topological_simplification authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The tetrahedral path for a closed mesh: reads a polygon soup (or builds a
// torus when no file is given), tetrahedralizes its box with TetGen, takes
// CGAL::Side_of_triangle_mesh as the inside test, simplifies the solid to a
// ball (Betti numbers (1,0,0)) and writes the checked mesh.
//
//   simplify_mesh_tetgen [input.off|.obj|.ply|.stl [output.ply [resolution [refine|uniform]]]]
//
// (`refine`: TetGen's quality refinement instead of graded Steiner points;
// `uniform`: that with one volume bound everywhere, as before.)
//
// (The project's own mesh reader and winding numbers will replace
// CGAL::IO::read_polygon_soup and Side_of_triangle_mesh here.)

#include <CGAL/topological_simplification.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace TS = CGAL::Topological_simplification;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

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
      std::vector<Point> points;
      std::vector<std::vector<std::size_t>> polygons;
      if(!CGAL::IO::read_polygon_soup(argv[1], points, polygons)) {
        std::cerr << "cannot read " << argv[1] << "\n";
        return 1;
      }
      soup.points = points;
      for(const auto& p : polygons)
        for(std::size_t k = 1; k + 1 < p.size(); ++k) // fan polygons into triangles
          soup.triangles.push_back({std::uint32_t(p[0]), std::uint32_t(p[k]), std::uint32_t(p[k + 1])});
    } else {
      soup = torus(2.0, 0.7, 48, 24);
    }
    const std::string output = argc > 2 ? argv[2] : "simplified_tetgen.ply";
    TS::Tetrahedralization_options topt;
    if(argc > 3)
      topt.resolution = std::strtod(argv[3], nullptr);
    topt.uniform_size = argc > 4 && std::string(argv[4]) == "uniform";
    topt.tetgen_refinement = argc > 4 && std::string(argv[4]) == "refine";

    // The inside test: Side_of_triangle_mesh on the soup as a mesh (closed input assumed).
    std::vector<std::vector<std::size_t>> polygons;
    for(const auto& t : soup.triangles)
      polygons.push_back({t[0], t[1], t[2]});
    std::vector<Point> points = soup.points;
    PMP::orient_polygon_soup(points, polygons);
    Mesh surface;
    PMP::polygon_soup_to_polygon_mesh(points, polygons, surface);
    auto inside = [&](const std::vector<Point>& q) {
      CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(surface);
      std::vector<char> in(q.size());
      for(std::size_t i = 0; i < q.size(); ++i)
        in[i] = side(q[i]) != CGAL::ON_UNBOUNDED_SIDE;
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

    TS::Volume_simplification_options opt;
    opt.target = TS::Target::betti_numbers({1, 0, 0});
    opt.progress = [](const std::string& line) { std::cout << line << "\n"; };
    const auto r = TS::simplify_tetrahedral_shape(shape.complex, shape.values, opt);
    TS::write_mesh(output, r.mesh);
    std::cout << "wrote " << output << ": " << r.mesh.number_of_vertices() << " vertices, "
              << r.mesh.number_of_faces() << " faces; " << (r.success() ? "success" : "FAILED") << "\n";
    return r.success() ? 0 : 1;
  } catch(const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
