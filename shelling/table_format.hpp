// hexcp — shelling: the table's records, file header and shelling replay,
// shared by the builder and the reader (see shelling/table.hpp).
#pragma once

#include <boost/crc.hpp>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

#include "mesh/types.hpp"

namespace hexcp::shell::table {

inline constexpr char magic[8] = {'H', 'E', 'X', 'C', 'P', 'T', 'B', '1'};
inline constexpr std::uint32_t version = 1;
inline constexpr std::uint32_t no_parent = 0xffffffffu;
/// A reference: bit 31 set for a shadow record, bits 25..30 the number of
/// quads, bits 0..24 the index in its group.
inline constexpr int index_bits = 25;
inline constexpr std::uint32_t shadow_bit = 1u << 31;

inline int code_bytes(int nq) { return 2 * (nq - 1); }
inline int record_bytes(int nq) { return code_bytes(nq) + 7; }
/// The largest number of quads of a boundary with `levels` hexahedra.
inline int quads_for(int levels) { return 6 + 4 * (levels - 1); }

/// A 64-bit hash of the code of a surface of nq quads.
std::uint64_t code_hash(const std::uint8_t* code, int nq);

inline std::uint32_t make_ref(int nq, std::uint64_t index, bool shadow = false) {
  return (shadow ? shadow_bit : 0u) | static_cast<std::uint32_t>(nq) << index_bits |
         static_cast<std::uint32_t>(index);
}
inline bool ref_is_shadow(std::uint32_t ref) { return ref & shadow_bit; }
inline int ref_quads(std::uint32_t ref) { return static_cast<int>((ref & ~shadow_bit) >> index_bits); }
inline std::uint64_t ref_index(std::uint32_t ref) { return ref & ((1u << index_bits) - 1); }

/// A record: code, then parent (u32), flip (u16), level (u8).
struct Record {
  const std::uint8_t* p;
  int nq;
  const std::uint8_t* code() const { return p; }
  std::uint32_t parent() const {
    std::uint32_t v;
    std::memcpy(&v, p + code_bytes(nq), 4);
    return v;
  }
  int flip() const {
    std::uint16_t v;
    std::memcpy(&v, p + code_bytes(nq) + 4, 2);
    return v;
  }
  int level() const { return p[code_bytes(nq) + 6]; }
};

inline void write_record(std::uint8_t* out, int nq, const std::uint8_t* code, std::uint32_t parent,
                         int flip, int level) {
  std::memcpy(out, code, code_bytes(nq));
  std::memcpy(out + code_bytes(nq), &parent, 4);
  const auto f = static_cast<std::uint16_t>(flip);
  std::memcpy(out + code_bytes(nq) + 4, &f, 2);
  out[code_bytes(nq) + 6] = static_cast<std::uint8_t>(level);
}

/// The 64-byte header.
struct Header {
  char magic[8];
  std::uint32_t version;
  std::uint32_t levels;
  std::uint32_t min_quads;
  std::uint32_t max_quads;
  std::uint64_t entries;     ///< boundaries (searchable records)
  std::uint64_t shadows;     ///< shadow records (parents only, after the searchable ones)
  std::uint64_t body_bytes;  ///< everything after the header
  std::uint32_t body_crc;
  std::uint32_t reserved[2];
  std::uint32_t header_crc;  ///< of the 60 bytes before
};
static_assert(sizeof(Header) == 64);

/// CRC-32 (as zlib's and the journal's), over bytes given in pieces.
class Crc32 {
 public:
  void add(const void* data, std::size_t n) { c_.process_bytes(data, n); }
  std::uint32_t value() const { return c_.checksum(); }

 private:
  boost::crc_32_type c_;
};
std::uint32_t crc32(const void* data, std::size_t n);

/// Record of a reference (from the builder's store or the mapped file).
using RecordOf = std::function<Record(std::uint32_t ref)>;

struct Replayed {
  std::vector<Quad> surface;  ///< the entry's surface, canonical labels, into the mesh
  std::vector<Hex> hexes;     ///< 0..V-1 the surface, V.. interior, the cube first
  int num_vertices = 0;
};

/// Replays the shelling of `ref` from the cube along its parents; false if
/// a step does not give the code recorded (an inconsistent table).
bool replay(std::uint32_t ref, const RecordOf& record_of, Replayed* out);

}  // namespace hexcp::shell::table
