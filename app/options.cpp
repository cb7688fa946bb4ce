#include "app/options.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>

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

bool parse_integer(std::string_view text, long long* out) {
  long long v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) return false;
  *out = v;
  return true;
}

bool parse_real(std::string_view text, double* out) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || ptr != end) return false;
  *out = v;
  return true;
}

namespace {

/// The text given for `--name` (a string option; its default if not given).
std::string text_of(const po::variables_map& vm, const std::string& name) {
  return vm[name].as<std::string>();
}

bool refuse(const std::string& cmd, const std::string& name, const std::string& text,
            const std::string& wanted) {
  std::cerr << "hexcp " << cmd << ": --" << name << " " << text << ": must be " << wanted << "\n";
  return false;
}

}  // namespace

bool integer_in_range(const po::variables_map& vm, const std::string& name, long long lo,
                      long long hi, const std::string& cmd, long long* out, const std::string& why) {
  const std::string text = text_of(vm, name);
  long long v = 0;
  const bool integer = parse_integer(text, &v);
  if (integer && v >= lo && v <= hi) {
    *out = v;
    return true;
  }
  return refuse(cmd, name, text,
                std::string(integer ? "" : "an integer ") + "from " + std::to_string(lo) + " to " +
                    std::to_string(hi) + (why.empty() ? "" : " (" + why + ")"));
}

bool integer_in_range(const po::variables_map& vm, const std::string& name, int lo, int hi,
                      const std::string& cmd, int* out, const std::string& why) {
  long long v = 0;
  if (!integer_in_range(vm, name, static_cast<long long>(lo), static_cast<long long>(hi), cmd, &v,
                        why))
    return false;
  *out = static_cast<int>(v);
  return true;
}

bool real_in_range(const po::variables_map& vm, const std::string& name, double lo, double hi,
                   const std::string& cmd, double* out, const std::string& why) {
  const std::string text = text_of(vm, name);
  double v = 0;
  if (parse_real(text, &v) && std::isfinite(v) && v >= lo && v <= hi) {
    *out = v;
    return true;
  }
  std::ostringstream range;
  range << "a finite number from " << lo << " to " << hi << (why.empty() ? "" : " (" + why + ")");
  return refuse(cmd, name, text, range.str());
}

bool seconds_option(const po::variables_map& vm, const std::string& name, const std::string& cmd,
                    double* out, const std::string& zero) {
  const std::string text = text_of(vm, name);
  double v = 0;
  if (parse_real(text, &v) && std::isfinite(v) && (zero.empty() ? v > 0 : v >= 0) &&
      v <= max_seconds) {
    *out = v;
    return true;
  }
  return refuse(cmd, name, text,
                zero.empty() ? "a finite number of seconds above 0, at most 1e9"
                             : "a finite number of seconds from 0 (" + zero + ") to 1e9");
}

}  // namespace hexcp::app
