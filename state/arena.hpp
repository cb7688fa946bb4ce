// hexcp — mesh core: where the arrays of a search state live.
//
// The state of a partial mesh (state/partial_mesh.hpp) is copied with every
// Gecode space, so its arrays are allocated in the space's own memory (a
// bump allocator, freed with the space); the mesh core itself knows nothing
// of Gecode and asks an Arena for memory. HeapArena is the plain-C++ one
// (tests, tools), which frees what is left when it goes.
//
// Store<T> is a growable array of trivially copyable T in an arena: its
// copy takes only the used part plus the room asked for, so the cost of
// copying a state follows what the partial mesh uses, not its limits.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <unordered_set>

namespace hexcp {

class Arena {
 public:
  virtual ~Arena() = default;
  virtual void* allocate(std::size_t bytes) = 0;
  virtual void release(void* p, std::size_t bytes) = 0;
};

/// malloc and free; what is still allocated when the arena goes (a state's
/// arrays: the mesh core has no destructors) is freed with it.
class HeapArena : public Arena {
 public:
  HeapArena() = default;
  HeapArena(const HeapArena&) = delete;
  HeapArena& operator=(const HeapArena&) = delete;
  ~HeapArena() override {
    for (void* p : live_) std::free(p);
  }
  void* allocate(std::size_t bytes) override {
    void* p = std::malloc(bytes ? bytes : 1);
    if (!p) throw std::bad_alloc();
    live_.insert(p);
    return p;
  }
  void release(void* p, std::size_t) override {
    live_.erase(p);
    std::free(p);
  }

 private:
  std::unordered_set<void*> live_;
};

template <class T>
class Store {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  T* data() { return p_; }
  const T* data() const { return p_; }
  T& operator[](std::size_t i) { return p_[i]; }
  const T& operator[](std::size_t i) const { return p_[i]; }
  int size() const { return size_; }
  int capacity() const { return cap_; }

  /// Room for at least `n` elements (the used part kept).
  void reserve(Arena& a, int n) {
    if (n <= cap_) return;
    const int cap = std::max(n, cap_ + cap_ / 2 + 4);
    T* p = static_cast<T*>(a.allocate(sizeof(T) * static_cast<std::size_t>(cap)));
    if (size_) std::memcpy(p, p_, sizeof(T) * static_cast<std::size_t>(size_));
    if (p_) a.release(p_, sizeof(T) * static_cast<std::size_t>(cap_));
    p_ = p;
    cap_ = cap;
  }
  /// Sets the size (growing: the new elements are zero).
  void resize(Arena& a, int n) {
    reserve(a, n);
    if (n > size_) std::memset(static_cast<void*>(p_ + size_), 0, sizeof(T) * static_cast<std::size_t>(n - size_));
    size_ = n;
  }
  void push_back(Arena& a, const T& v) {
    reserve(a, size_ + 1);
    p_[size_++] = v;
  }
  /// Removes element i, keeping the order of the others.
  void erase(int i) {
    std::memmove(static_cast<void*>(p_ + i), p_ + i + 1, sizeof(T) * static_cast<std::size_t>(size_ - i - 1));
    --size_;
  }
  /// This becomes a copy of the used part of `o`, with room for `room` more.
  void copy_from(Arena& a, const Store& o, int room) {
    p_ = nullptr;
    cap_ = 0;
    size_ = 0;
    reserve(a, o.size_ + std::max(room, 0));
    if (o.size_) std::memcpy(static_cast<void*>(p_), o.p_, sizeof(T) * static_cast<std::size_t>(o.size_));
    size_ = o.size_;
  }
  /// Gives the memory back (the store is empty afterwards).
  void release(Arena& a) {
    if (p_) a.release(p_, sizeof(T) * static_cast<std::size_t>(cap_));
    p_ = nullptr;
    size_ = cap_ = 0;
  }
  std::size_t bytes_used() const { return sizeof(T) * static_cast<std::size_t>(size_); }

 private:
  T* p_ = nullptr;
  int size_ = 0, cap_ = 0;
};

}  // namespace hexcp
