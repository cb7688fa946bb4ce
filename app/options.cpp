#include "app/options.hpp"

#include <cmath>
#include <iostream>

#include "app/commands.hpp"
#include "search/driver.hpp"

namespace hexcp::app {

bool parse(const std::string& cmd, const std::string& synopsis, const std::vector<std::string>& args,
           po::options_description& desc, const po::positional_options_description& pos,
           po::variables_map& vm, int* status) {
  desc.add_options()("help,h", "show this help");
  try {
    po::store(po::command_line_parser(args).options(desc).positional(pos).run(), vm);
    if (vm.count("help")) {
      std::cout << "usage: hexcp " << cmd << " " << synopsis << "\n\n" << desc;
      *status = 0;
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "hexcp " << cmd << ": " << e.what() << "\nusage: hexcp " << cmd << " " << synopsis
              << "\n(hexcp " << cmd << " --help lists the options)\n";
    *status = exit_usage;
    return false;
  }
  return true;
}

bool integer_in_range(const po::variables_map& vm, const std::string& name, long long lo,
                      long long hi, const std::string& cmd, long long* out, const std::string& why) {
  const long long v = vm[name].as<long long>();
  if (v >= lo && v <= hi) {
    *out = v;
    return true;
  }
  std::cerr << "hexcp " << cmd << ": --" << name << " " << v << ": must be from " << lo << " to "
            << hi << (why.empty() ? "" : " (" + why + ")") << "\n";
  return false;
}

bool seconds_option(const po::variables_map& vm, const std::string& name, const std::string& cmd,
                    double* out) {
  const double v = vm[name].as<double>();
  if (std::isfinite(v) && v >= 0 && v <= max_seconds) {
    *out = v;
    return true;
  }
  std::cerr << "hexcp " << cmd << ": --" << name << " " << v
            << ": must be a finite number of seconds from 0 (none) to 1e9\n";
  return false;
}

}  // namespace hexcp::app
