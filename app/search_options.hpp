// hexcp — the command: options and plumbing shared by `search` and `bound`:
// the rule and heuristic switches, the engine settings, interrupts, the
// progress line.
#pragma once

#include <atomic>
#include <string>

#include "app/options.hpp"
#include "search/driver.hpp"

namespace hexcp::app {

/// --front, --vertex-order, --value-order, --precedence, and the switches
/// of the optional rules.
void add_rule_options(po::options_description& desc);
/// --threads, --parallel, --split, --subproblems, --time-limit, --progress,
/// --copy-distance, --adaptive-distance.
void add_engine_options(po::options_description& desc);

/// Reads the options added above; on a bad value (out of range, negative,
/// a time that is not finite) prints "hexcp CMD: ..." and returns false.
bool read_rule_options(const po::variables_map& vm, const std::string& cmd, ModelOptions* mo);
bool read_engine_options(const po::variables_map& vm, const std::string& cmd, SearchOptions* so);

/// --forbid-edge names boundary vertices only (interior labels are only
/// fixed up to renaming); prints "hexcp CMD: ..." and returns false if not.
bool check_user_constraints(const Problem& pb, const ModelOptions& mo, const std::string& cmd);

/// Warnings for rules forced on where they are unsound (see `hexcp info`).
void warn_unsound_rules(const Problem& pb, const ModelOptions& mo, const std::string& cmd);

/// SIGINT/SIGTERM set a flag that stops the search cleanly; a second signal
/// ends the process.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  static const std::atomic<bool>* flag();
  /// 128 + the signal received, or 0.
  static int status();
};

/// Prepares the output directory `dir` (-o) for files named `prefix`...;
/// nothing to do if `dir` is empty. `dir` must be absent (it is created)
/// or a directory. Temporary files that a killed run left there are
/// removed, each said on stderr. Files `prefix`* already there would be
/// mixed with this run's: they are refused, unless `overwrite` (they are
/// removed first) or `own` (a resumed job's own files, which it rewrites).
/// Returns -1 to go on, else the exit status (messages "hexcp CMD: ...").
int prepare_output_dir(const std::string& dir, const std::string& prefix, bool overwrite, bool own,
                       const std::string& cmd);

/// The progress line on stderr.
void print_progress(const Progress& p);

template <class N>
std::string plural(N n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace hexcp::app
