// hexcp — search: the fixed parallel DFS, instantiated from the patched
// copy of Gecode 6.2's headers (made by patch_gecode_par.cmake).
#include "search/gecode_par/fixed_dfs.hpp"

#include <gecode/search/support.hh>
#include <hexcp_gecode_par/dfs.hh>

namespace hexcp::gecode_par {

Gecode::Search::Engine* fixed_dfs_engine(Gecode::Space* s, const Gecode::Search::Options& o) {
  namespace GS = Gecode::Search;
  const GS::Options to = o.expand();
  // One thread: Gecode's own sequential engine (it has no race).
  if (to.threads == 1.0) return GS::dfsengine(s, to);
  if (to.tracer) return new GS::ParFixed::DFS<GS::EdgeTraceRecorder>(s, to);
  return new GS::ParFixed::DFS<GS::NoTraceRecorder>(s, to);
}

}  // namespace hexcp::gecode_par
