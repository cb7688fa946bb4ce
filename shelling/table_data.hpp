// hexcp — shelling: the inside of an opened table (the mapping, its
// header and groups), shared by the reader and the builder that resumes
// from it.
#pragma once

#include <string>
#include <sys/mman.h>
#include <vector>

#include "mesh/error.hpp"
#include "shelling/table.hpp"
#include "shelling/table_format.hpp"

namespace hexcp::shell {

struct ShellTable::Group {
  const std::uint8_t* base = nullptr;
  std::uint64_t count = 0;
};

struct ShellTable::Data {
  std::string path;
  const std::uint8_t* map = nullptr;
  std::size_t bytes = 0;
  table::Header header{};
  std::vector<std::uint64_t> level_counts;
  std::vector<Group> groups;   // searchable records, by number of quads
  std::vector<Group> shadows;  // shadow records (parents only), by number of quads
  ~Data() {
    if (map) munmap(const_cast<std::uint8_t*>(map), bytes);
  }
  table::Record record(std::uint32_t ref) const {
    const int q = table::ref_quads(ref);
    const Group& g = (table::ref_is_shadow(ref) ? shadows : groups)[q];
    return {g.base + table::ref_index(ref) * table::record_bytes(q), q};
  }
  /// Whether ref names a record of this table.
  bool has(std::uint32_t ref) const {
    const int q = table::ref_quads(ref);
    const auto& family = table::ref_is_shadow(ref) ? shadows : groups;
    return q >= 6 && q < static_cast<int>(family.size()) && table::ref_index(ref) < family[q].count;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(path + ": " + why);
  }
  void map_file();
  void check_header();
  void read_directory();
};

}  // namespace hexcp::shell
