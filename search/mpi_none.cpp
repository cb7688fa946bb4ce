// hexcp — search: the MPI engine in a build without MPI.
#include <stdexcept>

#include "search/decomposed.hpp"

namespace hexcp::detail {

SearchStats run_decomposed_mpi(const Problem&, const ModelOptions&, const SearchOptions&,
                               const SolutionCallback&, const ProgressCallback&) {
  throw std::runtime_error(
      "this hexcp was built without MPI (install libboost-mpi-dev and openmpi-bin, then rebuild "
      "with -DHEXCP_MPI=ON)");
}

}  // namespace hexcp::detail

namespace hexcp {
bool mpi_available() { return false; }
}  // namespace hexcp
