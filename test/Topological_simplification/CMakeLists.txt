# The test suite: Catch2 tests discovered by CTest. Few translation units and
# Catch2's main compiled once, because CGAL headers compile slowly. The suite
# is built with assertions on (-UNDEBUG) whatever the build type.
find_package(Catch2 2.13 REQUIRED)
include(Catch)

add_library(toposimp_catch_main OBJECT test_main.cpp)
target_link_libraries(toposimp_catch_main PUBLIC Catch2::Catch2)

set(toposimp_test_sources
  test_complexes.cpp
  test_connectivity.cpp
  test_contouring.cpp
  test_figures.cpp
  test_smoothing.cpp
  test_filtration.cpp
  test_mask_distance.cpp
  test_mesh_input.cpp
  test_persistence.cpp
  test_protected_cells.cpp
  test_selection.cpp
  test_skeleton.cpp
  test_simplification.cpp
  test_simplify_mesh.cpp
  test_simplicial_complexes.cpp
  test_triangulation_meshes.cpp
  test_volume_formats.cpp
  test_volume_io.cpp
  test_volume_oracles.cpp
  test_volume_output.cpp
  test_volume_view.cpp
  test_volume_writers.cpp)
if(TOPOSIMP_HAS_TETGEN)
  list(APPEND toposimp_test_sources test_tetrahedral.cpp) # the tetrahedral mesh route
endif()
# A test program over `sources`, with the suite's settings: assertions on,
# warnings, PHAT and GUDHI as oracles, the shared data folder.
function(toposimp_test_program name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE toposimp_catch_main CGAL::Topological_simplification)
  # -Wmaybe-uninitialized fires inside Boost.Graph templates, not in our code.
  target_compile_options(${name} PRIVATE -UNDEBUG -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_include_directories(${name} SYSTEM PRIVATE "${PHAT_INCLUDE_DIR}" "${GUDHI_INCLUDE_DIR}")
  # Tests of the shared data folder (tag [data]) skip at run time when it is absent.
  target_compile_definitions(${name} PRIVATE TOPOSIMP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endfunction()

# Oracles for the persistence tests: PHAT and GUDHI (header-only, system).
find_path(PHAT_INCLUDE_DIR phat/boundary_matrix.h REQUIRED)
find_path(GUDHI_INCLUDE_DIR gudhi/Bitmap_cubical_complex.h REQUIRED)
toposimp_test_program(toposimp_tests ${toposimp_test_sources})
target_include_directories(toposimp_tests PRIVATE "${PROJECT_SOURCE_DIR}/benchmark/Topological_simplification")
catch_discover_tests(toposimp_tests TEST_SPEC "~[data]~[heavy]" TEST_PREFIX "unit: " PROPERTIES LABELS unit)
catch_discover_tests(toposimp_tests TEST_SPEC "[data]" TEST_PREFIX "data: " PROPERTIES LABELS data)
# Cases of seconds in Release (minutes under the sanitizers, which skip them).
catch_discover_tests(toposimp_tests TEST_SPEC "[heavy]~[data]" TEST_PREFIX "heavy: " PROPERTIES LABELS heavy)

# Without TetGen the mesh route changes (the cubical complex is the default,
# the tetrahedral one an error), so its tests also form a program of their
# own: CI's build without TetGen compiles these, the examples and the tool,
# not the whole suite again.
if(NOT TOPOSIMP_HAS_TETGEN)
  toposimp_test_program(toposimp_mesh_route_tests test_mesh_input.cpp test_simplify_mesh.cpp)
  catch_discover_tests(toposimp_mesh_route_tests TEST_SPEC "~[data]" TEST_PREFIX "mesh route: "
                       PROPERTIES LABELS mesh_route)
endif()

# The threaded paths against one thread, in a small program of its own that
# CI also builds with ThreadSanitizer.
add_executable(toposimp_thread_check thread_check.cpp)
target_link_libraries(toposimp_thread_check PRIVATE CGAL::Topological_simplification)
target_compile_options(toposimp_thread_check PRIVATE -UNDEBUG -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
add_test(NAME threads_give_the_same_results COMMAND toposimp_thread_check)
set_tests_properties(threads_give_the_same_results PROPERTIES LABELS "unit;threads")

# The simple-vertex test of any dimension (the 4D voxel settling's) against
# the 3D one on all 2^26 neighbourhoods: 23 s in Release, so heavy.
add_executable(toposimp_simple_vertex_check simple_vertex_check.cpp)
target_link_libraries(toposimp_simple_vertex_check PRIVATE CGAL::Topological_simplification)
add_test(NAME simple_vertex_test_equals_the_3d_one_everywhere COMMAND toposimp_simple_vertex_check)
set_tests_properties(simple_vertex_test_equals_the_3d_one_everywhere PROPERTIES LABELS "unit;heavy")

# simplify_volume()'s memory estimate against measured peaks, each run in a
# child process (heavy: three sizes up to 128^3, and not under sanitizers).
add_executable(toposimp_memory_estimate_check memory_estimate_check.cpp)
target_link_libraries(toposimp_memory_estimate_check PRIVATE CGAL::Topological_simplification)
target_include_directories(toposimp_memory_estimate_check PRIVATE "${PROJECT_SOURCE_DIR}/benchmark/Topological_simplification")
add_test(NAME memory_estimate_within_15_percent_of_measured_peaks COMMAND toposimp_memory_estimate_check)
set_tests_properties(memory_estimate_within_15_percent_of_measured_peaks PROPERTIES LABELS "unit;heavy")

# The concept check must fail to compile with a message naming what is missing.
add_test(NAME concept_check_names_missing_requirement
  COMMAND "${CMAKE_CXX_COMPILER}" -std=c++17 -fsyntax-only
          "-I${PROJECT_SOURCE_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}/concept_check_fails.cpp")
set_tests_properties(concept_check_names_missing_requirement PROPERTIES
  PASS_REGULAR_EXPRESSION "CellComplex: the type must provide .for_each_cofacet"
  LABELS unit)

# Install into a temporary prefix and build a consumer project against it.
add_test(NAME install_and_consume
  COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
          -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake")
set_tests_properties(install_and_consume PROPERTIES LABELS install)

# The full batch of random simplification cases (1000); the unit run above
# covers a sample of 200.
add_test(NAME simplification_full_random_batch COMMAND toposimp_tests "[batch]")
set_tests_properties(simplification_full_random_batch PROPERTIES
  ENVIRONMENT TOPOSIMP_FULL_BATCH=1 LABELS heavy)

# The examples, run as a user runs them (each checks its own result: exit 0).
if(TOPOSIMP_BUILD_EXAMPLES)
  foreach(example cubical_complex_example simplify_cubical_2d simplify_cubical_3d simplify_triangulation_2
                  simplify_triangulation_3 simplify_triangulation_dD my_own_complex)
    add_test(NAME example_${example} COMMAND ${example})
    set_tests_properties(example_${example} PROPERTIES LABELS "examples" WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endforeach()
  set_tests_properties(example_my_own_complex PROPERTIES
    PASS_REGULAR_EXPRESSION "input   \\(b0, b1\\) = \\(1, 1\\).*result  \\(b0, b1\\) = \\(1, 0\\)")
  set_tests_properties(example_simplify_triangulation_3 PROPERTIES
    PASS_REGULAR_EXPRESSION "-> \\(1, 1, 0\\).*target reached, mesh verified")
endif()

# The command-line programs, run as a user runs them.
if(TOPOSIMP_BUILD_EXAMPLES)
  add_executable(toposimp_program_tests test_programs.cpp)
  target_link_libraries(toposimp_program_tests PRIVATE toposimp_catch_main CGAL::Topological_simplification)
  target_compile_options(toposimp_program_tests PRIVATE -UNDEBUG -Wall -Wextra)
  target_include_directories(toposimp_program_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(toposimp_program_tests PRIVATE
    TOPOSIMP_PERSISTENCE_DIAGRAM_EXE="$<TARGET_FILE:persistence_diagram>"
    TOPOSIMP_TOPO_SIMPLIFY_EXE="$<TARGET_FILE:topo_simplify>"
    TOPOSIMP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  add_dependencies(toposimp_program_tests persistence_diagram topo_simplify)
  # Tests of the shared data folder (tag [data]) skip at run time when it is
  # absent; the slow ones (tag [slow], minutes) are labelled heavy.
  catch_discover_tests(toposimp_program_tests TEST_SPEC "~[data]" TEST_PREFIX "programs: "
                       PROPERTIES LABELS programs)
  catch_discover_tests(toposimp_program_tests TEST_SPEC "[data]~[slow]" TEST_PREFIX "programs data: "
                       PROPERTIES LABELS data)
  catch_discover_tests(toposimp_program_tests TEST_SPEC "[data][slow]" TEST_PREFIX "programs slow: "
                       PROPERTIES LABELS heavy)
  # The HTML report in headless Chromium (scripts/install-dependencies
  # installs it; skipped, exit 77, where it is absent): drawn, no console
  # error, the colours in the canvas, 200 k triangles in under 2 s. Alone, so
  # that its load time is not the other tests' load.
  add_executable(toposimp_html_report_check html_report_check.cpp)
  target_link_libraries(toposimp_html_report_check PRIVATE CGAL::Topological_simplification)
  target_compile_options(toposimp_html_report_check PRIVATE -UNDEBUG -Wall -Wextra)
  target_include_directories(toposimp_html_report_check PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  add_dependencies(toposimp_html_report_check topo_simplify)
  add_test(NAME "browser: the HTML report in headless Chromium"
           COMMAND toposimp_html_report_check "$<TARGET_FILE:topo_simplify>")
  set_tests_properties("browser: the HTML report in headless Chromium" PROPERTIES
    LABELS browser SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 600)
  # Segmentations through the tool, every output read back and counted by
  # nibabel, tifffile and scipy (Debian's Python, which has them).
  add_test(NAME "programs: segmentations, checked by nibabel, tifffile and scipy"
           COMMAND /usr/bin/python3 "${CMAKE_CURRENT_SOURCE_DIR}/segmentation_oracle.py"
                   "$<TARGET_FILE:topo_simplify>" "${CMAKE_CURRENT_BINARY_DIR}/segmentation_oracle")
  set_tests_properties("programs: segmentations, checked by nibabel, tifffile and scipy" PROPERTIES LABELS programs)
endif()
