# FindGecode — Debian's libgecode-dev ships neither a CMake package config
# nor a pkg-config file. This module finds the headers and libraries and
# defines imported targets:
#   Gecode::support Gecode::kernel Gecode::int Gecode::set Gecode::search
#   Gecode::minimodel Gecode::driver Gecode::gist
# each linking its dependencies, plus Gecode_VERSION (from gecode/support/config.hpp).
find_path(Gecode_INCLUDE_DIR gecode/kernel.hh)
set(_gecode_components support kernel int set float search minimodel gist driver)
foreach(_c IN LISTS _gecode_components)
  find_library(Gecode_${_c}_LIBRARY NAMES gecode${_c})
endforeach()

if(Gecode_INCLUDE_DIR AND EXISTS "${Gecode_INCLUDE_DIR}/gecode/support/config.hpp")
  file(STRINGS "${Gecode_INCLUDE_DIR}/gecode/support/config.hpp" _gv
       REGEX "^#define GECODE_VERSION \"[0-9.]+\"")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Gecode_VERSION "${_gv}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Gecode
  REQUIRED_VARS Gecode_INCLUDE_DIR Gecode_support_LIBRARY Gecode_kernel_LIBRARY
                Gecode_int_LIBRARY Gecode_search_LIBRARY Gecode_minimodel_LIBRARY
  VERSION_VAR Gecode_VERSION)

if(Gecode_FOUND)
  find_package(Threads REQUIRED)
  set(_gecode_deps_support Threads::Threads)
  set(_gecode_deps_kernel Gecode::support)
  set(_gecode_deps_int Gecode::kernel)
  set(_gecode_deps_set Gecode::int)
  set(_gecode_deps_float Gecode::int)
  set(_gecode_deps_search Gecode::kernel)
  set(_gecode_deps_minimodel Gecode::int Gecode::set Gecode::search)
  set(_gecode_deps_gist Gecode::search Gecode::int)
  # Debian's Gecode defines GECODE_HAS_GIST: the driver needs gist.
  set(_gecode_deps_driver Gecode::gist Gecode::minimodel)
  foreach(_c IN LISTS _gecode_components)
    if(Gecode_${_c}_LIBRARY AND NOT TARGET Gecode::${_c})
      add_library(Gecode::${_c} UNKNOWN IMPORTED)
      set_target_properties(Gecode::${_c} PROPERTIES
        IMPORTED_LOCATION "${Gecode_${_c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${Gecode_INCLUDE_DIR}")
      set(_deps)
      foreach(_d IN LISTS _gecode_deps_${_c})
        if(TARGET ${_d} OR _d MATCHES "^Gecode::")
          list(APPEND _deps ${_d})
        endif()
      endforeach()
      set_property(TARGET Gecode::${_c} PROPERTY INTERFACE_LINK_LIBRARIES "${_deps}")
    endif()
  endforeach()
endif()
mark_as_advanced(Gecode_INCLUDE_DIR)
