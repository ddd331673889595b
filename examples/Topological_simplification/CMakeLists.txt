# One example per complex type, and (later) the topo_simplify tool.
add_executable(cubical_complex_example cubical_complex_example.cpp)
target_link_libraries(cubical_complex_example PRIVATE CGAL::Topological_simplification)
