// hexcp — search: Gecode 6.2's parallel depth-first search (work stealing)
// with its termination race fixed.
//
// The defect (docs/gecode-par-dfs-race.md): in Gecode 6.2's
// gecode/search/par/engine.hpp, Worker::steal releases the victim's lock
// and only then counts the thief busy. If the victim runs out of work in
// that window it reports itself idle, the busy count reaches zero, and the
// engine returns "no more solutions" (stopped() false: a complete search)
// while the stolen subtree is still unexplored. Its solutions are lost.
//
// The fix: count the thief busy before releasing the victim's lock. The
// engine here is Gecode's own, compiled from the installed headers with that
// one change (a build step, search/gecode_par/patch_gecode_par.cmake, copies
// them into namespace Gecode::Search::ParFixed and stops the build if they
// are not the 6.2.0 headers the change was made for).
//
// Soundness: the victim can only reach idle() after taking its own lock,
// which the thief holds until the busy count includes it, so the count is
// never zero while stolen work is outstanding. Deadlock: the fix takes the
// engine's search mutex inside a worker's mutex; no code takes a worker's
// mutex while holding the search mutex (idle, busy, stop, solution and
// next only ever hold the search mutex alone), so the order is acyclic.
//
// Use FixedDFS<T> where Gecode::DFS<T> would be used; with one thread it is
// Gecode's sequential DFS.
#pragma once

#include <gecode/search.hh>

namespace hexcp::gecode_par {

/// The engine for `s` under `o` (taken over as Gecode's DFS takes it):
/// Gecode's sequential DFS for one thread, the fixed parallel DFS otherwise.
Gecode::Search::Engine* fixed_dfs_engine(Gecode::Space* s, const Gecode::Search::Options& o);

template <class T>
class FixedDFS : public Gecode::Search::Base<T> {
 public:
  FixedDFS(T* s, const Gecode::Search::Options& o)
      : Gecode::Search::Base<T>(fixed_dfs_engine(s, o)) {}
};

}  // namespace hexcp::gecode_par
