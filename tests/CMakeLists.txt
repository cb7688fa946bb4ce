find_package(doctest 2.4 REQUIRED)
include(doctest)
file(GLOB HEXCP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(hexcp_tests main.cpp oracle.cpp ${HEXCP_TEST_SOURCES})
target_include_directories(hexcp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexcp_tests PRIVATE hexcp_simplify hexcp_search hexcp_shelling hexcp_construct hexcp_geometry doctest::doctest)
hexcp_precompile(hexcp_tests <doctest/doctest.h>)
# main.cpp defines doctest's implementation before it includes doctest.h.
set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_compile_definitions(hexcp_tests PRIVATE
  HEXCP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEXCP_BINARY="$<TARGET_FILE:hexcp>")
add_dependencies(hexcp_tests hexcp)
# One ctest entry per doctest test case, so that ctest -j runs them in parallel.
doctest_discover_tests(hexcp_tests)

# Command-line tests: each tests/cli/NAME.sh gets the hexcp binary and the source tree.
file(GLOB HEXCP_SHELL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t IN LISTS HEXCP_SHELL_TESTS)
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${t} $<TARGET_FILE:hexcp> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 300)
endforeach()

# The entries below that look for a line of output run through tests/expect_output.py: it
# requires the exit status too (PASS_REGULAR_EXPRESSION alone would pass a program that prints
# the line and then fails or crashes). tests/cli/expect_output.sh tests the wrapper itself.
set(EXPECT_OUTPUT python3 ${CMAKE_CURRENT_SOURCE_DIR}/expect_output.py)

# The example programs, at small levels.
foreach(ex pyramid_lower_bound spindle_lower_bound)
  add_test(NAME example.${ex} COMMAND ${EXPECT_OUTPUT}
           "proven here: no mesh with at most 5 interior vertices, none with at most 6 hexahedra"
           $<TARGET_FILE:${ex}> --interior 5 --hexes 6 --threads 2)
  set_tests_properties(example.${ex} PROPERTIES TIMEOUT 120)
  add_test(NAME example.${ex}.help COMMAND ${EXPECT_OUTPUT} "usage: ${ex} \\[--interior K\\]"
           $<TARGET_FILE:${ex}> --help)
  # An unknown argument is refused (status 2), not ignored.
  add_test(NAME example.${ex}.bad_argument COMMAND ${EXPECT_OUTPUT} --status 2 "unknown argument '--bogus'"
           $<TARGET_FILE:${ex}> --interior 3 --bogus)
endforeach()

# The benchmark harness, in a smoke mode (the cube, two levels).
add_test(NAME bench.smoke COMMAND ${EXPECT_OUTPUT} "cube.mesh,hexes,1,1,1,True"
         python3 ${PROJECT_SOURCE_DIR}/bench/search_levels.py
         $<TARGET_FILE:hexcp> ${PROJECT_SOURCE_DIR}/examples/data/cube.mesh --by hexes --from 1 --to 2 --cap 10)
set_tests_properties(bench.smoke PROPERTIES TIMEOUT 60)
add_test(NAME bench.suite_smoke COMMAND ${EXPECT_OUTPUT} "all strategies that finished agree"
         python3 ${PROJECT_SOURCE_DIR}/bench/suite.py $<TARGET_FILE:hexcp> --smoke --cap 30)
set_tests_properties(bench.suite_smoke PROPERTIES TIMEOUT 120)
add_test(NAME bench.anchor_smoke COMMAND ${EXPECT_OUTPUT} "anchor levels: 2 rows"
         python3 ${PROJECT_SOURCE_DIR}/bench/anchor_levels.py $<TARGET_FILE:hexcp>
         --smoke --series spindle-V --anchor none --cap 30 --out ${CMAKE_CURRENT_BINARY_DIR}/anchor_smoke)
set_tests_properties(bench.anchor_smoke PROPERTIES TIMEOUT 60)
add_test(NAME bench.parallel_smoke COMMAND ${EXPECT_OUTPUT} "parallel benchmark: all runs agree"
         python3 ${PROJECT_SOURCE_DIR}/bench/parallel.py $<TARGET_FILE:hexcp> --smoke)
set_tests_properties(bench.parallel_smoke PROPERTIES TIMEOUT 120)

# Gecode's work-stealing DFS with its termination race fixed (docs/gecode-par-dfs-race.md): the
# plain-Gecode reproducer, on the fixed engine only, must give the exact count (498) in every one
# of many runs at 8 threads (`gecode_par_race --engine stock` shows the stock engine losing).
add_test(NAME gecode_par.fixed_exact COMMAND gecode_par_race --engine fixed --runs 100 --threads 8)
set_tests_properties(gecode_par.fixed_exact PROPERTIES TIMEOUT 120)

# A deterministic mutational fuzzer over the readers (.mesh, .obj, .off, solution, job, plan and
# journal files; tests/fuzz_readers.cpp): every mutant is read or refused with a message naming its
# file; a sample also goes through the hexcp binary, which must exit 0, 1 or 2.
add_executable(hexcp_fuzz fuzz_readers.cpp)
target_link_libraries(hexcp_fuzz PRIVATE hexcp_app)
add_dependencies(hexcp_fuzz hexcp)
add_test(NAME fuzz.readers COMMAND hexcp_fuzz ${PROJECT_SOURCE_DIR} $<TARGET_FILE:hexcp> --mutants 3000 --seed 1)
set_tests_properties(fuzz.readers PROPERTIES TIMEOUT 120)

# No function outside tests/ longer than 60 lines (scripts/function_length.py), in every folder of
# C++ code.
add_test(NAME style.function_length COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/function_length.py
         ${PROJECT_SOURCE_DIR} app search mesh geometry state simplify examples model propagators branchers symmetry shelling
         construct bench)

# Every include is allowed by the CMake libraries' links (scripts/layering.py): no upward include,
# none across rooms, Eigen in geometry/ only, no Gecode below the rules.
add_test(NAME style.layering COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/layering.py ${PROJECT_SOURCE_DIR})

# The shelling benchmark harness, in a smoke mode (the table up to 5 hexahedra).
add_test(NAME bench.shelling_smoke COMMAND ${EXPECT_OUTPUT} "5,74,74,True"
         python3 ${PROJECT_SOURCE_DIR}/bench/shelling.py $<TARGET_FILE:hexcp> table --to 5 --dir ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.shelling_smoke PROPERTIES TIMEOUT 60)
# The trapezohedra benchmark, in a smoke mode (the cube and the spindle as trapezohedra, n <= 6 table).
add_test(NAME bench.trapezohedra_smoke COMMAND ${EXPECT_OUTPUT} "2 boundaries, every mesh a valid ball"
         python3 ${PROJECT_SOURCE_DIR}/bench/trapezohedra.py $<TARGET_FILE:hexcp> --smoke)
set_tests_properties(bench.trapezohedra_smoke PROPERTIES TIMEOUT 180)
# The simplification benchmark, in a smoke mode (the pentagonal trapezohedron's first mesh, 5 s).
add_test(NAME bench.simplify_smoke COMMAND ${EXPECT_OUTPUT} "simplify: 1 meshes, every result valid"
         python3 ${PROJECT_SOURCE_DIR}/bench/simplify.py $<TARGET_FILE:hexcp> --smoke)
set_tests_properties(bench.simplify_smoke PROPERTIES TIMEOUT 180)
