// hexcp — mesh core: the front of a partial mesh.
#include "state/front.hpp"

namespace hexcp {

void Front::init(Arena& a, const std::vector<Quad>& boundary_quads, int labels, int w) {
  w_ = w;
  open_.resize(a, labels * w);
  head_.resize(a, labels);
  for (int v = 0; v < labels; ++v) head_[v] = -1;
  quads_.reserve(a, static_cast<int>(boundary_quads.size()) + 6);
  for (const Quad& q : boundary_quads) open(a, q);
}

void Front::copy_from(Arena& a, const Front& o, int room_quads) {
  w_ = o.w_;
  next_id_ = o.next_id_;
  open_.copy_from(a, o.open_, 4 * o.w_);
  head_.copy_from(a, o.head_, 4);
  // Mostly open records: copied as they are (the lists stay valid);
  // otherwise only the open ones, threaded again.
  if (o.quads_.size() <= 2 * o.open_count_ + 8) {
    quads_.copy_from(a, o.quads_, room_quads);
    open_count_ = o.open_count_;
    return;
  }
  open_count_ = 0;
  for (int v = 0; v < head_.size(); ++v) head_[v] = -1;
  quads_.reserve(a, o.open_count_ + room_quads);
  for (int r = 0; r < o.quads_.size(); ++r) {
    if (!o.quads_[r].open) continue;
    quads_.push_back(a, o.quads_[r]);
    thread(quads_.size() - 1);
    ++open_count_;
  }
}

void Front::thread(int r) {
  FrontQuad& q = quads_[r];
  for (int i = 0; i < 4; ++i) {
    q.next[i] = head_[q.v[i]];
    head_[q.v[i]] = 4 * r + i;
  }
}

int Front::find(int a, int c, int* rot) const {
  for (int k = head_[a]; k >= 0; k = quads_[k >> 2].next[k & 3]) {
    const FrontQuad& q = quads_[k >> 2];
    if (q.v[((k & 3) + 2) & 3] == c) {
      if (rot) *rot = k & 3;
      return k >> 2;
    }
  }
  return -1;
}

void Front::grow_labels(Arena& a, int labels) {
  if (labels * w_ > open_.size()) open_.resize(a, labels * w_);
  const int old = head_.size();
  if (labels > old) {
    head_.resize(a, labels);
    for (int v = old; v < labels; ++v) head_[v] = -1;
  }
}

void Front::mark(const FrontQuad& q, bool on) {
  for (int r = 0; r < 4; ++r) {
    bits::Word* row = open_.data() + static_cast<std::size_t>(q.v[r]) * w_;
    if (on)
      bits::set(row, q.v[(r + 2) & 3]);
    else
      bits::reset(row, q.v[(r + 2) & 3]);
  }
}

void Front::close(int r) {
  FrontQuad& q = quads_[r];
  mark(q, false);
  // Unlink its corners, so that the lists hold open quads only.
  for (int i = 0; i < 4; ++i) {
    std::int32_t* link = &head_[q.v[i]];
    while (*link != 4 * r + i) link = &quads_[*link >> 2].next[*link & 3];
    *link = q.next[i];
  }
  q.open = 0;
  --open_count_;
}

void Front::open(Arena& a, const Quad& cycle) {
  FrontQuad q;
  for (int i = 0; i < 4; ++i) q.v[i] = static_cast<std::int16_t>(cycle[i]);
  q.id = next_id_++;
  q.open = 1;
  quads_.push_back(a, q);
  thread(quads_.size() - 1);
  mark(q, true);
  ++open_count_;
}

}  // namespace hexcp
