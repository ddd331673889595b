# Topological_simplification: prescribed topological simplification of shapes,
# a header-only CGAL-style package. The library is the INTERFACE target
# CGAL::Topological_simplification; examples, the tool, tests and benchmarks
# are the binaries.
cmake_minimum_required(VERSION 3.20)
project(Topological_simplification VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(TOPOSIMP_TOP_LEVEL ON)
else()
  set(TOPOSIMP_TOP_LEVEL OFF)
endif()

option(TOPOSIMP_BUILD_EXAMPLES "Build the examples and the topo_simplify tool" ${TOPOSIMP_TOP_LEVEL})
option(TOPOSIMP_BUILD_TESTS "Build the test suite" ${TOPOSIMP_TOP_LEVEL})
option(TOPOSIMP_BUILD_BENCHMARKS "Build the benchmarks" ${TOPOSIMP_TOP_LEVEL})
# TetGen (AGPL-3.0) serves the tetrahedral route for meshes only; without it
# every other part is built and meshes go through the cubical route.
option(TOPOSIMP_WITH_TETGEN "Use TetGen, when found, for the tetrahedral mesh route" ON)
# The Python package: on by default when Debian's pybind11 (pybind11-dev) and
# a Python with numpy are found.
option(TOPOSIMP_WITH_PYTHON "Build the Python package when pybind11 is found" ON)
# libFuzzer harnesses of every reader and writer (clang only; CI builds them
# in its sanitizer build and runs them).
option(TOPOSIMP_BUILD_FUZZERS "Build the fuzz harnesses (needs clang and libFuzzer)" OFF)

if(TOPOSIMP_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(TOPOSIMP_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  find_program(CCACHE_PROGRAM ccache)
  if(CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)

# CGAL would otherwise force its own build type and flags on the project.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
set(TOPOSIMP_HAS_TETGEN OFF)
if(TOPOSIMP_WITH_TETGEN)
  find_package(TetGen)
  if(TetGen_FOUND)
    set(TOPOSIMP_HAS_TETGEN ON)
  endif()
endif()
if(TOPOSIMP_HAS_TETGEN)
  message(STATUS "TetGen: found (${TetGen_LIBRARY}); the tetrahedral mesh route is built")
else()
  message(STATUS "TetGen: not used (not found, or TOPOSIMP_WITH_TETGEN=OFF); everything but the tetrahedral mesh "
                 "route is built, and meshes go through the cubical route")
endif()

add_library(Topological_simplification INTERFACE)
add_library(CGAL::Topological_simplification ALIAS Topological_simplification)
target_include_directories(Topological_simplification INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(Topological_simplification INTERFACE cxx_std_17)
target_link_libraries(Topological_simplification INTERFACE
  CGAL::CGAL Boost::headers Eigen3::Eigen ZLIB::ZLIB Threads::Threads)
if(TOPOSIMP_HAS_TETGEN)
  # The macro tells the headers that the tetrahedral route can be compiled.
  target_link_libraries(Topological_simplification INTERFACE TetGen::TetGen)
  target_compile_definitions(Topological_simplification INTERFACE CGAL_TOPOLOGICAL_SIMPLIFICATION_LINKED_WITH_TETGEN)
endif()
set_target_properties(Topological_simplification PROPERTIES EXPORT_NAME Topological_simplification)

# TIFF stacks are read and written through libtiff (shapes/io/read_tiff.h, write_volume()).
find_package(TIFF REQUIRED)
target_link_libraries(Topological_simplification INTERFACE TIFF::TIFF)
# Figures (render_mesh_views(), then write_png()) are PNG files written through libpng.
find_package(PNG REQUIRED)
target_link_libraries(Topological_simplification INTERFACE PNG::PNG)

# --- install: headers, target, package config --------------------------------
include(CMakePackageConfigHelpers)
set(TOPOSIMP_CONFIG_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Topological_simplification")
install(DIRECTORY include/CGAL/Topological_simplification DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/CGAL")
install(FILES include/CGAL/topological_simplification.h DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/CGAL")
install(TARGETS Topological_simplification EXPORT Topological_simplificationTargets)
install(EXPORT Topological_simplificationTargets NAMESPACE CGAL::
        DESTINATION "${TOPOSIMP_CONFIG_DIR}")
configure_package_config_file(cmake/Topological_simplificationConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/Topological_simplificationConfig.cmake"
  INSTALL_DESTINATION "${TOPOSIMP_CONFIG_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/Topological_simplificationConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/Topological_simplificationConfig.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/Topological_simplificationConfigVersion.cmake"
  cmake/FindTetGen.cmake
  DESTINATION "${TOPOSIMP_CONFIG_DIR}")

# --- binaries ------------------------------------------------------------------
if(TOPOSIMP_BUILD_EXAMPLES)
  add_subdirectory(examples/Topological_simplification)
endif()
if(TOPOSIMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test/Topological_simplification)
  if(TOPOSIMP_BUILD_FUZZERS)
    add_subdirectory(test/Topological_simplification/fuzz)
  endif()
endif()
if(TOPOSIMP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Topological_simplification)
endif()

set(TOPOSIMP_BUILD_PYTHON OFF)
if(TOPOSIMP_WITH_PYTHON)
  # Debian's interpreter, which has numpy, unless one is given: another
  # python3 may come first on PATH (pyenv).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  # FindPython before pybind11, so that pybind11 uses it.
  find_package(Python 3.7 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(TOPOSIMP_BUILD_PYTHON ON)
  endif()
endif()
if(TOPOSIMP_BUILD_PYTHON)
  message(STATUS "Python package: built for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")
  add_subdirectory(python)
else()
  message(STATUS "Python package: not built (TOPOSIMP_WITH_PYTHON=OFF, or pybind11-dev or Python not found)")
endif()

add_subdirectory(doc/Topological_simplification)
