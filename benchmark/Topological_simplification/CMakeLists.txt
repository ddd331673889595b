# Benchmarks: Release timings against peers in the same run. Not tests.
add_library(toposimp_benchmark_support INTERFACE)
target_include_directories(toposimp_benchmark_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(filtration_benchmark filtration_benchmark.cpp)
target_link_libraries(filtration_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)
