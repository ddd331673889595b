# One example per complex type (and one of the user's own), and the topo_simplify tool.
add_executable(cubical_complex_example cubical_complex_example.cpp)
target_link_libraries(cubical_complex_example PRIVATE CGAL::Topological_simplification)
add_executable(simplify_cubical_2d simplify_cubical_2d.cpp)
target_link_libraries(simplify_cubical_2d PRIVATE CGAL::Topological_simplification)
add_executable(simplify_cubical_3d simplify_cubical_3d.cpp)
target_link_libraries(simplify_cubical_3d PRIVATE CGAL::Topological_simplification)
add_executable(my_own_complex my_own_complex.cpp)
target_link_libraries(my_own_complex PRIVATE CGAL::Topological_simplification)

# Programs with a command line: CLI11 for options, nlohmann-json for reports.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_executable(persistence_diagram persistence_diagram.cpp)
target_link_libraries(persistence_diagram PRIVATE CGAL::Topological_simplification CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(topo_simplify topo_simplify.cpp)
target_link_libraries(topo_simplify PRIVATE CGAL::Topological_simplification CLI11::CLI11 nlohmann_json::nlohmann_json)

# Simplicial complexes: CGAL triangulations as cell complexes.
foreach(example simplify_triangulation_2 simplify_triangulation_3 simplify_triangulation_dD)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Topological_simplification)
endforeach()

# Meshes through TetGen: the tetrahedral path.
if(TOPOSIMP_HAS_TETGEN)
  add_executable(simplify_mesh_tetgen simplify_mesh_tetgen.cpp)
  target_link_libraries(simplify_mesh_tetgen PRIVATE CGAL::Topological_simplification)
endif()
