# A tiny project that uses an installed Topological_simplification through
# find_package, as a user's project would.
cmake_minimum_required(VERSION 3.20)
project(toposimp_consumer LANGUAGES CXX)
find_package(Topological_simplification 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE CGAL::Topological_simplification)
