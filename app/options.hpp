// hexcp — the command: option parsing shared by the subcommands.
#pragma once

#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace hexcp::app {

namespace po = boost::program_options;

/// Parses args with `desc` and positional names; prints help and returns
/// false (with *status set) on --help or a usage error.
bool parse(const std::string& cmd, const std::string& synopsis, const std::vector<std::string>& args,
           po::options_description& desc, const po::positional_options_description& pos,
           po::variables_map& vm, int* status);

/// The integer option `--name` (read as a 64-bit integer, so that "-1" is
/// -1 and not a huge unsigned number) if it lies in [lo, hi]; otherwise
/// prints "hexcp CMD: --name V: ..." (with `range`, e.g. "from 1 to 10000",
/// and `why`) and returns false.
bool integer_in_range(const po::variables_map& vm, const std::string& name, long long lo,
                      long long hi, const std::string& cmd, long long* out,
                      const std::string& why = "");

/// The time option `--name` in seconds: finite, from 0 (none) to 1e9;
/// otherwise prints "hexcp CMD: --name V: ..." and returns false.
bool seconds_option(const po::variables_map& vm, const std::string& name, const std::string& cmd,
                    double* out);

}  // namespace hexcp::app
