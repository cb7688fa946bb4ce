// hexcp — shelling: finding one mesh with the table, best-first.
#include "shelling/mesh_search.hpp"

#include <algorithm>
#include <chrono>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "shelling/chords.hpp"
#include "shelling/shell_search.hpp"
#include "shelling/state.hpp"
#include "shelling/table_completion.hpp"
#include "shelling/table_format.hpp"
#include "symmetry/canonical_code.hpp"

namespace hexcp::shell {

namespace {

using Clock = std::chrono::steady_clock;

/// A region kept: reached from `parent` by flip number `flip` of
/// find_flips there.
struct Node {
  std::int32_t parent;
  std::uint16_t flip;
  std::uint16_t depth, self_crossings, quads;
};


class BestFirst {
 public:
  BestFirst(const QuadMesh& b, const MeshSearchOptions& o, const MeshCallback& cb,
            const MeshProgressCallback& pcb)
      : boundary_(b), opt_(o), on_found_(cb), on_progress_(pcb), start_(Clock::now()),
        last_progress_(start_), best_(o.max_hexes > 0 ? o.max_hexes : 0) {}

  MeshSearchStats run() {
    start(opt_.scores);
    // One queue per score; the next region comes from the queue that has
    // used the least time so far (an expansion that meets table hits costs
    // far more than one that does not), skipping regions another queue
    // expanded already. With one score, the plain best-first order.
    std::vector<double> used(queues_.size(), 0.0);
    for (;;) {
      if (later_due()) {
        stats_.restarted_after = static_cast<std::int64_t>(stats_.expanded);
        std::vector<RegionScore> all = opt_.scores;
        all.insert(all.end(), opt_.later_scores.begin(), opt_.later_scores.end());
        start(all);
        used.assign(queues_.size(), 0.0);
      }
      int turn = -1;
      for (std::size_t i = 0; i < queues_.size(); ++i) {
        Queue& q = queues_[i];
        while (!q.empty() && expanded_[q.top().second]) q.pop();
        if (!q.empty() && (turn < 0 || used[i] < used[turn])) turn = static_cast<int>(i);
      }
      if (turn < 0 || should_stop()) break;
      const std::int32_t id = queues_[turn].top().second;
      queues_[turn].pop();
      expanded_[id] = true;
      const Clock::time_point t0 = queues_.size() > 1 ? Clock::now() : Clock::time_point{};
      expand(id);
      if (queues_.size() > 1) used[turn] += std::chrono::duration<double>(Clock::now() - t0).count();
    }
    stats_.exhausted = all_empty() && !stopped_;
    stats_.time_s = seconds();
    return stats_;
  }

 private:
  const QuadMesh& boundary_;
  MeshSearchOptions opt_;
  const MeshCallback& on_found_;
  const MeshProgressCallback& on_progress_;
  Clock::time_point start_, last_progress_;
  int best_;
  bool stopped_ = false;
  MeshSearchStats stats_;
  std::vector<Node> nodes_;
  std::vector<bool> expanded_;  ///< per region kept
  using Queue = std::priority_queue<std::pair<std::uint64_t, std::int32_t>,
                                    std::vector<std::pair<std::uint64_t, std::int32_t>>, std::greater<>>;
  std::vector<RegionScore> scores_;  ///< one per queue
  std::vector<Queue> queues_;
  bool crossings_ = false;  ///< whether the scores of the queues weigh self-crossings
  std::unordered_map<std::uint64_t, std::uint16_t> seen_;  ///< region -> fewest flips it was met at
  sym::Canonizer canonizer_;
  std::vector<std::uint8_t> code_;
  std::vector<int> canon_, path_;
  std::vector<Flip> flips_;

  /// Whether a mesh through this region can have fewer hexahedra than the
  /// best: each hexahedron still to come (a flip, a stored one, or one of a
  /// buffer layer) takes at most 4 quads off the region net, the last one
  /// 6, so a region of q quads needs at least ceil((q - 2) / 4) more; a
  /// buffered completion after more flips needs more (docs/shelling.md).
  bool can_improve(const Node& n) const {
    const int still = std::max(1, (n.quads - 2 + 3) / 4);
    return best_ <= 0 || n.depth + still < best_;
  }

  /// The priority of a region under score w: smaller first; fewer flips
  /// among equals.
  static std::uint64_t score(const Node& n, const RegionScore& w) {
    const std::uint64_t s = static_cast<std::uint64_t>(w.self_crossings) * n.self_crossings +
                            static_cast<std::uint64_t>(w.quads) * n.quads +
                            static_cast<std::uint64_t>(w.flips) * n.depth;
    return s << 16 | n.depth;
  }

  /// Whether to start again with the later scores now: not done yet, no
  /// mesh found, enough regions expanded.
  bool later_due() const {
    return !opt_.later_scores.empty() && stats_.restarted_after < 0 && stats_.found.empty() &&
           stats_.expanded >= opt_.later_after;
  }
  /// A search from the boundary with these scores, one queue each (the
  /// regions kept before are forgotten).
  void start(const std::vector<RegionScore>& scores) {
    scores_ = scores;
    crossings_ = weighs_self_crossings(scores);
    queues_.assign(scores_.size(), Queue());
    nodes_.clear();
    expanded_.clear();
    seen_.clear();
    ShellState root(boundary_.quads(), boundary_.num_vertices(), capacity(), false);
    root.add_context(opt_.context);
    keep(root, -1, 0);
  }

  bool all_empty() const {
    return std::all_of(queues_.begin(), queues_.end(), [](const Queue& q) { return q.empty(); });
  }

  int capacity() const {
    const int table = opt_.table ? 4 * opt_.table->levels() : 0;
    return boundary_.num_vertices() + 4 * opt_.max_flips + table + 8;
  }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  bool should_stop() {
    if (stopped_) return true;
    if (opt_.interrupt && opt_.interrupt->load()) stats_.interrupted = stopped_ = true;
    const double t = seconds();
    if (opt_.time_limit_s > 0 && t >= opt_.time_limit_s) stopped_ = true;
    if (opt_.give_up_s > 0 && stats_.found.empty() && t >= opt_.give_up_s) stopped_ = true;
    if (on_progress_ && opt_.progress_every_s > 0 &&
        std::chrono::duration<double>(Clock::now() - last_progress_).count() >= opt_.progress_every_s) {
      last_progress_ = Clock::now();
      const Node& n = nodes_[queues_[0].empty() ? 0 : queues_[0].top().second];
      const int crossings = crossings_ ? n.self_crossings : -1;
      on_progress_({stats_.expanded, stats_.nodes, stats_.hits, crossings, n.quads, n.depth, best_ > 0 ? best_ : -1, t});
    }
    return stopped_;
  }

  void found(std::vector<Hex> hexes, int num_vertices, int buffer, int table) {
    const int n = static_cast<int>(hexes.size());
    if (best_ > 0 && n >= best_) return;
    best_ = n;
    MeshFound m{std::move(hexes), num_vertices, n - buffer - table, buffer, table, seconds()};
    if (on_found_) on_found_(m);
    stats_.found.push_back(std::move(m));
    if (opt_.time_limit_s <= 0) stopped_ = true;  // the first is enough
  }

  /// False if the region was met before; else looks it up in the table
  /// (and finishes the mesh with it if it is there).
  bool seen_or_finish(ShellState& state) {
    const sym::QuadGraph& g = state.graph();
    code_.resize(sym::Canonizer::code_size(g.num_quads()));
    canonizer_.canonical(g, code_.data(), &canon_);
    const auto depth = static_cast<std::uint16_t>(state.depth());
    const auto [at, fresh] = seen_.try_emplace(table::code_hash(code_.data(), g.num_quads()), depth);
    if (!fresh) {
      ++stats_.repeats;
      if (at->second <= depth) return false;
      at->second = depth;  // met again by fewer flips: kept again
    }
    if (opt_.table && g.num_quads() <= opt_.table->max_quads()) {
      ++stats_.lookups;
      const std::int64_t e = opt_.table->find_code(g.num_quads(), code_.data());
      if (e >= 0) {
        ++stats_.hits;
        Completion c = complete_from_table(state, *opt_.table, e, canon_, best_, opt_.completion);
        if (!c.hexes.empty()) {
          ++(c.buffer_hexes ? stats_.buffered : stats_.direct);
          found(std::move(c.hexes), c.num_vertices, c.buffer_hexes, c.table_hexes);
        }
      }
    }
    return true;
  }

  /// The region of `state` (reached from parent by flip): closed, looked
  /// up and kept if new.
  void keep(ShellState& state, std::int32_t parent, int flip) {
    const sym::QuadGraph& g = state.graph();
    Flip close;
    if (find_closing(g, &close) && compatible(close, state.relations())) {
      std::vector<Hex> m = state.hexes();
      m.push_back(close.hex);
      found(std::move(m), state.next_label(), 0, 0);
    }
    // Beyond 255 vertices there is no canonical code: no lookup, no
    // check for repeats.
    if (g.num_vertices() <= sym::Canonizer::max_vertices && !seen_or_finish(state)) return;
    if (nodes_.size() >= opt_.max_nodes) return;
    const Node n{parent, static_cast<std::uint16_t>(flip), static_cast<std::uint16_t>(state.depth()),
                 static_cast<std::uint16_t>(crossings_ ? count_chords(g).self_crossings : 0),
                 static_cast<std::uint16_t>(g.num_quads())};
    if (!can_improve(n)) return;
    nodes_.push_back(n);
    expanded_.push_back(false);
    ++stats_.nodes;
    for (std::size_t i = 0; i < queues_.size(); ++i)
      queues_[i].push({score(n, scores_[i]), static_cast<std::int32_t>(nodes_.size() - 1)});
  }

  /// Replays the flips from the boundary to region id, then keeps each
  /// region one more compatible flip reaches.
  void expand(std::int32_t id) {
    const Node node = nodes_[id];
    if (node.depth >= opt_.max_flips || !can_improve(node)) return;
    ++stats_.expanded;
    path_.clear();
    for (std::int32_t x = id; nodes_[x].parent >= 0; x = nodes_[x].parent) path_.push_back(nodes_[x].flip);
    ShellState state(boundary_.quads(), boundary_.num_vertices(), capacity(), false);
    state.add_context(opt_.context);
    for (auto it = path_.rbegin(); it != path_.rend(); ++it) {
      find_flips(state.graph(), state.next_label(), flips_);
      state.push(flips_[*it]);
    }
    find_flips(state.graph(), state.next_label(), flips_);
    const std::vector<Flip> flips = flips_;
    for (std::size_t i = 0; i < flips.size() && !stopped_; ++i) {
      const Flip& f = flips[i];
      if (f.pattern == Pattern::Close || !state.room_for(f) || !compatible(f, state.relations()))
        continue;
      state.push(f);
      keep(state, id, static_cast<int>(i));
      state.pop();
    }
  }
};

}  // namespace

MeshSearchStats find_mesh(const QuadMesh& boundary, const MeshSearchOptions& opt,
                          const MeshCallback& on_found, const MeshProgressCallback& on_progress) {
  require_even_sphere(boundary);
  if (opt.scores.empty()) throw std::invalid_argument("find_mesh: no region score");
  BestFirst s(boundary, opt, on_found, on_progress);
  return s.run();
}

}  // namespace hexcp::shell
