// hexcp — shelling: the table of small shellable boundaries (thesis,
// 5.2.1, Algorithm 8, Table 5.1).
//
// Build: breadth-first over quad flips from the cube. A boundary of level
// k is the surface of a shellable mesh of k hexahedra; its children are
// the surfaces obtained by gluing one more hexahedron onto it (a flip on
// the surface oriented into the mesh) that is compatible with that mesh
// (the E / D_Q / D_H rules and no pinched edge: shelling/flips.hpp). Only
// the relations between the vertices of a boundary matter for later flips
// (every new hexahedron uses surface vertices and new ones), so the search
// is over states: a boundary and those relations (the pairs its own quads
// do not imply). Each boundary is recorded once, at the level it is first
// found, with that shelling; every new state is expanded, so that a
// boundary found later through another mesh of a known boundary is not
// lost: the table holds every boundary with a shelling of at most n
// hexahedra. A state of an already recorded boundary that leads further is
// kept as a shadow record, the parent of what it leads to. (With `greedy`,
// the thesis's Algorithm 8 as written: only each boundary's first state is
// expanded, which can miss boundaries; measured: docs/benchmarks/shelling.md.)
//
// Equality is the canonical code (symmetry/canonical_code.hpp, a complete
// invariant: one hash and one memcmp), in place of the thesis's signature
// and pairwise isomorphism tests.
//
// File (version 1, little-endian): a 64-byte header (magic "HEXCPTB1",
// version, levels, quad range, entries, CRC-32 of the header and of the
// rest), then per level the number of boundaries first found at it, then
// per number of quads q a group of records sorted by code: code (2(q-1)
// bytes), parent (u32: shadow << 31 | q << 25 | index, all ones for the
// cube), flip (u16: the index of the flip in find_flips on the parent as
// decoded), level (u8); then the shadow records, in the order found. A boundary's shelling is replayed from the cube along its parents;
// each step recomputes the child's code and checks it against the record.
// The reader maps the file, checks the checksums before anything else, and
// finds a boundary by binary search in its group. A table of n levels
// can be extended to more: its last level's meshes are replayed.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mesh/types.hpp"
#include "symmetry/quad_graph.hpp"

namespace hexcp::shell {

/// The largest number of levels a table may have (vertex labels of the
/// surfaces and of the flips on them stay below 64).
inline constexpr int max_table_levels = 13;

struct TableLevelStats {
  int level = 0;
  std::uint64_t boundaries = 0;  ///< first found at this level
  std::uint64_t candidates = 0;  ///< compatible flips tried from the level before
  double time_s = 0;
};

using TableProgress = std::function<void(const TableLevelStats&, std::uint64_t expanded,
                                         std::uint64_t to_expand)>;

class ShellTable;

class TableBuilder {
 public:
  /// With allow_pinches, flips that pinch the mesh along an edge are kept
  /// too (compatible_allowing_pinches): not shellings; for comparing counts.
  /// With greedy, only the first state of each boundary is expanded.
  explicit TableBuilder(bool allow_pinches = false, bool greedy = false);
  ~TableBuilder();
  TableBuilder(TableBuilder&&) noexcept;
  /// Levels 1 (the cube) .. levels_done() so far.
  int levels_done() const;
  /// Starts again from a table (its levels are kept; its last level's
  /// meshes are rebuilt by replaying their shellings).
  void resume_from(const ShellTable& t);
  /// Builds the levels up to max_levels; false if stopped by `interrupt`
  /// (the levels completed are kept). `progress` is called now and then
  /// while a level grows and once at its end.
  bool run(int max_levels, const std::atomic<bool>* interrupt = nullptr,
           const TableProgress& progress = {});
  const std::vector<TableLevelStats>& level_stats() const;
  std::uint64_t size() const;
  std::uint64_t shadows() const;
  /// Writes the table of the levels done (atomically).
  void write(const std::string& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class ShellTable {
 public:
  ShellTable();
  ~ShellTable();
  ShellTable(ShellTable&&) noexcept;
  ShellTable& operator=(ShellTable&&) noexcept;
  /// Maps and checks a table file; throws InputError naming the file and
  /// the damage (not a table, another version, cut short, bad checksum).
  static ShellTable open(const std::string& path);

  int levels() const;
  std::uint64_t size() const;
  std::uint64_t shadows() const;
  std::uint64_t file_bytes() const;
  int min_quads() const { return 6; }
  int max_quads() const;
  /// Boundaries first found at level k (1-based), and at most k.
  std::uint64_t at_level(int k) const;
  std::uint64_t up_to_level(int k) const;
  /// Boundaries with q quads.
  std::uint64_t with_quads(int q) const;

  /// The entry of the surface g (-1 if absent); canon (if given) gets the
  /// canonical label of each local vertex of g.
  std::int64_t find(const sym::QuadGraph& g, std::vector<int>* canon = nullptr) const;
  /// The entry with this canonical code of a surface of nq quads, or -1.
  std::int64_t find_code(int nq, const std::uint8_t* code) const;
  int level(std::int64_t entry) const;
  /// The entry's surface over its canonical labels, oriented into its mesh.
  std::vector<Quad> surface(std::int64_t entry) const;
  /// The entry's stored shelling: hexahedra over labels 0..V-1 (the
  /// surface's canonical labels) and V.. (interior; *num_vertices gets
  /// the total), in the table's order (the cube first). Throws InputError
  /// if the table is inconsistent.
  std::vector<Hex> mesh(std::int64_t entry, int* num_vertices) const;
  const std::string& path() const;

  struct Group;
  struct Data;

 private:
  friend class TableBuilder;
  std::unique_ptr<Data> d_;
};

}  // namespace hexcp::shell
