// hexcp — shelling: the table's records while it is built, and the file writer.
#include "shelling/table_store.hpp"

#include <algorithm>
#include <numeric>
#include <ostream>
#include <stdexcept>

#include "mesh/io.hpp"

namespace hexcp::shell::table {

std::uint64_t Store::hash(const std::uint8_t* code, int nq) { return code_hash(code, nq); }

std::uint64_t code_hash(const std::uint8_t* code, int nq) {
  // 8 bytes at a time, multiply and rotate (the tail zero-padded).
  std::uint64_t h = 0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(nq + 1);
  const int n = code_bytes(nq);
  for (int i = 0; i < n; i += 8) {
    std::uint64_t w = 0;
    std::memcpy(&w, code + i, std::min(8, n - i));
    h = (h ^ w) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  return h * 0xc4ceb9fe1a85ec53ull;
}

std::uint8_t* Store::slot_record(bool shadow, int nq, std::uint64_t index) {
  Group& g = groups_[shadow][nq];
  const std::size_t chunk = index >> chunk_bits;
  if (chunk == g.chunks.size())
    g.chunks.emplace_back(new std::uint8_t[static_cast<std::size_t>(record_bytes(nq)) << chunk_bits]);
  return g.chunks[chunk].get() + (index & ((1u << chunk_bits) - 1)) * record_bytes(nq);
}

const std::uint8_t* Store::record_bytes_at(bool shadow, int nq, std::uint64_t index) const {
  const Group& g = groups_[shadow][nq];
  return g.chunks[index >> chunk_bits].get() +
         (index & ((1u << chunk_bits) - 1)) * record_bytes(nq);
}

Record Store::record(std::uint32_t ref) const {
  return {record_bytes_at(ref_is_shadow(ref), ref_quads(ref), ref_index(ref)), ref_quads(ref)};
}

void Store::index(std::uint32_t ref, std::uint64_t h) {
  const std::uint64_t mask = slots_.size() - 1;
  std::uint64_t i = h & mask;
  while (slots_[i]) i = (i + 1) & mask;
  slots_[i] = (h >> 32) << 32 | (static_cast<std::uint64_t>(ref) + 1);
}

void Store::grow() {
  slots_.assign(std::max<std::size_t>(1024, slots_.size() * 2), 0);
  for (std::uint32_t ref : order_) {
    if (ref_is_shadow(ref)) continue;
    const Record r = record(ref);
    index(ref, hash(r.code(), r.nq));
  }
}

std::uint32_t Store::append(bool shadow, int nq, const std::uint8_t* code, std::uint32_t parent,
                            int flip, int level) {
  if (nq >= 64) throw std::length_error("table: a boundary with more than 63 quads");
  for (auto& family : groups_)
    if (static_cast<int>(family.size()) <= nq) family.resize(nq + 1);
  Group& g = groups_[shadow][nq];
  if (g.count >> index_bits) throw std::length_error("table: more than 2^25 boundaries of one size");
  const std::uint32_t ref = make_ref(nq, g.count, shadow);
  write_record(slot_record(shadow, nq, g.count), nq, code, parent, flip, level);
  ++g.count;
  order_.push_back(ref);
  shadows_ += shadow;
  return ref;
}

std::uint32_t Store::insert_shadow(int nq, const std::uint8_t* code, std::uint32_t parent,
                                   int flip, int level) {
  return append(true, nq, code, parent, flip, level);
}

std::pair<std::uint32_t, bool> Store::insert(int nq, const std::uint8_t* code,
                                             std::uint32_t parent, int flip, int level) {
  if (nq >= 64) throw std::length_error("table: a boundary with more than 63 quads");
  if (2 * (size() + 1) > slots_.size()) grow();
  const std::uint64_t h = hash(code, nq), mask = slots_.size() - 1;
  for (std::uint64_t i = h & mask; slots_[i]; i = (i + 1) & mask) {
    if ((slots_[i] >> 32) != (h >> 32)) continue;
    const auto ref = static_cast<std::uint32_t>((slots_[i] & 0xffffffffu) - 1);
    if (ref_quads(ref) == nq && std::memcmp(record(ref).code(), code, code_bytes(nq)) == 0)
      return {ref, false};
  }
  const std::uint32_t ref = append(false, nq, code, parent, flip, level);
  index(ref, h);
  return {ref, true};
}

void Store::truncate(std::uint64_t n) {
  while (order_.size() > n) {
    const std::uint32_t ref = order_.back();
    order_.pop_back();
    --groups_[ref_is_shadow(ref)][ref_quads(ref)].count;
    shadows_ -= ref_is_shadow(ref);
  }
  slots_.assign(slots_.size(), 0);
  for (std::uint32_t ref : order_) {
    if (ref_is_shadow(ref)) continue;
    const Record r = record(ref);
    index(ref, hash(r.code(), r.nq));
  }
}

namespace {

void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  out.insert(out.end(), p, p + 8);
}

}  // namespace

void Store::sort_groups(int max_q, std::vector<std::vector<std::uint32_t>>& perm,
                        std::vector<std::vector<std::uint32_t>>& rank) const {
  perm.assign(max_q + 1, {});
  rank.assign(max_q + 1, {});
  for (int q = 6; q <= max_q && q < static_cast<int>(groups_[0].size()); ++q) {
    auto& p = perm[q];
    p.resize(groups_[0][q].count);
    std::iota(p.begin(), p.end(), 0u);
    std::sort(p.begin(), p.end(), [&](std::uint32_t a, std::uint32_t b) {
      return std::memcmp(record_bytes_at(false, q, a), record_bytes_at(false, q, b), code_bytes(q)) < 0;
    });
    rank[q].resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) rank[q][p[i]] = static_cast<std::uint32_t>(i);
  }
}

void Store::write_group(std::ostream& out, Crc32& crc, bool shadow, int q,
                        const std::vector<std::uint32_t>& perm,
                        const std::vector<std::vector<std::uint32_t>>& rank) const {
  const int rb = record_bytes(q);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(rb) * 4096);
  for (std::size_t i = 0; i < perm.size(); i += 4096) {
    const std::size_t n = std::min<std::size_t>(4096, perm.size() - i);
    for (std::size_t k = 0; k < n; ++k) {
      std::uint8_t* o = buf.data() + k * rb;
      std::memcpy(o, record_bytes_at(shadow, q, perm[i + k]), rb);
      std::uint32_t parent = Record{o, q}.parent();
      if (parent != no_parent && !ref_is_shadow(parent))  // shadows keep their order
        parent = make_ref(ref_quads(parent), rank[ref_quads(parent)][ref_index(parent)]);
      std::memcpy(o + code_bytes(q), &parent, 4);
    }
    crc.add(buf.data(), n * rb);
    out.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(n * rb));
  }
}

void Store::write(const std::string& path, const std::vector<TableLevelStats>& levels) const {
  const int nlev = static_cast<int>(levels.size()), max_q = quads_for(nlev);
  // Each group sorted by code; rank[q][old index] = new index.
  std::vector<std::vector<std::uint32_t>> perm, rank;
  sort_groups(max_q, perm, rank);
  // Shadows in insertion order.
  std::vector<std::vector<std::uint32_t>> shadow_order(max_q + 1);
  for (int q = 6; q <= max_q && q < static_cast<int>(groups_[1].size()); ++q) {
    shadow_order[q].resize(groups_[1][q].count);
    std::iota(shadow_order[q].begin(), shadow_order[q].end(), 0u);
  }
  std::vector<std::uint8_t> body;
  for (const TableLevelStats& l : levels) put_u64(body, l.boundaries);
  for (int q = 6; q <= max_q; ++q) put_u64(body, perm[q].size());
  for (int q = 6; q <= max_q; ++q) put_u64(body, shadow_order[q].size());
  Header h{};
  std::memcpy(h.magic, magic, 8);
  h.version = version;
  h.levels = static_cast<std::uint32_t>(nlev);
  h.min_quads = 6;
  h.max_quads = static_cast<std::uint32_t>(max_q);
  h.entries = size();
  h.shadows = shadows();
  h.body_bytes = body.size();
  for (int q = 6; q <= max_q; ++q)
    h.body_bytes += (perm[q].size() + shadow_order[q].size()) * record_bytes(q);
  // The checksum of the records is computed as they are written: the
  // header is written again at the end, with it.
  write_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    Crc32 crc;
    crc.add(body.data(), body.size());
    out.write(reinterpret_cast<const char*>(body.data()), static_cast<std::streamsize>(body.size()));
    for (int q = 6; q <= max_q; ++q) write_group(out, crc, false, q, perm[q], rank);
    for (int q = 6; q <= max_q; ++q) write_group(out, crc, true, q, shadow_order[q], rank);
    h.body_crc = crc.value();
    h.header_crc = crc32(&h, offsetof(Header, header_crc));
    out.seekp(0);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
  });
}

}  // namespace hexcp::shell::table
