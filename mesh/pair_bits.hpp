// hexcp — mesh core: rows of bits over vertex labels.
//
// A relation over n vertex labels is stored as n rows of W = ceil(n/64)
// words; row a holds the labels b with (a, b) in the relation. While
// n <= 64 a row is one machine word. The functions work on memory owned by
// the caller (a Gecode actor allocates it in its space, so that copying a
// space copies the rows with one memcpy).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace hexcp::bits {

using Word = std::uint64_t;

constexpr int words_for(int n) { return (n + 63) / 64; }

inline bool test(const Word* row, int b) { return (row[b >> 6] >> (b & 63)) & 1u; }
inline void set(Word* row, int b) { row[b >> 6] |= Word(1) << (b & 63); }
inline void reset(Word* row, int b) { row[b >> 6] &= ~(Word(1) << (b & 63)); }
// memset/memcpy with a null pointer is undefined even for 0 words (an empty row may be null).
inline void clear(Word* row, int w) {
  if (w > 0) std::memset(row, 0, sizeof(Word) * w);
}
inline void copy(Word* dst, const Word* src, int w) {
  if (w > 0) std::memcpy(dst, src, sizeof(Word) * w);
}
inline void or_into(Word* dst, const Word* src, int w) {
  for (int i = 0; i < w; ++i) dst[i] |= src[i];
}
inline void and_not_into(Word* dst, const Word* src, int w) {
  for (int i = 0; i < w; ++i) dst[i] &= ~src[i];
}
inline int count(const Word* row, int w) {
  int c = 0;
  for (int i = 0; i < w; ++i) c += std::popcount(row[i]);
  return c;
}
inline bool any(const Word* row, int w) {
  for (int i = 0; i < w; ++i)
    if (row[i]) return true;
  return false;
}

/// A symmetric relation: sets (a, b) and (b, a).
inline void set_pair(Word* rows, int w, int a, int b) {
  set(rows + a * w, b);
  set(rows + b * w, a);
}

}  // namespace hexcp::bits
