// hexcp — search: the decomposition into subproblems.
#include "search/decompose.hpp"

#include <deque>
#include <memory>
#include <stdexcept>

#include "model/hex_space.hpp"

namespace hexcp::detail {

void Path::push(unsigned alternative, const Gecode::Archive& choice) {
  words.push_back(alternative);
  words.push_back(static_cast<unsigned>(choice.size()));
  for (int i = 0; i < choice.size(); ++i) words.push_back(choice[i]);
  ++depth;
}

Expansion expand(Gecode::Space* root, std::size_t target, bool keep_paths, SolutionSink& sink,
                 const std::function<bool(const Gecode::Search::Statistics&)>& should_stop) {
  Expansion res;
  struct Item {
    Gecode::Space* space;
    Path path;
  };
  std::deque<Item> open;
  open.push_back({root, {}});
  std::size_t expanded = 0;
  target = std::max<std::size_t>(target, 1);
  while (!open.empty() && open.size() < target) {
    Item it = std::move(open.front());
    open.pop_front();
    ++res.stats.node;
    res.stats.depth = std::max<unsigned long>(res.stats.depth, it.path.depth);
    const Gecode::SpaceStatus status = it.space->status(res.stats);
    if (status != Gecode::SS_BRANCH) {  // a leaf: a failure or a mesh
      if (status == Gecode::SS_FAILED) ++res.stats.fail;
      else sink.found(static_cast<const HexSpace&>(*it.space));
      delete it.space;
      continue;
    }
    const Gecode::Choice* ch = it.space->choice();
    Gecode::Archive archive;
    if (keep_paths) ch->archive(archive);
    const unsigned alts = ch->alternatives();
    for (unsigned a = 0; a < alts; ++a) {
      Gecode::Space* c = a + 1 < alts ? it.space->clone() : it.space;
      c->commit(*ch, a);
      if (c->failed()) {
        // Failed by the commit itself (the brancher's failing choices do
        // this): a leaf, counted now, not a subproblem.
        ++res.stats.node;
        ++res.stats.fail;
        res.stats.depth = std::max<unsigned long>(res.stats.depth, it.path.depth + 1);
        delete c;
        continue;
      }
      Item child{c, {}};
      if (keep_paths) {
        child.path = it.path;
        child.path.push(a, archive);
      } else {
        child.path.depth = it.path.depth + 1;
      }
      open.push_back(std::move(child));
    }
    delete ch;
    if (++expanded % 1024 == 0 && should_stop(res.stats)) {
      res.stopped = true;
      break;
    }
  }
  res.open.reserve(open.size());
  for (Item& it : open) res.open.push_back({it.space, std::move(it.path)});
  return res;
}

Gecode::Space* replay(Gecode::Space* start, const Path& path) {
  std::unique_ptr<Gecode::Space> s(start);
  std::size_t i = 0;
  const auto& w = path.words;
  for (unsigned step = 0; step < path.depth; ++step) {
    if (i + 2 > w.size()) throw std::runtime_error("subproblem path is truncated");
    const unsigned alt = w[i], n = w[i + 1];
    i += 2;
    if (i + n > w.size()) throw std::runtime_error("subproblem path is truncated");
    if (s->status() != Gecode::SS_BRANCH)
      throw std::runtime_error("subproblem path leaves the tree at step " + std::to_string(step + 1));
    Gecode::Archive e;
    for (unsigned k = 0; k < n; ++k) e.put(w[i + k]);
    i += n;
    std::unique_ptr<const Gecode::Choice> ch(s->choice(e));
    if (!ch || alt >= ch->alternatives())
      throw std::runtime_error("subproblem path has a bad choice at step " + std::to_string(step + 1));
    s->commit(*ch, alt);
  }
  if (i != w.size()) throw std::runtime_error("subproblem path has trailing words");
  return s.release();
}

}  // namespace hexcp::detail
