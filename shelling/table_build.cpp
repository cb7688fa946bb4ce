// hexcp — shelling: building the table (Algorithm 8).
#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <unordered_map>

#include "mesh/hex_pattern.hpp"
#include "shelling/cube_tables.hpp"
#include "shelling/flips.hpp"
#include "shelling/table_data.hpp"
#include "shelling/table_format.hpp"
#include "shelling/table_store.hpp"
#include "symmetry/canonical_code.hpp"

namespace hexcp::shell {

using namespace table;

namespace {

using Word = bits::Word;

/// The pairs between the vertices of a boundary that its quads do not
/// imply (interior edges and quads, interior diagonals of the mesh), each
/// (a << 8 | b << 2 | relation) over canonical labels a < b < 64.
using Extras = std::vector<std::uint16_t>;

/// A boundary of the level being expanded.
struct FrontierEntry {
  std::uint32_t ref;
  std::uint64_t extras_begin, extras_end;
};

/// The relations of a boundary of nv vertices (canonical labels) with room
/// for the 4 new vertices of a flip: one word per row.
struct SmallRelations {
  Word mem[2 * 64];
  PairRelations rel{mem, 64, 1};
  void set(const std::vector<Quad>& surface, const std::uint16_t* x, const std::uint16_t* end) {
    rel.init(surface);
    for (; x != end; ++x)
      rel.add_pair(static_cast<PairRelations::Rel>(*x & 3), *x >> 8, (*x >> 2) & 63);
  }
};

/// Relation r's row of label a, in relations of one word a row: E = B - A,
/// D_Q = A - B, D_H = A & B (mesh/pair_relations.hpp).
Word relation_row(const PairRelations& rel, int r, int a) {
  const Word x = *rel.not_edge(a), y = *rel.not_face_diagonal(a);
  return r == PairRelations::E ? y & ~x : r == PairRelations::DQ ? x & ~y : x & y;
}

/// Bit rows over labels < 64 of the edges and diagonals of some quads.
void surface_rows(const std::vector<Quad>& quads, Word* edges, Word* diagonals) {
  std::fill(edges, edges + 64, 0);
  std::fill(diagonals, diagonals + 64, 0);
  for (const Quad& q : quads)
    for (int i = 0; i < 4; ++i) {
      bits::set_pair(edges, 1, q[i], q[(i + 1) & 3]);
      if (i < 2) bits::set_pair(diagonals, 1, q[i], q[i + 2]);
    }
}

}  // namespace

/// States seen: 128-bit hashes of (code, sorted extras) in an open-
/// addressing table (16 bytes a slot, at most half full). A collision of
/// both halves (about 2^-100 per pair) could only drop a state.
class StateSet {
 public:
  bool insert(std::uint64_t a, std::uint64_t b) {
    a |= 1;  // 0 marks an empty slot
    if (2 * (count_ + 1) > slots_.size()) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = b & mask;; i = (i + 1) & mask) {
      if (slots_[i].first == 0) {
        slots_[i] = {a, b};
        ++count_;
        return true;
      }
      if (slots_[i].first == a && slots_[i].second == b) return false;
    }
  }
  void clear() { slots_.clear(), count_ = 0; }

 private:
  std::vector<std::pair<std::uint64_t, std::uint64_t>> slots_;
  std::size_t count_ = 0;
  void grow() {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> old(std::max<std::size_t>(1024, 2 * slots_.size()));
    old.swap(slots_);
    count_ = 0;
    for (const auto& [a, b] : old)
      if (a) insert(a, b);
  }
};

struct TableBuilder::Impl {
  bool allow_pinches = false;
  bool greedy = false;
  StateSet states;
  /// Whether the state (boundary, extras) is new.
  bool new_state(int nq, const std::uint8_t* code, const std::uint16_t* x, std::size_t n) {
    sorted_extras.assign(x, x + n);
    std::sort(sorted_extras.begin(), sorted_extras.end());
    const std::uint64_t a = code_hash(code, nq);
    const std::uint64_t b = code_hash(reinterpret_cast<const std::uint8_t*>(sorted_extras.data()),
                                      static_cast<int>(sorted_extras.size()) + 1);
    return states.insert(a ^ (b * 0x9e3779b97f4a7c15ull), b ^ (a * 0xc2b2ae3d27d4eb4full));
  }
  std::vector<std::uint16_t> sorted_extras;
  Store store;
  std::vector<TableLevelStats> stats;
  std::vector<FrontierEntry> frontier;
  Extras extras;
  // Scratch.
  sym::QuadGraph parent_graph, child_graph;
  sym::Canonizer canonizer;
  std::vector<Flip> flips;
  std::vector<Quad> surface, child;
  std::vector<int> canon;
  std::vector<std::uint8_t> code;

  void add_root();
  /// Build: record children and keep their new states; Last: the last
  /// level, record children only; Redo: the children are all recorded
  /// already (a table read back), find their states again.
  enum class Mode { Build, Last, Redo };
  void expand(const FrontierEntry& e, int level, Mode mode, std::vector<FrontierEntry>& next,
              Extras& next_extras, std::uint64_t& candidates);
  void add_child(const SmallRelations& r, const Flip& f, const FrontierEntry& e, int flip, int level,
                 Mode mode, std::vector<FrontierEntry>& next, Extras& next_extras);
  void child_extras(const SmallRelations& r, const Flip& f, Extras& out);
  void rebuild_frontier();
  bool frontier_ready = true;
};

/// The extras of a replayed mesh: the pairs of its hexahedra between
/// surface vertices that the surface's quads do not imply.
void replayed_extras(const Replayed& m, Extras& out) {
  int nv = 0;
  for (const Quad& q : m.surface)
    for (int v : q) nv = std::max(nv, v + 1);
  SmallRelations r;
  r.rel.init(m.surface);
  Word edges[64], diagonals[64];
  surface_rows(m.surface, edges, diagonals);
  for (const Hex& h : m.hexes)
    for (int i = 0; i < 8; ++i)
      for (int j = i + 1; j < 8; ++j)
        if (h[i] < nv && h[j] < nv)
          r.rel.add_pair(relation_of(cube::kind[i][j]), h[i], h[j]);
  for (int a = 0; a < nv; ++a) {
    const Word implied[3] = {edges[a], diagonals[a], 0};
    for (int rel = 0; rel < 3; ++rel)
      for (Word row = relation_row(r.rel, rel, a) & ~implied[rel]; row;
           row &= row - 1) {
        const int b = std::countr_zero(row);
        if (a < b) out.push_back(static_cast<std::uint16_t>(a << 8 | b << 2 | rel));
      }
  }
}

void TableBuilder::Impl::rebuild_frontier() {
  // The states up to the level before the last, by replaying the records'
  // shellings; that level's states are expanded again to find the last
  // level's (the last level of a table keeps no states of its own).
  const int last = static_cast<int>(stats.size());
  frontier.clear();
  extras.clear();
  states.clear();
  auto record_of = [this](std::uint32_t ref) { return store.record(ref); };
  Extras x;
  for (std::uint32_t ref : store.order()) {
    const Record rec = store.record(ref);
    if (rec.level() >= last && last > 1) continue;
    Replayed m;
    if (!replay(ref, record_of, &m)) throw std::logic_error("table: a shelling does not replay");
    x.clear();
    replayed_extras(m, x);
    new_state(rec.nq, rec.code(), x.data(), x.size());
    if (rec.level() != std::max(1, last - 1)) continue;
    frontier.push_back({ref, extras.size(), extras.size() + x.size()});
    extras.insert(extras.end(), x.begin(), x.end());
  }
  if (last > 1) {
    std::vector<FrontierEntry> next;
    Extras next_extras;
    std::uint64_t candidates = 0;
    for (const FrontierEntry& e : frontier) expand(e, last - 1, Mode::Redo, next, next_extras, candidates);
    frontier = std::move(next);
    extras = std::move(next_extras);
  }
  frontier_ready = true;
}

void TableBuilder::Impl::add_root() {
  std::vector<Quad> into;
  for (const auto& f : cube::faces) into.push_back({f[3], f[2], f[1], f[0]});
  child_graph.build(into);
  code.resize(code_bytes(6));
  canonizer.canonical(child_graph, code.data(), &canon);
  const std::uint32_t ref = store.insert(6, code.data(), no_parent, 0, 1).first;
  // The cube's interior diagonals, in canonical labels.
  frontier.assign(1, {ref, 0, 0});
  extras.clear();
  for (auto [a, b] : cube::hex_diagonals) {
    const int ca = canon[child_graph.local(a)], cb = canon[child_graph.local(b)];
    extras.push_back(static_cast<std::uint16_t>(std::min(ca, cb) << 8 | std::max(ca, cb) << 2 |
                                                PairRelations::DH));
  }
  frontier[0].extras_end = extras.size();
  stats.assign(1, {1, 1, 0, 0});
}

void TableBuilder::Impl::child_extras(const SmallRelations& r, const Flip& f, Extras& out) {
  SmallRelations after = r;
  after.rel = PairRelations(after.mem, 64, 1);
  after.rel.add_hex(f.hex);
  Word edges[64], diagonals[64], mask = 0;
  surface_rows(child, edges, diagonals);
  int to[64];
  for (int v = 0; v < child_graph.num_vertices(); ++v) {
    to[child_graph.label(v)] = canon[v];
    mask |= Word(1) << child_graph.label(v);
  }
  for (int v = 0; v < child_graph.num_vertices(); ++v) {
    const int a = child_graph.label(v);
    const Word implied[3] = {edges[a], diagonals[a], 0};
    for (int rel = 0; rel < 3; ++rel) {
      Word row = relation_row(after.rel, rel, a) & mask & ~implied[rel];
      for (; row; row &= row - 1) {
        const int b = std::countr_zero(row);
        const int ca = to[a], cb = to[b];
        if (ca < cb) out.push_back(static_cast<std::uint16_t>(ca << 8 | cb << 2 | rel));
      }
    }
  }
}

void TableBuilder::Impl::expand(const FrontierEntry& e, int level, Mode mode,
                                std::vector<FrontierEntry>& next, Extras& next_extras,
                                std::uint64_t& candidates) {
  const Record rec = store.record(e.ref);
  int nv = 0;
  if (!sym::decode_code(rec.code(), rec.nq, surface, &nv) || !parent_graph.build(surface))
    throw std::logic_error("table build: a stored code does not decode");
  SmallRelations r;
  r.set(surface, extras.data() + e.extras_begin, extras.data() + e.extras_end);
  find_flips(parent_graph, nv, flips);
  for (std::size_t i = 0; i < flips.size(); ++i) {
    const Flip& f = flips[i];
    if (f.pattern == Pattern::Close) continue;
    if (allow_pinches ? !compatible_allowing_pinches(f, r.rel, parent_graph) : !compatible(f, r.rel))
      continue;
    ++candidates;
    add_child(r, f, e, static_cast<int>(i), level, mode, next, next_extras);
  }
}

/// The boundary after flip f from state e: recorded if new; its state
/// (with the relations between its vertices) kept for the next level if
/// new (and, unless greedy, recorded as a shadow when the boundary was
/// already there, so that its descendants' shellings replay).
void TableBuilder::Impl::add_child(const SmallRelations& r, const Flip& f, const FrontierEntry& e,
                                   int flip, int level, Mode mode, std::vector<FrontierEntry>& next,
                                   Extras& next_extras) {
  apply_flip(parent_graph, f, child);
  const int nq = static_cast<int>(child.size());
  child_graph.build(child);
  code.resize(code_bytes(nq));
  canonizer.canonical(child_graph, code.data(), &canon);
  const auto [ref, fresh] = store.insert(nq, code.data(), e.ref, flip, level + 1);
  if (mode == Mode::Last || (!fresh && greedy)) return;
  if (fresh && mode == Mode::Redo) throw std::logic_error("table: a boundary missing from the table read");
  const Record rec = store.record(ref);
  const bool first = fresh || (rec.parent() == e.ref && rec.flip() == flip && rec.level() == level + 1);
  if (mode == Mode::Redo && greedy && !first) return;
  const std::uint64_t begin = next_extras.size();
  child_extras(r, f, next_extras);
  if (!new_state(nq, code.data(), next_extras.data() + begin, next_extras.size() - begin)) {
    next_extras.resize(begin);
    return;
  }
  const std::uint32_t state = first ? ref : store.insert_shadow(nq, code.data(), e.ref, flip, level + 1);
  next.push_back({state, begin, next_extras.size()});
}

TableBuilder::TableBuilder(bool allow_pinches, bool greedy) : impl_(std::make_unique<Impl>()) {
  impl_->allow_pinches = allow_pinches;
  impl_->greedy = greedy;
  impl_->add_root();
}
TableBuilder::~TableBuilder() = default;
TableBuilder::TableBuilder(TableBuilder&&) noexcept = default;

int TableBuilder::levels_done() const { return static_cast<int>(impl_->stats.size()); }
const std::vector<TableLevelStats>& TableBuilder::level_stats() const { return impl_->stats; }
std::uint64_t TableBuilder::size() const { return impl_->store.size(); }
std::uint64_t TableBuilder::shadows() const { return impl_->store.shadows(); }

bool TableBuilder::run(int max_levels, const std::atomic<bool>* interrupt,
                       const TableProgress& progress) {
  if (max_levels > max_table_levels)
    throw std::invalid_argument("at most " + std::to_string(max_table_levels) + " levels");
  Impl& m = *impl_;
  if (levels_done() < max_levels && !m.frontier_ready) m.rebuild_frontier();
  while (levels_done() < max_levels) {
    const auto start = std::chrono::steady_clock::now();
    const int level = levels_done();
    const Impl::Mode mode = level + 1 < max_levels ? Impl::Mode::Build : Impl::Mode::Last;
    std::vector<FrontierEntry> next;
    Extras next_extras;
    TableLevelStats st{level + 1, 0, 0, 0};
    const std::uint64_t before = m.store.size(), records = m.store.order().size();
    for (std::size_t i = 0; i < m.frontier.size(); ++i) {
      if (interrupt && interrupt->load()) {
        m.store.truncate(records);  // the level's states are forgotten: rebuilt if run again
        m.frontier_ready = false;
        return false;
      }
      m.expand(m.frontier[i], level, mode, next, next_extras, st.candidates);
      if (progress && (i & 0xffff) == 0xffff) {
        st.boundaries = m.store.size() - before;
        progress(st, i + 1, m.frontier.size());
      }
    }
    st.boundaries = m.store.size() - before;
    st.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m.stats.push_back(st);
    const std::uint64_t expanded = m.frontier.size();
    m.frontier = std::move(next);
    m.extras = std::move(next_extras);
    m.frontier_ready = mode == Impl::Mode::Build;
    if (progress) progress(st, expanded, expanded);
  }
  return true;
}

void TableBuilder::write(const std::string& path) const { impl_->store.write(path, impl_->stats); }

void TableBuilder::resume_from(const ShellTable& t) {
  // The original order of discovery: level by level, by the parent
  // state's position at its level, then by flip. Inserting in that order
  // gives every record the reference it had when the table was built.
  const ShellTable::Data& d = *t.d_;
  std::vector<std::vector<std::uint32_t>> at(t.levels() + 1);
  std::unordered_map<std::uint32_t, std::uint32_t> position, new_ref;
  for (bool shadow : {false, true}) {
    const auto& family = shadow ? d.shadows : d.groups;
    for (int q = 6; q < static_cast<int>(family.size()); ++q)
      for (std::uint64_t i = 0; i < family[q].count; ++i) {
        const std::uint32_t ref = make_ref(q, i, shadow);
        const int l = d.record(ref).level();
        if (l < 1 || l > t.levels()) d.fail("damaged: a record of level " + std::to_string(l));
        at[l].push_back(ref);
      }
  }
  Store fresh;
  for (int l = 1; l <= t.levels(); ++l) {
    std::sort(at[l].begin(), at[l].end(), [&](std::uint32_t a, std::uint32_t b) {
      const Record ra = d.record(a), rc = d.record(b);
      if (l == 1) return a < b;
      return std::pair(position.at(ra.parent()), ra.flip()) < std::pair(position.at(rc.parent()), rc.flip());
    });
    for (std::size_t k = 0; k < at[l].size(); ++k) {
      const std::uint32_t r = at[l][k];
      const Record rec = d.record(r);
      position[r] = static_cast<std::uint32_t>(k);
      const std::uint32_t parent = rec.parent() == no_parent ? no_parent : new_ref.at(rec.parent());
      new_ref[r] = ref_is_shadow(r) ? fresh.insert_shadow(rec.nq, rec.code(), parent, rec.flip(), l)
                                    : fresh.insert(rec.nq, rec.code(), parent, rec.flip(), l).first;
    }
  }
  if (fresh.size() == 0 || std::memcmp(fresh.record(fresh.order()[0]).code(),
                                       impl_->store.record(impl_->store.order()[0]).code(), code_bytes(6)) != 0)
    d.fail("not built from the cube this hexcp starts from");
  impl_->store = std::move(fresh);
  impl_->stats.clear();
  for (int l = 1; l <= t.levels(); ++l) impl_->stats.push_back({l, t.at_level(l), 0, 0});
  impl_->frontier_ready = false;
}

}  // namespace hexcp::shell
