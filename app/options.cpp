#include "app/options.hpp"

#include <iostream>

#include "app/commands.hpp"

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

}  // namespace hexcp::app
