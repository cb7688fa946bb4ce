// hexcp — propagators: uninitialised arrays in a space's memory. Gecode's
// Space::alloc<T> value-initialises every element; the rules' state is
// written right after allocation, so that work would be wasted at every
// clone.
#pragma once

#include <cstddef>

#include <gecode/kernel.hh>

namespace hexcp::prop {

template <class T>
T* raw_alloc(Gecode::Space& home, std::size_t n) {
  return static_cast<T*>(home.ralloc(sizeof(T) * (n ? n : 1)));
}

}  // namespace hexcp::prop
