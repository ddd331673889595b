# Benchmarks: Release timings against peers in the same run. Not tests.
add_library(toposimp_benchmark_support INTERFACE)
target_include_directories(toposimp_benchmark_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(filtration_benchmark filtration_benchmark.cpp)
target_link_libraries(filtration_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)

add_executable(simplification_benchmark simplification_benchmark.cpp)
target_link_libraries(simplification_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)

# Persistence against PHAT and GUDHI (system headers) in the same run.
find_path(PHAT_INCLUDE_DIR phat/boundary_matrix.h REQUIRED)
find_path(GUDHI_INCLUDE_DIR gudhi/Bitmap_cubical_complex.h REQUIRED)
add_executable(persistence_benchmark persistence_benchmark.cpp)
target_link_libraries(persistence_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)
target_include_directories(persistence_benchmark SYSTEM PRIVATE "${PHAT_INCLUDE_DIR}" "${GUDHI_INCLUDE_DIR}")

add_executable(pipeline_benchmark pipeline_benchmark.cpp)
target_link_libraries(pipeline_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)
target_compile_definitions(pipeline_benchmark PRIVATE TOPOSIMP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# Closed meshes through the tetrahedral path (TetGen).
if(TOPOSIMP_HAS_TETGEN)
  add_executable(mesh_benchmark mesh_benchmark.cpp)
  target_link_libraries(mesh_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)
  target_compile_definitions(mesh_benchmark PRIVATE TOPOSIMP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endif()

# Checksums of the results on the benchmark inputs (before and after a change
# that must not alter them).
add_executable(result_checksum result_checksum.cpp)
target_link_libraries(result_checksum PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)
target_compile_definitions(result_checksum PRIVATE TOPOSIMP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")

# Binary masks: the distance transform's time, and the noisy-torus mask on its three filtrations.
add_executable(mask_distance_benchmark mask_distance_benchmark.cpp)
target_link_libraries(mask_distance_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)

# Label maps: every label on its box, against one whole-volume run.
add_executable(label_map_benchmark label_map_benchmark.cpp)
target_link_libraries(label_map_benchmark PRIVATE CGAL::Topological_simplification toposimp_benchmark_support)
