// hexcp — the command: the job of a resumable search (`search --work-dir
// DIR`, `search --resume DIR`).
//
// DIR/job keeps the options that define the search tree and its output
// (the boundary, the limits, the rules and heuristics, --split, the number
// of subproblems of the plan, -o), one
// argument per line with a checksum; DIR/boundary.EXT is a copy of the
// boundary, so the job does not depend on the original file staying as it
// was. The options of a run (threads, MPI, time limit, progress, output
// format) are not kept: each run, the first and every resume, gives its own.
// The job's fingerprint (the checksums of both files) goes into the plan,
// which refuses another job's directory.
#pragma once

#include <string>
#include <vector>

#include "app/options.hpp"

namespace hexcp::app {

struct Job {
  std::vector<std::string> args;  ///< the kept arguments, the boundary as a path in DIR
  std::string fingerprint;
};

/// The options of a run rather than of the job.
bool is_run_option(const std::string& long_name);

/// Starts a job in `dir` from the parsed arguments of `hexcp search` and
/// `extra` arguments to keep (the plan's size, when the command worked it
/// out): copies the boundary, writes DIR/job. Throws std::runtime_error
/// naming the file if that fails.
Job create_job(const std::string& dir, const po::parsed_options& parsed, const std::string& boundary,
               const std::vector<std::string>& extra = {});

/// Reads DIR/job; throws std::runtime_error naming the file and line.
Job read_job(const std::string& dir);

/// Whether DIR holds a job.
bool has_job(const std::string& dir);

}  // namespace hexcp::app
