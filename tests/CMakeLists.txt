find_package(doctest 2.4 REQUIRED)
include(doctest)
file(GLOB HEXCP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(hexcp_tests main.cpp ${HEXCP_TEST_SOURCES})
target_include_directories(hexcp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexcp_tests PRIVATE hexcp_search hexcp_shelling doctest::doctest)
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

# The example programs, at small levels.
foreach(ex pyramid_lower_bound spindle_lower_bound)
  add_test(NAME example.${ex} COMMAND ${ex} --interior 5 --hexes 6 --threads 2)
  set_tests_properties(example.${ex} PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "proven here: no mesh with at most 5 interior vertices, none with at most 6 hexahedra")
endforeach()

# The benchmark harness, in a smoke mode (the cube, two levels).
add_test(NAME bench.smoke COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/search_levels.py
         $<TARGET_FILE:hexcp> ${PROJECT_SOURCE_DIR}/examples/data/cube.mesh --by hexes --from 1 --to 2 --cap 10)
set_tests_properties(bench.smoke PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "cube.mesh,hexes,1,1,1,True")
add_test(NAME bench.suite_smoke COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/suite.py $<TARGET_FILE:hexcp> --smoke --cap 30)
set_tests_properties(bench.suite_smoke PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "all strategies that finished agree")
add_test(NAME bench.parallel_smoke COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/parallel.py $<TARGET_FILE:hexcp> --smoke)
set_tests_properties(bench.parallel_smoke PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "parallel benchmark: all runs agree")

# The shelling benchmark harness, in a smoke mode (the table up to 5 hexahedra).
add_test(NAME bench.shelling_smoke COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/shelling.py $<TARGET_FILE:hexcp>
         table --to 5 --dir ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(bench.shelling_smoke PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "5,74,74,True")
