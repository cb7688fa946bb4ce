// hexcp tests: a deterministic mutational fuzzer over the readers.
//
//   hexcp_fuzz SOURCE_DIR HEXCP_BINARY [--mutants N] [--seed S] [--spawn-every K]
//
// Seeds: the bundled boundaries (.mesh, and each converted to .obj and .off),
// the structured solutions of examples/data/grids/, a job file, and the plan
// and journal of a small decomposed search. Each mutant (1 to 4 mutations:
// bit flips, interesting bytes, deleted, duplicated or swapped ranges and
// lines, cuts, numbers replaced by edge values (anywhere, or in a line
// chosen by its kind, so that header counts are hit), stray keywords) is fed to
// the reader in this process, and then to what the command does next with
// what it read (the surface's validation; the mesh check, topology and
// shelling of a solution). Job, plan and journal mutants are re-sealed
// (their checksums recomputed) half of the time, so that the parsers behind
// the checksums are reached too.
//
// A mutant passes when the reader returns, or throws InputError or
// std::runtime_error with a message naming the file: what the command turns
// into exit 2 (or 1) with that message. Anything else (another exception, a
// crash, a sanitizer report) fails the test. Every K-th mesh mutant is also
// given to the hexcp binary itself (info, or check for solutions), which
// must exit 0, 1 or 2, with a message on stderr when it is not 0.
//
// Run by ctest as fuzz.readers (in the sanitizer build too); the same seed
// gives the same mutants.
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <iostream>
#include <sstream>
#include <string>
#include <typeinfo>
#include <vector>

#include "app/job.hpp"
#include "mesh/ball_test.hpp"
#include "mesh/error.hpp"
#include "mesh/hex_mesh.hpp"
#include "mesh/io.hpp"
#include "mesh/quad_mesh.hpp"
#include "mesh/topology.hpp"
#include "search/driver.hpp"
#include "search/journal.hpp"

namespace fs = std::filesystem;
using namespace hexcp;

namespace {

/// splitmix64: the same numbers on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }

 private:
  std::uint64_t s_;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f << bytes;
}

// ---------------------------------------------------------------------------
// Mutations.

const char* const interesting_numbers[] = {"-1", "0", "1", "-0", "2147483647", "2147483648",
                                           "-2147483649", "4294967295", "99999999999999999999",
                                           "1e308", "1e999", "nan", "inf", "0x10", "+5", "3.5"};
const char* const keywords[] = {"End\n", "Vertices\n", "Quadrilaterals\n", "Hexahedra 99999999\n",
                                "Vertices 2147483647\n", "Edges 1\n1 2 0\n", "# comment\n",
                                "\xef\xbb\xbf", "f 1 2 3 4\n", "v 0 0 0\n", "OFF\n"};

/// The [begin, end) ranges of the tokens (maximal runs of non-space bytes).
std::vector<std::pair<std::size_t, std::size_t>> tokens(const std::string& s) {
  std::vector<std::pair<std::size_t, std::size_t>> t;
  for (std::size_t i = 0; i < s.size();) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t b = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > b) t.emplace_back(b, i);
  }
  return t;
}

/// A token of a line replaced by an edge value, the line chosen by kind
/// first (its first word: each kind of line is as likely, so that the one
/// header line with a count is hit as often as the many element lines).
void mutate_line_of_a_kind(std::string& s, Random& r) {
  std::map<std::string, std::vector<std::size_t>> kinds;  // first word -> line starts
  for (std::size_t b = 0; b < s.size();) {
    const std::size_t e = std::min(s.find('\n', b), s.size());
    const auto t = tokens(s.substr(b, e - b));
    if (!t.empty()) kinds[s.substr(b + t[0].first, t[0].second - t[0].first)].push_back(b);
    b = e + 1;
  }
  if (kinds.empty()) return;
  auto kind = kinds.begin();
  std::advance(kind, static_cast<long>(r.below(kinds.size())));
  const std::size_t b = kind->second[r.below(kind->second.size())];
  const std::size_t e = std::min(s.find('\n', b), s.size());
  const auto t = tokens(s.substr(b, e - b));
  const auto [tb, te] = t[r.below(t.size())];
  s.replace(b + tb, te - tb, interesting_numbers[r.below(std::size(interesting_numbers))]);
}

void mutate_once(std::string& s, Random& r) {
  const std::size_t n = s.size();
  switch (r.below(10)) {
    case 0:  // flip a bit
      if (n) s[r.below(n)] ^= static_cast<char>(1u << r.below(8));
      break;
    case 1: {  // an interesting byte
      static const char bytes[] = {'\0', '\n', ' ', '-', '9', '#', '\xff', '\xef', '\r', '.'};
      if (n) s[r.below(n)] = bytes[r.below(sizeof bytes)];
      break;
    }
    case 2:  // delete a range
      if (n) s.erase(r.below(n), 1 + r.below(std::min<std::size_t>(n, 64)));
      break;
    case 3: {  // duplicate a range
      if (!n) break;
      const std::size_t b = r.below(n), len = 1 + r.below(std::min<std::size_t>(n - b, 200));
      s.insert(r.below(n + 1), s.substr(b, len));
      break;
    }
    case 4:  // cut short
      s.resize(r.below(n + 1));
      break;
    case 5: {  // a number replaced by an edge value
      const auto t = tokens(s);
      if (t.empty()) break;
      const auto [b, e] = t[r.below(t.size())];
      s.replace(b, e - b, interesting_numbers[r.below(std::size(interesting_numbers))]);
      break;
    }
    case 6:  // a stray keyword
      s.insert(r.below(n + 1), keywords[r.below(std::size(keywords))]);
      break;
    case 7: {  // swap two lines
      std::vector<std::string> lines;
      std::istringstream in(s);
      for (std::string l; std::getline(in, l);) lines.push_back(l + "\n");
      if (lines.size() < 2) break;
      std::swap(lines[r.below(lines.size())], lines[r.below(lines.size())]);
      s.clear();
      for (auto& l : lines) s += l;
      break;
    }
    case 8:
      mutate_line_of_a_kind(s, r);
      break;
    default: {  // a token repeated many times
      const auto t = tokens(s);
      if (t.empty()) break;
      const auto [b, e] = t[r.below(t.size())];
      std::string rep;
      for (int i = 0; i < 500; ++i) rep += s.substr(b, e - b) + " ";
      s.insert(e, " " + rep);
    }
  }
}

std::string mutate(const std::string& seed, Random& r) {
  std::string s = seed;
  const std::size_t k = 1 + r.below(4);
  for (std::size_t i = 0; i < k; ++i) mutate_once(s, r);
  return s;
}

/// Recomputes the checksums of a sealed line file (journal: "BODY CRC"
/// per line) or a file sealed by a last "crc X" line (job, plan).
std::string reseal_lines(const std::string& s) {
  std::string out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) {
    const auto sp = l.rfind(' ');
    const std::string body = sp == std::string::npos ? l : l.substr(0, sp);
    out += body + " " + detail::crc32_hex(body) + "\n";
  }
  return out;
}

std::string reseal_file(const std::string& s) {
  const auto at = s.rfind("crc ");
  const std::string body = at == std::string::npos ? s : s.substr(0, at);
  return body + "crc " + detail::crc32_hex(body) + "\n";
}

// ---------------------------------------------------------------------------
// What a mutant is given to.

struct Outcome {
  long ok = 0, refused = 0;
  std::vector<std::string> failures;
};

/// Runs `read`; a pass is a return, or InputError / runtime_error with a
/// message that names `file`.
void judge(const std::string& what, const std::string& file, const std::function<void()>& read,
           Outcome& out) {
  try {
    read();
    ++out.ok;
    return;
  } catch (const std::runtime_error& e) {  // InputError is one
    const std::string msg = e.what();
    if (msg.find(file) != std::string::npos) {
      ++out.refused;
      return;
    }
    out.failures.push_back(what + ": a message that does not name " + file + ": " + msg);
  } catch (const std::exception& e) {
    out.failures.push_back(what + ": " + typeid(e).name() + ": " + e.what());
  } catch (...) {
    out.failures.push_back(what + ": an exception that is no std::exception");
  }
}

/// hexcp ARGS... must exit 0, 1 or 2, with a message on stderr when not 0.
void spawn(const std::string& hexcp, const std::vector<std::string>& args, const fs::path& err,
           Outcome& out) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen(err.c_str(), "w", stderr);
    std::vector<char*> argv{const_cast<char*>(hexcp.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(hexcp.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  const std::string cmd = "hexcp " + args[0] + " " + args.back();
  if (!WIFEXITED(status)) {
    out.failures.push_back(cmd + ": ended by signal " + std::to_string(WTERMSIG(status)));
    return;
  }
  const int code = WEXITSTATUS(status);
  if (code > 2) out.failures.push_back(cmd + ": exit " + std::to_string(code) + ": " + slurp(err));
  else if (code != 0 && slurp(err).empty())
    out.failures.push_back(cmd + ": exit " + std::to_string(code) + " without a message");
}

/// A boundary file: read, then validated as a closed surface.
void read_boundary(const std::string& file) { (void)QuadMesh::from_data(read_mesh(file)); }

/// A solution file against `boundary`: read, checked, its topology and a
/// short shelling.
void read_solution(const QuadMesh& boundary, const std::string& file) {
  const MeshData d = read_mesh(file);
  const int nv = static_cast<int>(d.points.size());
  const HexMeshReport r = check_hex_mesh(boundary, d.hexes, nv);
  (void)check_topology(boundary.quads(), d.hexes, nv);
  if (r.valid) (void)ball_by_shelling(d.hexes, 2000);
}

struct Seeds {
  std::vector<std::pair<std::string, std::string>> surfaces;  ///< (extension, bytes)
  std::vector<std::pair<QuadMesh, std::string>> solutions;    ///< (boundary, bytes)
  std::string job, boundary_copy, plan, journal;
  std::size_t subproblems = 0;
  std::string plan_id;
};

Seeds make_seeds(const fs::path& src, const fs::path& work) {
  Seeds s;
  const fs::path data = src / "examples" / "data";
  for (const char* name : {"cube", "block_2x1x1", "block_2x2x1", "pyramid", "spindle", "torus_ring"}) {
    const std::string mesh = (data / (std::string(name) + ".mesh")).string();
    s.surfaces.emplace_back(".mesh", slurp(mesh));
    for (const char* ext : {".obj", ".off"}) {
      const fs::path p = work / (std::string(name) + ext);
      write_mesh(p.string(), read_mesh(mesh));
      s.surfaces.emplace_back(ext, slurp(p));
    }
    const fs::path grid = data / "grids" / (std::string(name) + ".mesh");
    if (fs::exists(grid)) s.solutions.emplace_back(QuadMesh::from_data(read_mesh(mesh)), slurp(grid));
  }
  // A job as `hexcp search --work-dir` writes it.
  std::string body = std::string("hexcp-job 1 ") + HEXCP_VERSION +
                     "\narg boundary.mesh\narg --max-hexes\narg 4\narg --max-interior-vertices\n"
                     "arg 2\narg --split\narg 4\narg --subproblems\narg 8\narg --front\narg first\n";
  s.job = body + "crc " + detail::crc32_hex(body) + "\n";
  s.boundary_copy = slurp(data / "block_2x1x1.mesh");
  // A plan and a journal from a small decomposed search.
  SearchOptions so;
  so.split = 4;
  so.work_dir = (work / "wd").string();
  so.fingerprint = "fuzz";
  fs::create_directories(so.work_dir);
  const Problem pb(QuadMesh::from_data(read_mesh((data / "block_3x1x1.mesh").string())), Limits{7, 4});
  const SearchStats st = run_search(pb, ModelOptions{}, so);
  // The times of the plan and the records zeroed, so that the seeds, and
  // so the mutants, are the same in every run.
  detail::Plan plan;
  detail::read_plan((work / "wd" / "plan").string(), &plan);
  plan.time_s = 0;
  detail::write_plan((work / "plan").string(), &plan);
  s.plan = slurp(work / "plan");
  s.plan_id = plan.id;
  std::istringstream records(slurp(work / "wd" / "journal"));
  for (std::string line; std::getline(records, line);) {
    detail::SubproblemResult r;
    if (!detail::decode_record(line + "\n", &r)) throw std::runtime_error("a damaged seed record");
    r.time_s = 0;
    s.journal += detail::encode_record(r, plan.id);
  }
  s.subproblems = st.subproblems;
  return s;
}

struct Options {
  fs::path src;
  std::string hexcp;
  long mutants = 3000;
  std::uint64_t seed = 13;
  long spawn_every = 100;
};

void fuzz_files(const Seeds& seeds, const Options& o, const fs::path& work, Random& r,
                Outcome& out) {
  const long files = o.mutants * 3 / 4;
  for (long i = 0; i < files; ++i) {
    const bool solution = i % 4 == 3;
    std::string stem = "m";  // (not "m" + ...: g++ 12 warns there, wrongly, under -O2)
    stem += std::to_string(i);
    const std::string name = (work / stem).string();
    if (solution) {
      const auto& [b, bytes] = seeds.solutions[r.below(seeds.solutions.size())];
      const std::string file = name + ".mesh";
      spit(file, mutate(bytes, r));
      judge("solution " + file, file, [&] { read_solution(b, file); }, out);
      if (o.spawn_every > 0 && i % o.spawn_every == 3) {
        const std::string bfile = work / "boundary.mesh";
        write_mesh(bfile, b.to_data());
        spawn(o.hexcp, {"check", "--topology", bfile, file}, work / "err", out);
      }
    } else {
      const auto& [ext, bytes] = seeds.surfaces[r.below(seeds.surfaces.size())];
      const std::string file = name + ext;
      spit(file, mutate(bytes, r));
      judge("boundary " + file, file, [&] { read_boundary(file); }, out);
      if (o.spawn_every > 0 && i % o.spawn_every == 0) spawn(o.hexcp, {"info", file}, work / "err", out);
    }
    fs::remove(name + ".mesh");
    fs::remove(name + ".obj");
    fs::remove(name + ".off");
  }
}

void fuzz_work_dir_files(const Seeds& seeds, const Options& o, const fs::path& work, Random& r,
                         Outcome& out) {
  const fs::path dir = work / "job";
  fs::create_directories(dir);
  spit(dir / "boundary.mesh", seeds.boundary_copy);
  const long files = o.mutants - o.mutants * 3 / 4;
  for (long i = 0; i < files; ++i) {
    const bool reseal = r.below(2) == 0;
    switch (i % 3) {
      case 0: {
        const std::string m = mutate(seeds.job, r);
        spit(dir / "job", reseal ? reseal_file(m) : m);
        judge("job", (dir / "job").string(), [&] { (void)app::read_job(dir.string()); }, out);
        break;
      }
      case 1: {
        const std::string m = mutate(seeds.plan, r);
        spit(dir / "plan", reseal ? reseal_file(m) : m);
        detail::Plan p;
        judge("plan", (dir / "plan").string(), [&] { (void)detail::read_plan((dir / "plan").string(), &p); }, out);
        break;
      }
      default: {
        const std::string m = mutate(seeds.journal, r);
        spit(dir / "journal", reseal ? reseal_lines(m) : m);
        std::vector<std::string> warnings;
        judge("journal", (dir / "journal").string(), [&] {
          detail::Journal j((dir / "journal").string(), seeds.subproblems, &warnings, seeds.plan_id);
        }, out);
      }
    }
  }
}

bool parse_options(int argc, char** argv, Options* o) {
  if (argc < 3) return false;
  o->src = argv[1];
  o->hexcp = argv[2];
  for (int i = 3; i + 1 < argc; i += 2) {
    const long v = std::atol(argv[i + 1]);
    if (!std::strcmp(argv[i], "--mutants") && v > 0) o->mutants = v;
    else if (!std::strcmp(argv[i], "--seed") && v >= 0) o->seed = static_cast<std::uint64_t>(v);
    else if (!std::strcmp(argv[i], "--spawn-every") && v >= 0) o->spawn_every = v;
    else return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse_options(argc, argv, &o)) {
    std::fprintf(stderr, "usage: hexcp_fuzz SOURCE_DIR HEXCP_BINARY [--mutants N] [--seed S] "
                         "[--spawn-every K]\n");
    return 2;
  }
  const fs::path work = fs::temp_directory_path() / ("hexcp-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(work);
  Outcome out;
  try {
    const Seeds seeds = make_seeds(o.src, work);
    Random r(o.seed);
    fuzz_files(seeds, o, work, r, out);
    fuzz_work_dir_files(seeds, o, work, r, out);
  } catch (const std::exception& e) {
    out.failures.push_back(std::string("the fuzzer itself: ") + e.what());
  }
  fs::remove_all(work);
  for (std::size_t i = 0; i < out.failures.size() && i < 20; ++i)
    std::fprintf(stderr, "FAIL: %s\n", out.failures[i].c_str());
  std::printf("fuzz: %ld mutants (seed %llu): %ld read, %ld refused with a message, %zu failures\n",
              o.mutants, static_cast<unsigned long long>(o.seed), out.ok, out.refused,
              out.failures.size());
  return out.failures.empty() ? 0 : 1;
}
