# The libFuzzer harnesses of fuzz_targets.h (option TOPOSIMP_BUILD_FUZZERS,
# clang only: Debian's clang and libfuzzer-14-dev). One fuzz binary for all
# targets, run as fuzz_<target> through links (run_fuzzers.sh makes them),
# and the generator of their seed corpora. CI builds them in its sanitizer
# build, so the harnesses run under AddressSanitizer and UBSan too.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "TOPOSIMP_BUILD_FUZZERS needs clang (configure with CXX=clang++-14)")
endif()

add_executable(toposimp_fuzz fuzz_main.cpp)
target_link_libraries(toposimp_fuzz PRIVATE CGAL::Topological_simplification)
target_compile_options(toposimp_fuzz PRIVATE -fsanitize=fuzzer -UNDEBUG)
target_link_options(toposimp_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(toposimp_fuzz_seeds make_seeds.cpp)
target_link_libraries(toposimp_fuzz_seeds PRIVATE CGAL::Topological_simplification)
target_compile_options(toposimp_fuzz_seeds PRIVATE -UNDEBUG)

# Every target once over its seeds (no fuzzing): the harnesses and the
# seeds agree; .ci/run then fuzzes each for a while.
add_test(NAME fuzz_targets_replay_their_seeds
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzers.sh" "${CMAKE_CURRENT_BINARY_DIR}" 0)
set_tests_properties(fuzz_targets_replay_their_seeds PROPERTIES LABELS fuzz TIMEOUT 600)
