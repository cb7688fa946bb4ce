// hexcp — shelling: the table's records while it is built: one group of
// fixed-size records per number of quads, in insertion order (chunks of
// 2^16 records, so growing never copies), and an open-addressing hash
// index over the codes; and, apart, the shadow records: other states of a
// boundary already recorded (another mesh of it, with other relations
// between its vertices) that are the parents of boundaries found from
// them. Shadows are not looked up; they only carry shellings.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "shelling/table.hpp"
#include "shelling/table_format.hpp"

namespace hexcp::shell::table {

class Store {
 public:
  /// The reference of the boundary with this code, and whether it is new
  /// (then recorded with parent, flip and level).
  std::pair<std::uint32_t, bool> insert(int nq, const std::uint8_t* code, std::uint32_t parent,
                                        int flip, int level);
  /// Records a shadow (never looked up); returns its reference.
  std::uint32_t insert_shadow(int nq, const std::uint8_t* code, std::uint32_t parent, int flip,
                              int level);
  Record record(std::uint32_t ref) const;
  /// Boundaries (searchable records).
  std::uint64_t size() const { return order_.size() - shadows_; }
  std::uint64_t shadows() const { return shadows_; }
  /// References of all records, shadows included, in insertion order.
  const std::vector<std::uint32_t>& order() const { return order_; }
  /// Keeps the first n records inserted (shadows included).
  void truncate(std::uint64_t n);
  /// Writes the table file (groups sorted by code, parents renumbered).
  void write(const std::string& path, const std::vector<TableLevelStats>& levels) const;

 private:
  static constexpr int chunk_bits = 16;
  struct Group {
    std::vector<std::unique_ptr<std::uint8_t[]>> chunks;  // not zeroed: pages on first touch
    std::uint64_t count = 0;
  };
  std::vector<Group> groups_[2];         // searchable and shadow records, by number of quads
  std::vector<std::uint64_t> slots_;     // (tag << 32) | (ref + 1), 0: empty
  std::vector<std::uint32_t> order_;
  std::uint64_t shadows_ = 0;
  std::uint8_t* slot_record(bool shadow, int nq, std::uint64_t index);
  const std::uint8_t* record_bytes_at(bool shadow, int nq, std::uint64_t index) const;
  std::uint32_t append(bool shadow, int nq, const std::uint8_t* code, std::uint32_t parent, int flip,
                       int level);
  void grow();
  void sort_groups(int max_q, std::vector<std::vector<std::uint32_t>>& perm,
                   std::vector<std::vector<std::uint32_t>>& rank) const;
  void write_group(std::ostream& out, Crc32& crc, bool shadow, int q,
                   const std::vector<std::uint32_t>& perm,
                   const std::vector<std::vector<std::uint32_t>>& rank) const;
  void index(std::uint32_t ref, std::uint64_t hash);
  static std::uint64_t hash(const std::uint8_t* code, int nq);
};

}  // namespace hexcp::shell::table
