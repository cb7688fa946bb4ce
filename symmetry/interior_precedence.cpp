// hexcp — symmetry: value precedence over the interior labels.
#include "symmetry/interior_precedence.hpp"

#include <gecode/minimodel.hh>

namespace hexcp::sym {

void post_interior_precedence(Gecode::Home home, const Gecode::IntVarArgs& x, const Problem& pb) {
  const int v = pb.labels() - pb.nb();
  if (v < 2) return;
  Gecode::IntArgs c(v);
  for (int i = 0; i < v; ++i) c[i] = pb.nb() + i;
  Gecode::precede(home, x, c);
}

}  // namespace hexcp::sym
