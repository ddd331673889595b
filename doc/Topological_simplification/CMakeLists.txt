# The HTML manual of Topological_simplification, built by doxygen.
#
# Added unconditionally by the top-level CMakeLists.txt. When doxygen is found:
#   - the target `doc` (not part of ALL) builds the manual into
#     <build>/doc/Topological_simplification/html;
#   - with TOPOSIMP_BUILD_TESTS, the CTest test `doc_builds_without_warnings`
#     (label `doc`) builds it too and fails on any doxygen warning.
# When doxygen is not found, nothing is added.

find_package(Doxygen QUIET)

if(NOT DOXYGEN_FOUND)
  message(STATUS "Topological_simplification: doxygen not found; the `doc` target "
                 "and the documentation test are not available")
  return()
endif()

get_filename_component(TOPOSIMP_DOC_SOURCE_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(TOPOSIMP_DOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(TOPOSIMP_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
set(TOPOSIMP_DOC_VERSION "${PROJECT_VERSION}")
set(TOPOSIMP_DOXYFILE "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile")

configure_file("${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in" "${TOPOSIMP_DOXYFILE}" @ONLY)

# Doxygen reads the sources itself; the target always reruns it.
add_custom_target(doc
  COMMAND "${DOXYGEN_EXECUTABLE}" "${TOPOSIMP_DOXYFILE}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  COMMENT "Building the Topological_simplification manual with doxygen (warnings are errors)"
  VERBATIM)

if(TOPOSIMP_BUILD_TESTS)
  # WARN_AS_ERROR = FAIL_ON_WARNINGS makes doxygen exit non-zero after any
  # warning; the regular expressions also catch a warning or error that doxygen
  # reports without failing.
  add_test(NAME doc_builds_without_warnings
           COMMAND "${DOXYGEN_EXECUTABLE}" "${TOPOSIMP_DOXYFILE}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(doc_builds_without_warnings PROPERTIES
    LABELS doc
    FAIL_REGULAR_EXPRESSION "warning:;error:")
endif()
