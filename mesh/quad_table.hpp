// hexcp — mesh core: the quads of a partial mesh with their orientation and
// whether they are still open (on the front), looked up by diagonal.
//
// Quad q stores its "wanted" cycle: the outward face that the hexahedron
// which will cover it must present. A boundary quad wants its own (outward)
// cycle; the face f of a committed hexahedron wants f reversed. A quad is
// open while exactly one side is filled. Quads are numbered in creation
// order: the boundary's first, then the new faces of each hexahedron. The
// memory is owned by the caller (a Gecode actor allocates it in its space):
// quads are records in one array, and every corner is threaded into a list
// per vertex, so that the quad with a given diagonal is found by walking
// the quads around one vertex.
#pragma once

#include <algorithm>
#include <cstring>

#include "mesh/types.hpp"

namespace hexcp {

class QuadTable {
 public:
  struct Record {
    int v[4];     ///< wanted cycle
    int next[4];  ///< next corner (4 * quad + index) around v[i], or -1
    int open;     ///< 1 while on the front
  };

  QuadTable() = default;
  /// Memory: `records` for `capacity` quads, `head` for n vertices.
  QuadTable(Record* records, int* head, int capacity, int n)
      : rec_(records), head_(head), cap_(capacity), n_(n) {
    std::fill(head_, head_ + n_, -1);
  }

  /// Copies the used part of `o` into fresh memory for `capacity` >=
  /// o.size() quads.
  void copy_from(const QuadTable& o, Record* records, int* head, int capacity) {
    rec_ = records;
    head_ = head;
    cap_ = capacity;
    n_ = o.n_;
    size_ = o.size_;
    open_ = o.open_;
    std::memcpy(rec_, o.rec_, sizeof(Record) * size_);
    std::memcpy(head_, o.head_, sizeof(int) * n_);
  }

  int size() const { return size_; }
  int capacity() const { return cap_; }
  int num_open() const { return open_; }
  bool is_open(int q) const { return rec_[q].open != 0; }
  const int* cycle(int q) const { return rec_[q].v; }

  /// Appends an open quad wanting `cycle`; returns its number (or -1 when
  /// the capacity is exhausted).
  int add(const Quad& cycle) {
    if (size_ == cap_) return -1;
    Record& r = rec_[size_];
    for (int i = 0; i < 4; ++i) {
      r.v[i] = cycle[i];
      r.next[i] = head_[cycle[i]];
      head_[cycle[i]] = 4 * size_ + i;
    }
    r.open = 1;
    ++open_;
    return size_++;
  }

  void close(int q) {
    if (rec_[q].open) {
      rec_[q].open = 0;
      --open_;
    }
  }

  /// The quad with diagonal (a, c), or -1. If found, *rot is the index of a
  /// in its cycle (so c is at rot + 2).
  int with_diagonal(int a, int c, int* rot = nullptr) const {
    for (int k = head_[a]; k >= 0; k = rec_[k >> 2].next[k & 3]) {
      const Record& r = rec_[k >> 2];
      if (r.v[((k & 3) + 2) & 3] == c) {
        if (rot) *rot = k & 3;
        return k >> 2;
      }
    }
    return -1;
  }

  /// Calls f(quad, index of a) for every quad around vertex a.
  template <class F>
  void for_each_around(int a, F&& f) const {
    for (int k = head_[a]; k >= 0; k = rec_[k >> 2].next[k & 3]) f(k >> 2, k & 3);
  }

 private:
  Record* rec_ = nullptr;
  int* head_ = nullptr;
  int cap_ = 0, n_ = 0, size_ = 0, open_ = 0;
};

}  // namespace hexcp
