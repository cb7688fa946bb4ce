// hexcp — the command: one function per subcommand. Each returns the exit
// status; bad input is reported on stderr as "file:line: message" with
// status 2.
#pragma once

#include <string>
#include <vector>

namespace hexcp::app {

int cmd_info(const std::vector<std::string>& args);
int cmd_check(const std::vector<std::string>& args);
int cmd_convert(const std::vector<std::string>& args);
int cmd_search(const std::vector<std::string>& args);
int cmd_bound(const std::vector<std::string>& args);
int cmd_quality(const std::vector<std::string>& args);
int cmd_untangle(const std::vector<std::string>& args);

/// Exit status for bad input or usage.
constexpr int exit_usage = 2;

}  // namespace hexcp::app
