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
// The Chapter 5 engine (shelling/): app/shell_cmd.cpp, app/table_cmd.cpp, app/mesh_cmd.cpp.
int cmd_shell(const std::vector<std::string>& args);
int cmd_table(const std::vector<std::string>& args);
int cmd_mesh(const std::vector<std::string>& args);
// Erickson's construction (construct/): app/buffer_cells_cmd.cpp, app/construct_cmd.cpp.
int cmd_buffer_cells(const std::vector<std::string>& args);
int cmd_construct(const std::vector<std::string>& args);

// Cavity remeshing (simplify/): app/simplify_cmd.cpp.
int cmd_simplify(const std::vector<std::string>& args);
/// Exit status for bad input or usage.
constexpr int exit_usage = 2;

}  // namespace hexcp::app
