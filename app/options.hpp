// hexcp — the command: option parsing shared by the subcommands.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <boost/program_options.hpp>

namespace hexcp::app {

namespace po = boost::program_options;

/// Parses args with `desc` and positional names; prints help and returns
/// false (with *status set) on --help or a usage error.
bool parse(const std::string& cmd, const std::string& synopsis, const std::vector<std::string>& args,
           po::options_description& desc, const po::positional_options_description& pos,
           po::variables_map& vm, int* status);

// The numeric options are declared as strings (po::value<std::string>) and
// read by the functions below, so that every one is checked the same way:
// an integer is read whole by std::from_chars (an overflow is an error, not
// undefined behaviour or a wrapped-around number), a real number must be
// finite and in its range. Each prints "hexcp CMD: --name V: must be ..."
// on a bad value and returns false (the command then exits 2).

/// The largest limit on hexahedra or interior vertices, and the largest
/// level, an option takes: beyond what the model supports anyway (Problem
/// refuses what it cannot hold), and small enough that a loop over levels
/// cannot overflow an int.
constexpr int max_limit = 1000000000;

/// All of `text` as a decimal integer (an optional '-' and digits, nothing
/// else); false if it is not one or does not fit in a long long.
bool parse_integer(std::string_view text, long long* out);
/// All of `text` as a decimal number (std::from_chars: also "nan" and
/// "inf", for the callers to refuse); false if it is not one or is out of
/// the range of a double.
bool parse_real(std::string_view text, double* out);

/// The integer option `--name` if it lies in [lo, hi]; otherwise prints
/// "hexcp CMD: --name V: must be from LO to HI (why)" ("must be an integer
/// from ..." if V is not one, or too large to read) and returns false. The int form needs [lo, hi] within int.
bool integer_in_range(const po::variables_map& vm, const std::string& name, long long lo,
                      long long hi, const std::string& cmd, long long* out,
                      const std::string& why = "");
bool integer_in_range(const po::variables_map& vm, const std::string& name, int lo, int hi,
                      const std::string& cmd, int* out, const std::string& why = "");

/// The real option `--name` if it is a finite number in [lo, hi];
/// otherwise prints "hexcp CMD: --name V: must be a finite number from LO
/// to HI (why)" and returns false.
bool real_in_range(const po::variables_map& vm, const std::string& name, double lo, double hi,
                   const std::string& cmd, double* out, const std::string& why = "");

/// The time option `--name` in seconds: finite, from 0 to 1e9 (max_seconds
/// of search/driver.hpp); `zero` says what 0 means ("none"), or is empty if
/// 0 is refused too (then the time must be above 0). Otherwise prints
/// "hexcp CMD: --name V: must be a finite number of seconds from 0 (none)
/// to 1e9" and returns false.
bool seconds_option(const po::variables_map& vm, const std::string& name, const std::string& cmd,
                    double* out, const std::string& zero = "none");

}  // namespace hexcp::app
