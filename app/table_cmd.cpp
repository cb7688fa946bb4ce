// hexcp — the command: table build | info. The table of the boundaries
// shellable with at most n hexahedra (thesis 5.2.1, Algorithm 8, Table 5.1).
#include <iomanip>
#include <iostream>

#include "app/commands.hpp"
#include "app/json.hpp"
#include "app/search_options.hpp"
#include "mesh/error.hpp"
#include "shelling/table.hpp"

namespace hexcp::app {

namespace {

const char* table_usage =
    "usage: hexcp table build --max-hexes n -o FILE [--from FILE] [--json]\n"
    "       hexcp table info FILE [--json]\n";

void print_levels(std::ostream& out, const std::vector<std::uint64_t>& at, const std::vector<double>& t) {
  std::uint64_t total = 0;
  out << "  level  new boundaries  at most level      time (s)\n";
  for (std::size_t k = 0; k < at.size(); ++k) {
    total += at[k];
    out << "  " << std::setw(5) << k + 1 << std::setw(16) << at[k] << std::setw(15) << total;
    if (k < t.size() && t[k] > 0) out << std::setw(14) << std::fixed << std::setprecision(2) << t[k];
    out << "\n";
  }
  out.unsetf(std::ios::floatfield);
}

Json table_json(const shell::ShellTable& t) {
  std::vector<std::uint64_t> at, up_to, by_quads;
  for (int k = 1; k <= t.levels(); ++k) at.push_back(t.at_level(k)), up_to.push_back(t.up_to_level(k));
  for (int q = t.min_quads(); q <= t.max_quads(); ++q) by_quads.push_back(t.with_quads(q));
  Json j;
  j.str("file", t.path())
      .num("levels", t.levels())
      .unum("boundaries", t.size())
      .unum("shadows", t.shadows())
      .nums("at_level", at)
      .nums("up_to_level", up_to)
      .num("min_quads", t.min_quads())
      .nums("with_quads", by_quads)
      .unum("file_bytes", t.file_bytes())
      .real("bytes_per_boundary", t.size() ? double(t.file_bytes()) / double(t.size()) : 0.0);
  return j;
}

int table_info(const std::vector<std::string>& args) {
  po::options_description desc("options");
  std::string file;
  desc.add_options()("table", po::value(&file)->required(), "the table file")("json", "one JSON object");
  po::positional_options_description pos;
  pos.add("table", 1);
  po::variables_map vm;
  int status;
  if (!parse("table info", "FILE [--json]", args, desc, pos, vm, &status)) return status;
  try {
    const shell::ShellTable t = shell::ShellTable::open(file);
    if (vm.count("json")) {
      std::cout << table_json(t).dump() << std::endl;
      return 0;
    }
    std::vector<std::uint64_t> at;
    for (int k = 1; k <= t.levels(); ++k) at.push_back(t.at_level(k));
    std::cout << file << ": boundaries shellable with at most " << t.levels()
              << " hexahedra, checksums good\n";
    print_levels(std::cout, at, {});
    std::cout << "  " << t.size() << " boundaries of " << t.min_quads() << " to " << t.max_quads()
              << " quads (and " << t.shadows() << " shadow records), " << t.file_bytes() << " bytes (" << std::fixed << std::setprecision(1)
              << double(t.file_bytes()) / double(t.size()) << " bytes per boundary)\n";
    return 0;
  } catch (const InputError& e) {
    std::cerr << "hexcp table info: " << e.what() << "\n";
    return exit_usage;
  }
}

struct BuildRun {
  int max_hexes = 0;
  std::string out, from;
  bool json = false, pinches = false, greedy = false;
};

bool parse_build(const std::vector<std::string>& args, BuildRun* r, int* status) {
  po::options_description desc("options");
  desc.add_options()("max-hexes,H", po::value<std::string>()->required(),
                     ("levels: hexahedra at most (1.." + std::to_string(shell::max_table_levels) + ")")
                         .c_str())(
      "output,o", po::value(&r->out)->required(), "the table file to write")(
      "from", po::value(&r->from), "start from this table (its levels are kept)")(
      "allow-pinches", "keep meshes pinched along an edge too (not shellings; for comparing counts)")(
      "greedy", "expand only the first mesh found of each boundary (the thesis's Algorithm 8 as written)")(
      "json", "last stdout line: one JSON object");
  po::variables_map vm;
  if (!parse("table build", "--max-hexes n -o FILE [--from FILE]", args, desc, {}, vm, status))
    return false;
  if (!integer_in_range(vm, "max-hexes", 1, shell::max_table_levels, "table build", &r->max_hexes)) {
    *status = exit_usage;
    return false;
  }
  r->json = vm.count("json") > 0;
  r->pinches = vm.count("allow-pinches") > 0;
  r->greedy = vm.count("greedy") > 0;
  return true;
}

int table_build(const std::vector<std::string>& args) {
  BuildRun r;
  int status = 0;
  if (!parse_build(args, &r, &status)) return status;
  shell::TableBuilder b(r.pinches, r.greedy);
  try {
    if (!r.from.empty()) b.resume_from(shell::ShellTable::open(r.from));
  } catch (const InputError& e) {
    std::cerr << "hexcp table build: " << e.what() << "\n";
    return exit_usage;
  }
  const int start = b.levels_done();
  InterruptGuard guard;
  const bool complete = b.run(r.max_hexes, InterruptGuard::flag(),
                              [](const shell::TableLevelStats& s, std::uint64_t done, std::uint64_t total) {
    std::cerr << "  level " << s.level << ": " << plural(s.boundaries, "new boundary", "new boundaries")
              << " from " << done << " of the " << total << " states of level " << s.level - 1;
    if (done == total) std::cerr << ", done in " << std::fixed << std::setprecision(3) << s.time_s << " s";
    std::cerr << "\n";
  });
  if (b.levels_done() == start && !complete) {
    std::cerr << "hexcp table build: interrupted before a level was complete; nothing written\n";
    return InterruptGuard::status();
  }
  try {
    b.write(r.out);
  } catch (const std::exception& e) {
    std::cerr << "hexcp table build: " << e.what() << "\n";
    return 1;
  }
  const shell::ShellTable t = shell::ShellTable::open(r.out);
  std::ostream& human = r.json ? std::cerr : std::cout;
  std::vector<std::uint64_t> at;
  std::vector<double> times;
  for (const auto& s : b.level_stats()) at.push_back(s.boundaries), times.push_back(s.time_s);
  human << (complete ? "" : "INTERRUPTED: ") << r.out << ": " << t.size()
        << " boundaries shellable with at most " << t.levels() << " hexahedra"
        << (r.pinches ? " (pinched meshes allowed)" : "") << (r.greedy ? " (greedy)" : "") << ", "
        << t.shadows() << " shadow records\n";
  print_levels(human, at, times);
  human << "  " << t.file_bytes() << " bytes, " << std::fixed << std::setprecision(1)
        << double(t.file_bytes()) / double(t.size()) << " bytes per boundary\n";
  if (r.json) {
    Json j = table_json(t);
    j.nums("level_time_s", times)
        .boolean("complete", complete)
        .boolean("allow_pinches", r.pinches)
        .boolean("greedy", r.greedy);
    std::cout << j.dump() << std::endl;
  }
  return complete ? 0 : InterruptGuard::status();
}

}  // namespace

int cmd_table(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::cout << table_usage;
    return args.empty() ? exit_usage : 0;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "build") return table_build(rest);
  if (args[0] == "info") return table_info(rest);
  std::cerr << "hexcp table: unknown subcommand '" << args[0] << "'\n" << table_usage;
  return exit_usage;
}

}  // namespace hexcp::app
