# hexcp — the build step that makes Gecode 6.2's parallel DFS sound.
#
#   cmake -DGECODE_INCLUDE_DIR=/usr/include -DOUT_DIR=DIR -P patch_gecode_par.cmake
#
# Copies the six headers of Gecode's parallel DFS (gecode/search/par/
# engine, dfs, path; .hh and .hpp) into OUT_DIR/hexcp_gecode_par/, moves them
# from namespace Gecode::Search::Par to Gecode::Search::ParFixed (so that
# the copy and the engine inside libgecodesearch never meet), and applies
# one change: Worker::steal counts the thief busy BEFORE it releases the
# victim's lock, not after (docs/gecode-par-dfs-race.md). Nothing else
# differs from the installed engine.
#
# The change was made for Debian's Gecode 6.2.0 headers (libgecode-dev
# 6.2.0-5, identical to upstream's release-6.2.0): if any of the six files
# is not byte for byte the one it was made for, this step stops the build
# with an error rather than patch code it has not been checked against.
cmake_minimum_required(VERSION 3.25)

set(_expected
  "engine.hh=ad053042a01634e3b88ee3aa02574a6c688f9785f1c87de1577d14af9c71d486"
  "engine.hpp=6e437fc7803523cf774023e606bb6ff32fe7246c9df48e3d040a1cae254d852f"
  "dfs.hh=996797528f2ae872ba44c805ad6207bf89dd7f4274842729ddb07ff5771169e1"
  "dfs.hpp=e2747c8c41b130e75f68ae4ed0d0926d9ca72a06d6d63594e53cc83c436fcb3a"
  "path.hh=2d292a8e5bf61160f5ed0b90eda3f2059fe626f52e4b2cab93a3a3f2f23a860d"
  "path.hpp=3c2958bada98a0e42c8b582e27f176a983ee83f31985fa6e1a0e120f995abeca")

# The lines of Worker::steal as Gecode 6.2.0 has them, and as fixed.
set(_race [=[
    m.acquire();
    Space* s = path.steal(*this,d,myt,ot);
    m.release();
    // Tell that there will be one more busy worker
    if (s != NULL)
      engine().busy();
    return s;
]=])
set(_fixed [=[
    m.acquire();
    Space* s = path.steal(*this,d,myt,ot);
    // Tell that there will be one more busy worker. hexcp: while the
    // victim is still locked, so that the victim cannot go idle first and
    // let the busy count reach zero with the stolen work outstanding.
    if (s != NULL)
      engine().busy();
    m.release();
    return s;
]=])

if(NOT GECODE_INCLUDE_DIR OR NOT OUT_DIR)
  message(FATAL_ERROR "patch_gecode_par.cmake: give -DGECODE_INCLUDE_DIR=... -DOUT_DIR=...")
endif()
set(_out "${OUT_DIR}/hexcp_gecode_par")
file(MAKE_DIRECTORY "${_out}")
foreach(_entry IN LISTS _expected)
  string(REGEX REPLACE "=.*" "" _name "${_entry}")
  string(REGEX REPLACE ".*=" "" _sha "${_entry}")
  set(_in "${GECODE_INCLUDE_DIR}/gecode/search/par/${_name}")
  if(NOT EXISTS "${_in}")
    message(FATAL_ERROR "hexcp: ${_in} is missing: the fixed parallel DFS is made from Gecode "
                        "6.2.0's headers (Debian: libgecode-dev)")
  endif()
  file(SHA256 "${_in}" _got)
  if(NOT _got STREQUAL _sha)
    message(FATAL_ERROR
      "hexcp: ${_in} is not the Gecode 6.2.0 header the fix of the parallel DFS was made for "
      "(SHA-256 ${_got}, expected ${_sha}). Check whether this Gecode still has the race of "
      "docs/gecode-par-dfs-race.md, then update search/gecode_par/patch_gecode_par.cmake.")
  endif()
  file(READ "${_in}" _text)
  string(REPLACE "namespace Gecode { namespace Search { namespace Par {"
                 "namespace Gecode { namespace Search { namespace ParFixed {" _text "${_text}")
  string(REPLACE "#include <gecode/search/par/" "#include <hexcp_gecode_par/" _text "${_text}")
  string(REPLACE "__GECODE_SEARCH_PAR_" "__HEXCP_GECODE_SEARCH_PARFIXED_" _text "${_text}")
  if(_name STREQUAL "engine.hpp")
    string(FIND "${_text}" "${_race}" _at)
    if(_at LESS 0)
      message(FATAL_ERROR
        "hexcp: ${_in}: Worker::steal is not as expected; the fix cannot be applied")
    endif()
    string(REPLACE "${_race}" "${_fixed}" _text "${_text}")
  endif()
  # Written only when it changes, so that a re-run does not rebuild.
  set(_dst "${_out}/${_name}")
  set(_old "")
  if(EXISTS "${_dst}")
    file(READ "${_dst}" _old)
  endif()
  if(NOT _old STREQUAL _text)
    file(WRITE "${_dst}" "${_text}")
  endif()
endforeach()
file(TOUCH "${_out}/stamp")
