// hexcp — shelling: reading the table file (memory-mapped).
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mesh/error.hpp"
#include "shelling/table_data.hpp"
#include "symmetry/canonical_code.hpp"

namespace hexcp::shell {

using namespace table;

void ShellTable::Data::map_file() {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) fail(std::string("cannot open the table: ") + std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail("not a regular file");
  }
  bytes = static_cast<std::size_t>(st.st_size);
  if (bytes < sizeof(Header)) {
    ::close(fd);
    fail("not a hexcp table (" + std::to_string(bytes) + " bytes, shorter than its header)");
  }
  void* p = mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) fail(std::string("cannot map the table: ") + std::strerror(errno));
  map = static_cast<const std::uint8_t*>(p);
  madvise(p, bytes, MADV_RANDOM);
}

void ShellTable::Data::check_header() {
  std::memcpy(&header, map, sizeof header);
  if (std::memcmp(header.magic, magic, 8) != 0)
    fail("not a hexcp table of shellable boundaries (its first bytes are not \"HEXCPTB1\")");
  if (header.version != version)
    fail("a table of format version " + std::to_string(header.version) + "; this hexcp reads version " +
         std::to_string(version));
  if (crc32(map, offsetof(Header, header_crc)) != header.header_crc)
    fail("damaged: the header's checksum does not match");
  if (header.levels < 1 || header.levels > static_cast<std::uint32_t>(max_table_levels) ||
      header.min_quads != 6 || header.max_quads != static_cast<std::uint32_t>(quads_for(header.levels)))
    fail("damaged: the header's figures are not those of a table");
  if (bytes != sizeof(Header) + header.body_bytes)
    fail("cut short or padded: " + std::to_string(bytes) + " bytes, the header announces " +
         std::to_string(sizeof(Header) + header.body_bytes));
  madvise(const_cast<std::uint8_t*>(map), bytes, MADV_SEQUENTIAL);
  const std::uint32_t crc = crc32(map + sizeof(Header), header.body_bytes);
  madvise(const_cast<std::uint8_t*>(map), bytes, MADV_RANDOM);
  if (crc != header.body_crc) fail("damaged: the checksum of its contents does not match");
}

void ShellTable::Data::read_directory() {
  const std::uint8_t* p = map + sizeof(Header);
  auto u64 = [&p] {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    p += 8;
    return v;
  };
  std::uint64_t by_level = 0, by_size = 0, shadow_count = 0;
  for (std::uint32_t k = 0; k < header.levels; ++k) by_level += level_counts.emplace_back(u64());
  groups.resize(header.max_quads + 1);
  shadows.resize(header.max_quads + 1);
  for (std::uint32_t q = 6; q <= header.max_quads; ++q) by_size += groups[q].count = u64();
  for (std::uint32_t q = 6; q <= header.max_quads; ++q) shadow_count += shadows[q].count = u64();
  std::uint64_t need = static_cast<std::uint64_t>(p - map);
  for (auto* family : {&groups, &shadows})
    for (std::uint32_t q = 6; q <= header.max_quads; ++q) {
      (*family)[q].base = map + need;
      need += (*family)[q].count * record_bytes(static_cast<int>(q));
    }
  if (by_level != header.entries || by_size != header.entries || shadow_count != header.shadows ||
      need != bytes)
    fail("damaged: its directory does not add up");
}

ShellTable::ShellTable() = default;
ShellTable::~ShellTable() = default;
ShellTable::ShellTable(ShellTable&&) noexcept = default;
ShellTable& ShellTable::operator=(ShellTable&&) noexcept = default;

ShellTable ShellTable::open(const std::string& path) {
  ShellTable t;
  t.d_ = std::make_unique<Data>();
  t.d_->path = path;
  t.d_->map_file();
  t.d_->check_header();
  t.d_->read_directory();
  return t;
}

int ShellTable::levels() const { return static_cast<int>(d_->header.levels); }
std::uint64_t ShellTable::size() const { return d_->header.entries; }
std::uint64_t ShellTable::shadows() const { return d_->header.shadows; }
std::uint64_t ShellTable::file_bytes() const { return d_->bytes; }
int ShellTable::max_quads() const { return static_cast<int>(d_->header.max_quads); }
const std::string& ShellTable::path() const { return d_->path; }
std::uint64_t ShellTable::at_level(int k) const {
  return k >= 1 && k <= levels() ? d_->level_counts[k - 1] : 0;
}
std::uint64_t ShellTable::up_to_level(int k) const {
  std::uint64_t n = 0;
  for (int i = 1; i <= k && i <= levels(); ++i) n += d_->level_counts[i - 1];
  return n;
}
std::uint64_t ShellTable::with_quads(int q) const {
  return q >= 6 && q <= max_quads() ? d_->groups[q].count : 0;
}

std::int64_t ShellTable::find(const sym::QuadGraph& g, std::vector<int>* canon) const {
  const int q = g.num_quads();
  if (q < 6 || q > max_quads() || g.num_vertices() > sym::Canonizer::max_vertices) return -1;
  thread_local sym::Canonizer canonizer;
  thread_local std::vector<std::uint8_t> code;
  code.resize(code_bytes(q));
  canonizer.canonical(g, code.data(), canon);
  return find_code(q, code.data());
}

std::int64_t ShellTable::find_code(int q, const std::uint8_t* code) const {
  if (q < 6 || q > max_quads()) return -1;
  const Group& grp = d_->groups[q];
  const int rb = record_bytes(q), cb = code_bytes(q);
  std::uint64_t lo = 0, hi = grp.count;
  while (lo < hi) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    const int c = std::memcmp(grp.base + mid * rb, code, cb);
    if (c == 0) return static_cast<std::int64_t>(make_ref(q, mid));
    if (c < 0) lo = mid + 1;
    else hi = mid;
  }
  return -1;
}

int ShellTable::level(std::int64_t entry) const {
  return d_->record(static_cast<std::uint32_t>(entry)).level();
}

std::vector<Quad> ShellTable::surface(std::int64_t entry) const {
  const Record r = d_->record(static_cast<std::uint32_t>(entry));
  std::vector<Quad> quads;
  int nv = 0;
  if (!sym::decode_code(r.code(), r.nq, quads, &nv)) d_->fail("inconsistent: a code does not decode");
  return quads;
}

std::vector<Hex> ShellTable::mesh(std::int64_t entry, int* num_vertices) const {
  Replayed r;
  const Data& d = *d_;
  auto record_of = [&d](std::uint32_t ref) {
    if (!d.has(ref)) d.fail("inconsistent: a parent reference out of range");
    return d.record(ref);
  };
  if (!replay(static_cast<std::uint32_t>(entry), record_of, &r))
    d.fail("inconsistent: a stored shelling does not replay to its boundary");
  *num_vertices = r.num_vertices;
  return r.hexes;
}

}  // namespace hexcp::shell
