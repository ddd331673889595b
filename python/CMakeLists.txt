# The Python package `topological_simplification`: the extension module
# `_core` (pybind11 from Debian), the package's .py files beside it in
# <build>/python, an install into the interpreter's site-packages, and the
# pytest suite as a CTest test. Included by the top-level CMakeLists.txt
# when TOPOSIMP_BUILD_PYTHON is on.

find_package(nlohmann_json 3 REQUIRED) # the report (shapes/io/simplification_report.h)

set(TOPOSIMP_PYTHON_PACKAGE_DIR "${CMAKE_BINARY_DIR}/python/topological_simplification")

# Several translation units, so that two cores build them at once.
pybind11_add_module(toposimp_python_core MODULE NO_EXTRAS
  src/module.cpp
  src/bind_persistence.cpp
  src/bind_simplify.cpp
  src/bind_mesh.cpp
  src/bind_io.cpp
  src/huge_pages.cpp)
target_link_libraries(toposimp_python_core PRIVATE CGAL::Topological_simplification nlohmann_json::nlohmann_json)
# Only PyInit__core leaves the module, so that its operator new
# (huge_pages.cpp) stays its own.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  target_link_options(toposimp_python_core PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map")
  set_property(TARGET toposimp_python_core APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/exports.map")
endif()
set_target_properties(toposimp_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY "${TOPOSIMP_PYTHON_PACKAGE_DIR}")

# The .py files, copied again whenever one changes (configure_file makes
# CMake re-run then), so the build tree is an importable package.
file(GLOB toposimp_python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/topological_simplification/*.py")
foreach(source IN LISTS toposimp_python_sources)
  get_filename_component(name "${source}" NAME)
  configure_file("${source}" "${TOPOSIMP_PYTHON_PACKAGE_DIR}/${name}" COPYONLY)
endforeach()

if(NOT DEFINED TOPOSIMP_PYTHON_INSTALL_DIR)
  # The interpreter's own site-packages (a venv's inside a venv), not
  # Debian's dist-packages, which belongs to dpkg.
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                  OUTPUT_VARIABLE toposimp_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(TOPOSIMP_PYTHON_INSTALL_DIR "${toposimp_platlib}" CACHE PATH "Where cmake --install puts the Python package")
endif()
install(TARGETS toposimp_python_core LIBRARY DESTINATION "${TOPOSIMP_PYTHON_INSTALL_DIR}/topological_simplification"
        COMPONENT python)
install(FILES ${toposimp_python_sources} DESTINATION "${TOPOSIMP_PYTHON_INSTALL_DIR}/topological_simplification"
        COMPONENT python)

if(TOPOSIMP_BUILD_TESTS)
  add_test(NAME python_tests
           COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TOPOSIMP_SHARED_DATA=${CMAKE_SOURCE_DIR}/../shared/data"
    LABELS python
    TIMEOUT 600)
  # cmake --install puts an importable package where it says (under a
  # DESTDIR here, so the test writes nothing outside the build folder).
  set(toposimp_python_stage "${CMAKE_BINARY_DIR}/python_install_test")
  add_test(NAME python_install
           COMMAND sh -c "rm -rf '${toposimp_python_stage}' && DESTDIR='${toposimp_python_stage}' '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --component python > /dev/null && cd / && PYTHONPATH='${toposimp_python_stage}${TOPOSIMP_PYTHON_INSTALL_DIR}' '${Python_EXECUTABLE}' -c 'import numpy, topological_simplification as ts; assert ts.__file__.startswith(\"${toposimp_python_stage}\"), ts.__file__; assert ts.simplify(numpy.random.default_rng(0).normal(size=(9, 9, 9)), target=(1, 0, 0)).betti_out == (1, 0, 0); print(ts.__file__)'")
  set_tests_properties(python_install PROPERTIES LABELS "install;python" TIMEOUT 120)
  # The example script, on its built-in mask.
  add_test(NAME python_example_simplify_mask
           COMMAND "${Python_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/examples/Topological_simplification/simplify_mask.py"
           WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(python_example_simplify_mask PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python" LABELS "python;examples" TIMEOUT 300)
endif()
