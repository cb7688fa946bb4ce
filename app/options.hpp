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

}  // namespace hexcp::app
