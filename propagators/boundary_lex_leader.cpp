// hexcp — propagators: BoundaryLexLeader.
#include "propagators/boundary_lex_leader.hpp"

using namespace Gecode;

namespace hexcp::prop {

ExecStatus BoundaryLexLeader::post(Home home, const prop::HexVars& x, const prop::MeshStateView& s, int hex,
                                   const sym::BoundarySymmetry* sym) {
  (void)new (home) BoundaryLexLeader(home, x, s, hex, sym);
  return ES_OK;
}

Propagator* BoundaryLexLeader::copy(Space& home) { return new (home) BoundaryLexLeader(home, *this); }

ExecStatus BoundaryLexLeader::check_complete(Space&) {
  const Hex h = labels();
  if (!sym_->covers_boundary(h)) return ES_OK;  // the boundary layer did not grow
  std::vector<Hex> all = mesh().hexes();
  all.push_back(h);
  return sym_->lex_leader(all) ? ES_OK : ES_FAILED;
}

}  // namespace hexcp::prop
