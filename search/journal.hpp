// hexcp — search: the files of a resumable search (thesis 4.1.3 run for
// days must survive a crash).
//
// A work directory holds
//   plan     the decomposition: the job's fingerprint, the statistics and
//            solutions of the breadth-first expansion, and one Path per
//            subproblem. Written once, to a temporary file then renamed, with
//            a checksum over the whole file.
//   journal  one record per finished subproblem, appended with a single
//            write: its id, nodes, failures, propagations, depth, time and
//            solutions, the plan's id (the checksum of the plan file), then a
//            CRC-32 of the line. A record that was cut short or damaged fails
//            its checksum: it is dropped (the file is rewritten without it,
//            atomically) and its subproblem is redone. A whole record of
//            another plan means the journal is not this plan's (a plan made
//            again after it was lost, another job's journal): it is refused,
//            never merged, since its ids name other subproblems.
// The command keeps the job itself (its options and a copy of the boundary)
// beside them; see app/search_cmd.cpp.
//
// A record is also the message an MPI worker sends to the master, and a
// subproblem line the message the master sends to a worker.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "search/decompose.hpp"

namespace hexcp::detail {

struct SubproblemResult {
  std::uint64_t id = 0;
  std::uint64_t nodes = 0, failures = 0, propagations = 0;
  unsigned long depth = 0;  ///< depth below the subproblem's root
  double time_s = 0;
  std::vector<Solution> solutions;
};

struct Plan {
  std::string fingerprint;  ///< of the job that made it
  std::string id;           ///< the plan file's checksum (set by write_plan and read_plan)
  std::uint64_t nodes = 0, failures = 0, propagations = 0;
  unsigned long depth = 0;
  double time_s = 0;
  std::vector<Solution> solutions;  ///< met during the expansion
  std::vector<Path> subproblems;
};

/// The CRC-32 of `bytes` as 8 hex digits (the checksum of every line and
/// file of a work directory).
std::string crc32_hex(const std::string& bytes);
/// The whole file; false if there is none; throws std::runtime_error naming
/// it if it is not a regular file or cannot be read.
bool read_file(const std::string& file, std::string* bytes);
/// Writes all of `bytes` to fd (retrying short writes and EINTR); false on
/// an error (errno says which).
bool write_all(int fd, const std::string& bytes);

/// A record as one line (ending in '\n') with its checksum, for the plan
/// with id `plan` ("-": unknown, as in a worker's message).
std::string encode_record(const SubproblemResult& r, const std::string& plan = "-");
/// Reads a record (and its plan id, if asked); false if the line is cut
/// short, damaged or malformed.
bool decode_record(const std::string& line, SubproblemResult* r, std::string* plan = nullptr);

/// A subproblem as one line with its checksum (the master's message).
std::string encode_subproblem(std::uint64_t id, const Path& p);
bool decode_subproblem(const std::string& line, std::uint64_t* id, Path* p);

/// Writes the plan atomically; sets plan->id.
void write_plan(const std::string& file, Plan* plan);
/// Reads a plan: false if there is none; throws std::runtime_error (with
/// the file and line) if it is damaged.
bool read_plan(const std::string& file, Plan* plan);

/// The journal of finished subproblems.
class Journal {
 public:
  /// Reads `file` (if it exists) against the plan with id `plan` and
  /// `subproblems` subproblems. Damaged records, duplicates and ids out of
  /// range are dropped, each with a line in `warnings`; if there was any,
  /// the file is rewritten atomically with the good records only. A record
  /// of another plan throws InputError: the journal is not this plan's.
  Journal(std::string file, std::size_t subproblems, std::vector<std::string>* warnings,
          std::string plan);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  /// The good records read at opening, in file order.
  const std::vector<SubproblemResult>& records() const { return records_; }
  bool done(std::uint64_t id) const { return done_[id]; }

  /// Appends a record with one write(2); flushes to disk at most once a
  /// second (a process killed at any moment loses nothing that was written;
  /// a machine crash may lose the last second's records, which are redone).
  void append(const SubproblemResult& r);
  /// Flushes to disk.
  void sync();

 private:
  /// Reads the records of the file (false if there is none); true in
  /// *rewrite if some were dropped.
  bool load(std::vector<std::string>* warnings, bool* rewrite);

  std::string file_;
  std::string plan_;
  int fd_ = -1;
  std::vector<SubproblemResult> records_;
  std::vector<bool> done_;
  double last_sync_ = 0;
};

}  // namespace hexcp::detail
