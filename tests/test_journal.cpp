// hexcp tests: the decomposed search with a journal (thesis 4.1.3) finds
// what plain DFS finds, resumes without losing or repeating a subproblem,
// and detects damaged records.
#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "search/journal.hpp"
#include "search_util.hpp"

using namespace hexcp;
using namespace hexcp::test;
namespace fs = std::filesystem;

namespace {

Problem problem(const std::string& name, int h, int v) { return Problem(boundary(name), Limits{h, v}); }

/// A fresh directory, removed at the end of the test.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag) {
    static int n = 0;
    path = fs::temp_directory_path() /
           ("hexcp-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(++n));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string str() const { return path.string(); }
};

Found decomposed(const Problem& pb, const std::string& dir, unsigned threads, unsigned split,
                 ParallelMode mode = ParallelMode::Processes) {
  SearchOptions so;
  so.threads = threads;
  so.split = split;
  so.parallel = mode;
  so.work_dir = dir;
  so.fingerprint = "test";
  return search_with(pb, {}, so);
}

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream f(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l + "\n");
  return out;
}

void write_lines(const fs::path& file, const std::vector<std::string>& lines, const std::string& tail = "") {
  std::ofstream f(file, std::ios::binary | std::ios::trunc);
  for (auto& l : lines) f << l;
  f << tail;
}

const std::tuple<const char*, int, int> instances[] = {
    {"block_3x1x1.mesh", 12, 6}, {"block_2x1x1.mesh", 8, 12}, {"pyramid.mesh", 200, 5}};

}  // namespace

TEST_CASE("journal: the decomposed search finds exactly what plain DFS finds") {
  // Every split, from a handful of subproblems to thousands, and 1 to 3
  // threads: the same meshes with the same labels, each once, and the same
  // node count (the expansion counts what it explores, the subproblems the
  // rest).
  for (auto [name, h, v] : instances) {
    const std::string instance = name;
    INFO(instance);
    const Problem pb = problem(name, h, v);
    const Found ref = search(pb);
    REQUIRE(ref.stats.complete);
    for (unsigned split : {1u, 8u, 500u}) {
      for (auto [threads, mode] : {std::pair{1u, ParallelMode::Processes}, std::pair{3u, ParallelMode::Processes},
                                   std::pair{2u, ParallelMode::Split}}) {
        CAPTURE(split);
        CAPTURE(threads);
        const bool processes = mode == ParallelMode::Processes;
        CAPTURE(processes);
        TempDir dir("same");
        const Found f = decomposed(pb, dir.str(), threads, split, mode);
        CHECK(f.stats.complete);
        CHECK(f.stats.solutions == ref.stats.solutions);
        CHECK(f.meshes.size() == ref.meshes.size());
        CHECK(raw_meshes(f) == raw_meshes(ref));
        CHECK(f.stats.nodes == ref.stats.nodes);
        CHECK(f.stats.failures == ref.stats.failures);
        CHECK(f.stats.subproblems_done == f.stats.subproblems);
        CHECK(f.stats.subproblems_resumed == 0);
      }
    }
  }
}

TEST_CASE("journal: a resumed search redoes only what is missing, and drops damaged records") {
  // A finished journal is cut back to its first k records (then k plus a
  // record cut short, then k plus a record with one digit changed): the
  // resumed search redoes the rest, and ends with the uninterrupted run's
  // meshes, numbered the same way for the first ones, and its node count.
  const Problem pb = problem("block_3x1x1.mesh", 12, 6);
  const Found ref = search(pb);
  TempDir full("full");
  const Found whole = decomposed(pb, full.str(), 2, 16);
  REQUIRE(whole.stats.complete);
  const auto records = lines_of(full.path / "journal");
  REQUIRE(records.size() == whole.stats.subproblems);
  REQUIRE(records.size() > 10);
  const std::size_t k = records.size() / 3;
  for (int damage : {0, 1, 2}) {
    CAPTURE(damage);
    TempDir dir("resume");
    fs::copy_file(full.path / "plan", dir.path / "plan");
    std::vector<std::string> kept(records.begin(), records.begin() + static_cast<long>(k));
    std::string tail;
    if (damage == 1) tail = records[k].substr(0, records[k].size() / 2);  // cut short
    if (damage == 2) {
      std::string bad = records[k];
      const auto p = bad.find(' ', 5) + 1;  // the node count's first digit
      bad[p] = bad[p] == '9' ? '8' : static_cast<char>(bad[p] + 1);
      tail = bad;
    }
    write_lines(dir.path / "journal", kept, tail);
    const Found f = decomposed(pb, dir.str(), 2, 16);
    CHECK(f.stats.complete);
    CHECK(f.stats.plan_resumed);
    CHECK(f.stats.subproblems_resumed == k);
    CHECK(f.stats.warnings.size() == (damage ? 1u : 0u));
    CHECK(f.stats.solutions == ref.stats.solutions);
    CHECK(raw_meshes(f) == raw_meshes(ref));
    CHECK(f.stats.nodes == ref.stats.nodes);
    // The journal is whole again: every subproblem once, every record good.
    std::vector<std::string> warnings;
    detail::Plan plan;
    REQUIRE(detail::read_plan((dir.path / "plan").string(), &plan));
    detail::Journal j((dir.path / "journal").string(), f.stats.subproblems, &warnings, plan.id);
    CHECK(warnings.empty());
    CHECK(j.records().size() == f.stats.subproblems);
    // A resumed finished job does no work and reports the same.
    const Found again = decomposed(pb, dir.str(), 1, 16);
    CHECK(again.stats.complete);
    CHECK(again.stats.subproblems_resumed == again.stats.subproblems);
    CHECK(raw_meshes(again) == raw_meshes(ref));
    CHECK(again.stats.nodes == ref.stats.nodes);
  }
}

TEST_CASE("journal: records and subproblem lines round-trip, and damage is detected") {
  detail::SubproblemResult r;
  r.id = 7;
  r.nodes = 123456789012ull;
  r.failures = 42;
  r.propagations = 99;
  r.depth = 17;
  r.time_s = 1.25;
  r.solutions.push_back({{Hex{0, 1, 2, 3, 4, 5, 6, 7}, Hex{8, 9, 10, 11, 0, 1, 2, 3}}, 4});
  const std::string line = detail::encode_record(r);
  detail::SubproblemResult back;
  REQUIRE(detail::decode_record(line, &back));
  CHECK(back.id == 7);
  CHECK(back.nodes == r.nodes);
  CHECK(back.depth == 17);
  CHECK(back.time_s == doctest::Approx(1.25));
  REQUIRE(back.solutions.size() == 1);
  CHECK(back.solutions[0].hexes == r.solutions[0].hexes);
  CHECK(back.solutions[0].interior == 4);
  // Every byte changed, and every cut, is caught.
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    std::string bad = line;
    bad[i] = bad[i] == '1' ? '2' : '1';
    CHECK_FALSE(detail::decode_record(bad, &back));
    CHECK_FALSE(detail::decode_record(line.substr(0, i + 1), &back));
  }
  detail::Path p;
  p.words = {0, 3, 11, 22, 33, 2, 1, 44};
  p.depth = 2;
  std::uint64_t id = 0;
  detail::Path q;
  REQUIRE(detail::decode_subproblem(detail::encode_subproblem(5, p), &id, &q));
  CHECK(id == 5);
  CHECK(q.words == p.words);
  CHECK(q.depth == 2);
}

TEST_CASE("journal: a damaged plan or another job's plan is refused") {
  const Problem pb = problem("block_2x1x1.mesh", 4, 2);
  TempDir dir("plan");
  REQUIRE(decomposed(pb, dir.str(), 1, 4).stats.complete);
  const fs::path plan = dir.path / "plan";
  detail::Plan ok;
  REQUIRE(detail::read_plan(plan.string(), &ok));
  // Another job's fingerprint.
  SearchOptions so;
  so.work_dir = dir.str();
  so.fingerprint = "another";
  CHECK_THROWS_WITH_AS(run_search(pb, {}, so), doctest::Contains("made for another job"),
                       std::runtime_error);
  // One byte changed.
  std::string text;
  {
    std::ifstream f(plan, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  std::string bad = text;
  bad[text.find("expansion ") + 10] ^= 1;
  write_lines(plan, {bad});
  detail::Plan p;
  CHECK_THROWS_WITH_AS(detail::read_plan(plan.string(), &p), doctest::Contains("damaged"),
                       std::runtime_error);
  // Cut short.
  write_lines(plan, {text.substr(0, text.size() / 2)});
  CHECK_THROWS_AS(detail::read_plan(plan.string(), &p), std::runtime_error);
}
