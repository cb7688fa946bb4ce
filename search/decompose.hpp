// hexcp — search: the decomposition of the tree into subproblems (thesis
// 4.1.3, "embarrassingly parallel search").
//
// expand() explores the tree breadth-first from the root until at least
// `target` nodes are open (or none is left): the open nodes are the
// subproblems, and their subtrees partition what is left of the tree, so
// every solution is found in exactly one of them or during the expansion.
//
// A subproblem is also a Path: the choices from the root, each archived
// with Gecode's choice archive (Choice::archive) together with the
// alternative taken. replay() rebuilds the subproblem from a clone of the
// root by committing the archived choices, as Gecode's own recomputation
// does; it does not depend on the propagation reaching the same fixpoint
// as the original exploration, only on commit() depending on the choice
// alone (which the front brancher guarantees).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <gecode/search.hh>

#include "mesh/types.hpp"
#include "search/solution_sink.hpp"

namespace hexcp::detail {

/// The choices from the root to a node: per step the alternative taken,
/// the archive's length and the archive's words.
struct Path {
  std::vector<unsigned> words;
  unsigned depth = 0;  ///< number of steps
  void push(unsigned alternative, const Gecode::Archive& choice);
};

struct OpenNode {
  Gecode::Space* space = nullptr;
  Path path;  ///< empty unless paths were asked for
};

struct Expansion {
  std::vector<OpenNode> open;        ///< the subproblems, in breadth-first order
  Gecode::Search::Statistics stats;  ///< the nodes expanded (open ones not counted)
  bool stopped = false;              ///< should_stop() said so
};

/// Breadth-first expansion of `root` (a HexSpace, taken over) to at least
/// `target` open nodes. Solutions met on the way go to `sink`. Asks
/// `should_stop` every 1024 expansions.
Expansion expand(Gecode::Space* root, std::size_t target, bool keep_paths, SolutionSink& sink,
                 const std::function<bool(const Gecode::Search::Statistics&)>& should_stop);

/// The subproblem at `path`, made from `start` (a clone of the root, taken
/// over). Throws std::runtime_error if the path does not fit the tree (a
/// node on it fails or a choice cannot be read).
Gecode::Space* replay(Gecode::Space* start, const Path& path);

/// A solution as the front brancher reports it.
struct Solution {
  std::vector<Hex> hexes;
  int interior = 0;
};

}  // namespace hexcp::detail
