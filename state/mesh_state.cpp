// hexcp — state: the partial-mesh state of a space.
#include "state/mesh_state.hpp"

#include <algorithm>
#include <atomic>

#include "state/front_corners.hpp"
#include "state/glue_candidates.hpp"

namespace hexcp::prop {

namespace {

std::atomic<std::uint64_t> state_copies{0}, state_bytes{0};

}  // namespace

MeshState::CopyCount MeshState::copies() {
  return {state_copies.load(std::memory_order_relaxed), state_bytes.load(std::memory_order_relaxed)};
}

MeshState::MeshState(Gecode::Home home, const Problem& pb, PartialMesh::Parts parts, bool* ok)
    : LocalObject(home) {
  SpaceArena arena(home);
  *ok = mesh_.init(arena, pb, parts);
  // From the root on, so that no path computes them from scratch (a lazy
  // first computation is repeated by every recomputation from a copy made
  // before it).
  if (*ok && parts.needs) (void)front_need(home);
}

MeshState::MeshState(Gecode::Space& home, MeshState& o) : LocalObject(home, o) {
  SpaceArena arena(home);
  mesh_.copy_from(arena, o.mesh_);
  state_copies.fetch_add(1, std::memory_order_relaxed);
  state_bytes.fetch_add(mesh_.bytes_used(), std::memory_order_relaxed);
  if (o.needed_) {
    needed_ = true;
    need_sum_ = o.need_sum_;
    need_.copy_from(arena, o.need_, 4);
  }
  if (!o.scored_) return;
  scored_ = true;
  if (mesh_.front().records() == o.mesh_.front().records()) {
    scores_.copy_from(arena, o.scores_, 6);
    return;
  }
  // The front's copy kept the open records only, in order.
  scores_.reserve(arena, mesh_.front().records() + 6);
  for (int r = 0; r < o.mesh_.front().records(); ++r)
    if (o.mesh_.front().is_open(r)) scores_.push_back(arena, o.scores_[r]);
}

Gecode::Actor* MeshState::copy(Gecode::Space& home) { return new (home) MeshState(home, *this); }

std::size_t MeshState::dispose(Gecode::Space&) { return sizeof(*this); }

bool MeshState::add_hex(Gecode::Space& home, const Hex& h) {
  SpaceArena arena(home);
  const bool kept = kept_for_ == mesh_.num_hexes() && kept_hex_ == h;
  kept_for_ = -1;
  scored_ = false;
  if (!mesh_.add_hex(arena, h, kept ? &kept_ : nullptr)) return false;
  if (needed_) {
    // Only the corners of h gained or lost open quads.
    need_.resize(arena, mesh_.labels_used());
    for (int i = 0; i < 8; ++i) {
      need_sum_ -= need_[h[i]];
      need_[h[i]] = static_cast<std::uint16_t>(corner_need(mesh_.front(), h[i]));
      need_sum_ += need_[h[i]];
    }
  }
  return true;
}

long MeshState::front_need(Gecode::Space& home) const {
  if (needed_) return need_sum_;
  SpaceArena arena(home);
  need_.resize(arena, mesh_.labels_used());
  need_sum_ = 0;
  for (int a = 0; a < mesh_.labels_used(); ++a) {
    need_[a] = static_cast<std::uint16_t>(corner_need(mesh_.front(), a));
    need_sum_ += need_[a];
  }
  needed_ = true;
  return need_sum_;
}

const GlueScore* MeshState::front_scores(Gecode::Space& home) const {
  if (scored_) return scores_.data();
  SpaceArena arena(home);
  const Front& f = mesh_.front();
  scores_.resize(arena, f.records());
  for (int r = 0; r < f.records(); ++r) scores_[r] = f.is_open(r) ? glue_score(mesh_, r) : GlueScore{};
  scored_ = true;
  return scores_.data();
}

void MeshState::keep_reduction(Gecode::Space& home, int hex, const Hex& h, const Z2Reduction& r) const {
  SpaceArena arena(home);
  kept_ = r;
  kept_rows_.resize(arena, r.rows * r.words);
  bits::copy(kept_rows_.data(), r.data, r.rows * r.words);
  kept_.data = kept_rows_.data();
  kept_for_ = hex;
  kept_hex_ = h;
}

bits::Word* MeshState::scratch(Gecode::Space& home, std::size_t words) const {
  SpaceArena arena(home);
  if (static_cast<std::size_t>(scratch_.size()) < words) scratch_.resize(arena, static_cast<int>(words));
  return scratch_.data();
}

}  // namespace hexcp::prop
