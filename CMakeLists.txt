cmake_minimum_required(VERSION 3.25)
project(hexcp VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(HEXCP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXCP_TESTS "Build the tests" ON)

find_package(Gecode 6.2 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # geometry/ only

add_compile_options(-Wall -Wextra)
# Bit rows are counted with popcount: use the instruction on x86-64 (every
# x86-64 processor since 2008 has it). -DHEXCP_POPCNT=OFF for older ones.
option(HEXCP_POPCNT "Use the popcnt instruction on x86-64" ON)
if(HEXCP_POPCNT AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_compile_options(-mpopcnt)
endif()
if(HEXCP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Regina (Debian: regina-normal-dev) decides whether a mesh is a ball; without
# it the build still works and says it cannot decide.
option(HEXCP_REGINA "Use Regina to recognise 3-balls, if found" ON)
set(HEXCP_HAVE_REGINA OFF)
if(HEXCP_REGINA)
  find_path(REGINA_INCLUDE_DIR triangulation/dim3.h PATH_SUFFIXES regina-normal)
  find_library(REGINA_ENGINE_LIBRARY regina-engine)
  find_library(GMP_LIBRARY gmp)
  find_library(GMPXX_LIBRARY gmpxx)
  if(REGINA_INCLUDE_DIR AND REGINA_ENGINE_LIBRARY AND GMP_LIBRARY AND GMPXX_LIBRARY)
    set(HEXCP_HAVE_REGINA ON)
  endif()
endif()
message(STATUS "hexcp: Regina ball recognition: ${HEXCP_HAVE_REGINA}")

# One library per folder; each links only the folders below it, so that a
# call upward is a link error (and tests/layering.py checks the includes):
#   mesh  <-  geometry (Eigen, private)
#   mesh  <-  state (the partial-mesh state; Gecode's kernel)
#   mesh  <-  symmetry (automorphisms, canonical codes; no Gecode)
#   state, symmetry  <-  propagators  <-  branchers  <-  model  <-  search  <-  simplify
#   mesh, symmetry  <-  shelling (beside model)
#   mesh, symmetry, geometry  <-  construct (beside model)
#   everything  <-  app (hexcp), examples
function(hexcp_folder_sources var folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  set(${var} ${sources} PARENT_SCOPE)
endfunction()

hexcp_folder_sources(HEXCP_MESH_SOURCES mesh)
list(REMOVE_ITEM HEXCP_MESH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mesh/ball_test_regina.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/mesh/ball_test_none.cpp)
if(HEXCP_HAVE_REGINA)
  list(APPEND HEXCP_MESH_SOURCES mesh/ball_test_regina.cpp)
else()
  list(APPEND HEXCP_MESH_SOURCES mesh/ball_test_none.cpp)
endif()
add_library(hexcp_mesh STATIC ${HEXCP_MESH_SOURCES})
target_include_directories(hexcp_mesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(HEXCP_HAVE_REGINA)
  target_include_directories(hexcp_mesh SYSTEM PRIVATE ${REGINA_INCLUDE_DIR})
  target_link_libraries(hexcp_mesh PRIVATE ${REGINA_ENGINE_LIBRARY} ${GMPXX_LIBRARY} ${GMP_LIBRARY})
endif()

# geometry/: placement, element quality, untangling; Eigen is private to it.
hexcp_folder_sources(HEXCP_GEOMETRY_SOURCES geometry)
add_library(hexcp_geometry STATIC ${HEXCP_GEOMETRY_SOURCES})
target_link_libraries(hexcp_geometry PUBLIC hexcp_mesh PRIVATE Eigen3::Eigen)

# state/: the partial mesh the search builds and the space's one state of it.
hexcp_folder_sources(HEXCP_STATE_SOURCES state)
add_library(hexcp_state STATIC ${HEXCP_STATE_SOURCES})
target_link_libraries(hexcp_state PUBLIC hexcp_mesh Gecode::kernel)

# symmetry/: automorphisms, isomorphism, canonical codes and forms, the
# dominance test (no Gecode): under the rules and the shelling engine.
hexcp_folder_sources(HEXCP_SYMMETRY_SOURCES symmetry)
add_library(hexcp_symmetry STATIC ${HEXCP_SYMMETRY_SOURCES})
target_link_libraries(hexcp_symmetry PUBLIC hexcp_mesh)

# Precompiled Gecode (and, below, Boost and doctest) headers: parsing them is
# most of a translation unit's compile time (docs/benchmarks/build.md).
# -DHEXCP_PCH=OFF builds without: the sanitizer build of scripts/run-tests.sh
# does, so that a file that does not include what it uses fails there.
option(HEXCP_PCH "Precompile the Gecode, Boost and doctest headers" ON)
function(hexcp_precompile target)
  if(HEXCP_PCH)
    target_precompile_headers(${target} PRIVATE <gecode/kernel.hh> <gecode/int.hh> <gecode/search.hh>
                              <memory> <string> <vector> ${ARGN})
  endif()
endfunction()

hexcp_folder_sources(HEXCP_PROPAGATORS_SOURCES propagators)
add_library(hexcp_propagators STATIC ${HEXCP_PROPAGATORS_SOURCES})
target_link_libraries(hexcp_propagators PUBLIC hexcp_state hexcp_symmetry Gecode::minimodel Gecode::int)
hexcp_precompile(hexcp_propagators)

hexcp_folder_sources(HEXCP_BRANCHERS_SOURCES branchers)
add_library(hexcp_branchers STATIC ${HEXCP_BRANCHERS_SOURCES})
target_link_libraries(hexcp_branchers PUBLIC hexcp_propagators hexcp_symmetry)
hexcp_precompile(hexcp_branchers)

# shelling/: the Chapter 5 engine (quad flips, shelling search, table of
# small shellable boundaries), beside model/: mesh/ and symmetry/ only.
hexcp_folder_sources(HEXCP_SHELLING_SOURCES shelling)
add_library(hexcp_shelling STATIC ${HEXCP_SHELLING_SOURCES})
target_link_libraries(hexcp_shelling PUBLIC hexcp_symmetry hexcp_mesh)

hexcp_folder_sources(HEXCP_MODEL_SOURCES model)
add_library(hexcp_model STATIC ${HEXCP_MODEL_SOURCES})
target_link_libraries(hexcp_model PUBLIC hexcp_branchers hexcp_propagators)
# (no precompiled headers: with them g++ 12 warns -Warray-bounds, falsely,
# on the string literals of the rule names; one file, little to gain)

# MPI (Debian: libboost-mpi-dev, openmpi-bin) runs the decomposed search over
# several processes (hexcp search --mpi); without it the build still works
# and --mpi says it is off.
option(HEXCP_MPI "Build the MPI search, if Boost.MPI and MPI are found" ON)
set(HEXCP_HAVE_MPI OFF)
if(HEXCP_MPI)
  find_package(MPI QUIET COMPONENTS CXX)
  find_package(boost_mpi 1.74 CONFIG QUIET)
  if(MPI_CXX_FOUND AND boost_mpi_FOUND)
    set(HEXCP_HAVE_MPI ON)
  endif()
endif()
message(STATUS "hexcp: MPI search: ${HEXCP_HAVE_MPI}")

# Gecode 6.2's parallel DFS with its termination race fixed (search/gecode_par/,
# docs/gecode-par-dfs-race.md): a build step copies the installed headers of
# the engine with the one-line fix into the build tree, and stops the build
# if they are not the Gecode 6.2.0 headers the fix was made for.
set(HEXCP_GECODE_PAR_DIR ${CMAKE_CURRENT_BINARY_DIR}/gecode_par_fixed)
set(HEXCP_GECODE_PAR_HEADERS)
foreach(h engine.hh engine.hpp dfs.hh dfs.hpp path.hh path.hpp)
  list(APPEND HEXCP_GECODE_PAR_HEADERS ${HEXCP_GECODE_PAR_DIR}/hexcp_gecode_par/${h})
endforeach()
add_custom_command(
  OUTPUT ${HEXCP_GECODE_PAR_HEADERS}
  COMMAND ${CMAKE_COMMAND} -DGECODE_INCLUDE_DIR=${Gecode_INCLUDE_DIR} -DOUT_DIR=${HEXCP_GECODE_PAR_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/search/gecode_par/patch_gecode_par.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/search/gecode_par/patch_gecode_par.cmake
          ${Gecode_INCLUDE_DIR}/gecode/search/par/engine.hh ${Gecode_INCLUDE_DIR}/gecode/search/par/engine.hpp
          ${Gecode_INCLUDE_DIR}/gecode/search/par/dfs.hh ${Gecode_INCLUDE_DIR}/gecode/search/par/dfs.hpp
          ${Gecode_INCLUDE_DIR}/gecode/search/par/path.hh ${Gecode_INCLUDE_DIR}/gecode/search/par/path.hpp
  COMMENT "Patching Gecode 6.2's parallel DFS (Worker::steal: busy before the victim's lock is released)"
  VERBATIM)
add_library(hexcp_gecode_par STATIC search/gecode_par/fixed_dfs.cpp ${HEXCP_GECODE_PAR_HEADERS})
target_include_directories(hexcp_gecode_par PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(hexcp_gecode_par SYSTEM PRIVATE ${HEXCP_GECODE_PAR_DIR})
target_link_libraries(hexcp_gecode_par PUBLIC Gecode::search Gecode::kernel)

# The reproducer of the race (stock engine against the fixed one).
add_executable(gecode_par_race bench/gecode_par_race.cpp)
target_link_libraries(gecode_par_race PRIVATE hexcp_gecode_par Gecode::minimodel Gecode::int)

hexcp_folder_sources(HEXCP_SEARCH_SOURCES search)
list(REMOVE_ITEM HEXCP_SEARCH_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/search/mpi_search.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/search/mpi_none.cpp)
if(HEXCP_HAVE_MPI)
  list(APPEND HEXCP_SEARCH_SOURCES search/mpi_search.cpp)
else()
  list(APPEND HEXCP_SEARCH_SOURCES search/mpi_none.cpp)
endif()
add_library(hexcp_search STATIC ${HEXCP_SEARCH_SOURCES})
target_link_libraries(hexcp_search PUBLIC hexcp_model PRIVATE hexcp_gecode_par)
hexcp_precompile(hexcp_search)
if(HEXCP_HAVE_MPI)
  target_link_libraries(hexcp_search PRIVATE Boost::mpi MPI::MPI_CXX)
endif()

# simplify/: cavity remeshing (thesis 4.2), an application of the search.
hexcp_folder_sources(HEXCP_SIMPLIFY_SOURCES simplify)
add_library(hexcp_simplify STATIC ${HEXCP_SIMPLIFY_SOURCES})
target_link_libraries(hexcp_simplify PUBLIC hexcp_search hexcp_shelling hexcp_geometry)
hexcp_precompile(hexcp_simplify)

# construct/: Erickson's construction (thesis 5.3), buffer cells meshed by
# templates: beside model/, on mesh/, symmetry/ and geometry/ (no Gecode).
# The templates of examples/data/templates/ are compiled in (a file per
# build, written again when one changes): hexcp construct needs no data
# directory.
file(GLOB HEXCP_TEMPLATE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/examples/data/templates/*.mesh)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${HEXCP_TEMPLATE_FILES})
set(HEXCP_TEMPLATES_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_templates.cpp)
set(tpl_text "// Generated by CMakeLists.txt from examples/data/templates/*.mesh: do not edit.\n")
string(APPEND tpl_text "#include \"construct/builtin_templates.hpp\"\nnamespace hexcp::construct {\n")
string(APPEND tpl_text "const BuiltinTemplateFile builtin_template_files[] = {\n")
foreach(f IN LISTS HEXCP_TEMPLATE_FILES)
  get_filename_component(n ${f} NAME)
  file(READ ${f} body)
  string(APPEND tpl_text "{\"${n}\", R\"hexcp_template(${body})hexcp_template\"},\n")
endforeach()
string(APPEND tpl_text "{nullptr, nullptr}};\n}  // namespace hexcp::construct\n")
file(CONFIGURE OUTPUT ${HEXCP_TEMPLATES_CPP} CONTENT "${tpl_text}" @ONLY)
hexcp_folder_sources(HEXCP_CONSTRUCT_SOURCES construct)
add_library(hexcp_construct STATIC ${HEXCP_CONSTRUCT_SOURCES} ${HEXCP_TEMPLATES_CPP})
target_link_libraries(hexcp_construct PUBLIC hexcp_symmetry hexcp_geometry hexcp_mesh)

# The command: its parts are a library (the fuzz test calls the job reader),
# main.cpp the program.
hexcp_folder_sources(HEXCP_APP_SOURCES app)
list(REMOVE_ITEM HEXCP_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
add_library(hexcp_app STATIC ${HEXCP_APP_SOURCES})
target_link_libraries(hexcp_app PUBLIC hexcp_simplify hexcp_search hexcp_shelling hexcp_construct hexcp_geometry
                      Boost::program_options)
target_compile_definitions(hexcp_app PUBLIC HEXCP_VERSION="${PROJECT_VERSION}")
hexcp_precompile(hexcp_app <boost/program_options.hpp>)
add_executable(hexcp app/main.cpp)
target_link_libraries(hexcp PRIVATE hexcp_app)

file(GLOB HEXCP_EXAMPLES CONFIGURE_DEPENDS examples/*.cpp)
foreach(src IN LISTS HEXCP_EXAMPLES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hexcp_search)
  target_compile_definitions(${name} PRIVATE HEXCP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/examples/data")
endforeach()

if(HEXCP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
