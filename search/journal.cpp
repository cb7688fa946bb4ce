// hexcp — search: the plan and the journal of a resumable search.
#include "search/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <boost/crc.hpp>

#include "mesh/error.hpp"
#include "mesh/io.hpp"

namespace hexcp::detail {

namespace {

/// "BODY CRC\n" with the checksum of BODY.
std::string seal(const std::string& body) { return body + " " + crc32_hex(body) + "\n"; }

/// The body of a sealed line, or false if the line is cut short or damaged.
bool unseal(const std::string& line, std::string* body) {
  std::string l = line;
  if (l.empty() || l.back() != '\n') return false;
  l.pop_back();
  const auto sp = l.rfind(' ');
  if (sp == std::string::npos || l.size() - sp - 1 != 8) return false;
  *body = l.substr(0, sp);
  return crc32_hex(*body) == l.substr(sp + 1);
}

void put_solution(std::ostream& o, const Solution& s) {
  o << ' ' << s.interior << ' ' << s.hexes.size();
  for (const Hex& h : s.hexes)
    for (int v : h) o << ' ' << v;
}

/// At most as many items as characters are left in `in` (each item takes
/// at least two, a space and a digit): a count in a damaged line cannot ask
/// for more memory than the line itself holds.
bool fits(std::istream& in, std::size_t count, std::size_t limit) {
  const std::streamsize left = std::max<std::streamsize>(in.rdbuf()->in_avail(), 0);
  return count <= limit && count <= static_cast<std::size_t>(left);
}

bool get_solution(std::istream& in, Solution* s) {
  std::size_t nh = 0;
  if (!(in >> s->interior >> nh) || s->interior < 0 || !fits(in, nh, 1u << 20)) return false;
  s->hexes.assign(nh, Hex{});
  for (Hex& h : s->hexes)
    for (int& v : h)
      if (!(in >> v) || v < 0) return false;
  return true;
}

/// Nothing but white space left.
bool at_end(std::istream& in) {
  in >> std::ws;
  return in.eof();
}

std::uint64_t micros(double s) { return static_cast<std::uint64_t>(s * 1e6 + 0.5); }

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::string crc32_hex(const std::string& bytes) {
  boost::crc_32_type c;
  c.process_bytes(bytes.data(), bytes.size());
  std::ostringstream s;
  s << std::hex << std::setw(8) << std::setfill('0') << c.checksum();
  return s.str();
}

bool read_file(const std::string& file, std::string* bytes) {
  std::error_code ec;
  const auto type = std::filesystem::status(file, ec).type();
  if (type == std::filesystem::file_type::not_found) return false;
  if (type != std::filesystem::file_type::regular)
    throw std::runtime_error(file + ": " + (type == std::filesystem::file_type::directory
                                                ? "is a directory, not a file"
                                                : "is not a regular file"));
  std::ifstream f(file, std::ios::binary);
  if (!f) throw std::runtime_error(file + ": cannot open: " + std::strerror(errno));
  std::stringstream ss;
  ss << f.rdbuf();
  if (f.bad()) throw std::runtime_error(file + ": read error");
  *bytes = ss.str();
  return true;
}

bool write_all(int fd, const std::string& bytes) {
  std::size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t k = ::write(fd, bytes.data() + off, bytes.size() - off);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    off += static_cast<std::size_t>(k);
  }
  return true;
}

std::string encode_record(const SubproblemResult& r, const std::string& plan) {
  std::ostringstream o;
  o << "done " << r.id << ' ' << r.nodes << ' ' << r.failures << ' ' << r.propagations << ' '
    << r.depth << ' ' << micros(r.time_s) << ' ' << r.solutions.size();
  for (const Solution& s : r.solutions) put_solution(o, s);
  o << " plan " << plan;
  return seal(o.str());
}

bool decode_record(const std::string& line, SubproblemResult* r, std::string* plan) {
  std::string body;
  if (!unseal(line, &body)) return false;
  std::istringstream in(body);
  std::string tag, plan_tag, plan_id;
  std::uint64_t us = 0;
  std::size_t ns = 0;
  if (!(in >> tag >> r->id >> r->nodes >> r->failures >> r->propagations >> r->depth >> us >> ns) ||
      tag != "done" || !fits(in, ns, 1u << 30))
    return false;
  r->time_s = static_cast<double>(us) * 1e-6;
  r->solutions.assign(ns, Solution{});
  for (Solution& s : r->solutions)
    if (!get_solution(in, &s)) return false;
  if (!(in >> plan_tag >> plan_id) || plan_tag != "plan") return false;
  if (plan) *plan = plan_id;
  return at_end(in);
}

std::string encode_subproblem(std::uint64_t id, const Path& p) {
  std::ostringstream o;
  o << "sub " << id << ' ' << p.depth << ' ' << p.words.size();
  for (unsigned w : p.words) o << ' ' << w;
  return seal(o.str());
}

bool decode_subproblem(const std::string& line, std::uint64_t* id, Path* p) {
  std::string body;
  if (!unseal(line, &body)) return false;
  std::istringstream in(body);
  std::string tag;
  std::size_t n = 0;
  if (!(in >> tag >> *id >> p->depth >> n) || tag != "sub" || !fits(in, n, 1u << 26)) return false;
  p->words.assign(n, 0);
  for (unsigned& w : p->words)
    if (!(in >> w)) return false;
  return at_end(in);
}

void write_plan(const std::string& file, Plan* plan) {
  std::ostringstream o;
  o << "hexcp-plan 1\n"
    << "fingerprint " << plan->fingerprint << "\n"
    << "expansion " << plan->nodes << ' ' << plan->failures << ' ' << plan->propagations << ' '
    << plan->depth << ' ' << micros(plan->time_s) << "\n"
    << "solutions " << plan->solutions.size() << "\n";
  for (const Solution& s : plan->solutions) {
    o << "s";
    put_solution(o, s);
    o << "\n";
  }
  o << "subproblems " << plan->subproblems.size() << "\n";
  for (std::size_t i = 0; i < plan->subproblems.size(); ++i)
    o << encode_subproblem(i, plan->subproblems[i]);
  const std::string body = o.str();
  plan->id = crc32_hex(body);
  write_atomically(file, [&](std::ostream& out) { out << body << "crc " << plan->id << "\n"; });
}

bool read_plan(const std::string& file, Plan* plan) {
  std::string all;
  if (!read_file(file, &all)) return false;
  auto damaged = [&](const std::string& why) {
    return std::runtime_error(file + ": the plan is damaged (" + why +
                              "); delete it and the journal beside it to start the job again");
  };
  // The last line is "crc X" over everything before it.
  if (all.size() < 13 || all.back() != '\n') throw damaged("it is cut short");
  const auto last = all.rfind("\ncrc ", all.size() - 2);
  if (last == std::string::npos) throw damaged("no checksum line");
  const std::string body = all.substr(0, last + 1);
  plan->id = crc32_hex(body);
  if (all.substr(last + 1) != "crc " + plan->id + "\n") throw damaged("checksum mismatch");
  std::istringstream in(body);
  std::string line;
  int lineno = 0;
  auto next = [&]() -> std::istringstream {
    if (!std::getline(in, line)) throw damaged("it ends early");
    ++lineno;
    return std::istringstream(line);
  };
  auto bad = [&](const char* what) {
    return damaged(std::string(what) + " at line " + std::to_string(lineno));
  };
  std::string tag;
  int version = 0;
  if (!(next() >> tag >> version) || tag != "hexcp-plan" || version != 1)
    throw bad("unknown format");
  if (!(next() >> tag >> plan->fingerprint) || tag != "fingerprint") throw bad("no fingerprint");
  {
    std::uint64_t us = 0;
    std::istringstream l = next();
    if (!(l >> tag >> plan->nodes >> plan->failures >> plan->propagations >> plan->depth >> us) ||
        tag != "expansion")
      throw bad("no expansion statistics");
    plan->time_s = static_cast<double>(us) * 1e-6;
  }
  std::size_t n = 0;
  if (!(next() >> tag >> n) || tag != "solutions") throw bad("no solution count");
  if (!fits(in, n, 1u << 30)) throw bad("a solution count beyond the file");
  plan->solutions.assign(n, Solution{});
  for (Solution& s : plan->solutions) {
    std::istringstream l = next();
    if (!(l >> tag) || tag != "s" || !get_solution(l, &s) || !at_end(l)) throw bad("bad solution");
  }
  if (!(next() >> tag >> n) || tag != "subproblems") throw bad("no subproblem count");
  if (!fits(in, n, 1u << 30)) throw bad("a subproblem count beyond the file");
  plan->subproblems.assign(n, Path{});
  for (std::size_t i = 0; i < n; ++i) {
    next();
    std::uint64_t id = 0;
    if (!decode_subproblem(line + "\n", &id, &plan->subproblems[i]) || id != i) throw bad("bad subproblem");
  }
  if (std::getline(in, line)) throw damaged("extra lines after the subproblems");
  return true;
}

Journal::Journal(std::string file, std::size_t subproblems, std::vector<std::string>* warnings,
                 std::string plan)
    : file_(std::move(file)), plan_(std::move(plan)), done_(subproblems, false) {
  bool rewrite = false;
  if (load(warnings, &rewrite) && rewrite)
    write_atomically(file_, [&](std::ostream& o) {
      for (const SubproblemResult& r : records_) o << encode_record(r, plan_);
    });
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(file_ + ": cannot open the journal: " + std::strerror(errno));
  last_sync_ = now_s();
}

bool Journal::load(std::vector<std::string>* warnings, bool* rewrite) {
  std::string all;
  if (!read_file(file_, &all)) return false;
  std::size_t pos = 0;
  for (int lineno = 1; pos < all.size(); ++lineno) {
    const auto nl = all.find('\n', pos);
    const std::string line =
        all.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos + 1);
    pos = nl == std::string::npos ? all.size() : nl + 1;
    const std::string at = file_ + ":" + std::to_string(lineno);
    SubproblemResult r;
    std::string plan, why;
    if (!decode_record(line, &r, &plan))
      why = line.back() == '\n' ? "its checksum or form is wrong" : "it is cut short";
    else if (plan != plan_)
      throw InputError(at + ": a record of another plan (" + plan + "; the plan beside it is " +
                       plan_ + "): this journal was not made with this plan, and its subproblem "
                       "ids would name other subproblems; it is not merged (move it away to "
                       "search the job again)");
    else if (r.id >= done_.size())
      why = "subproblem " + std::to_string(r.id) + " is not in the plan";
    else if (done_[r.id]) {
      warnings->push_back(at + ": record dropped (subproblem " + std::to_string(r.id) +
                          " is recorded twice; the first record counts)");
      *rewrite = true;
      continue;
    }
    if (!why.empty()) {
      warnings->push_back(at + ": record dropped (" + why + "); its subproblem will be redone");
      *rewrite = true;
      continue;
    }
    done_[r.id] = true;
    records_.push_back(std::move(r));
  }
  return true;
}

Journal::~Journal() {
  if (fd_ >= 0) {
    ::fsync(fd_);
    ::close(fd_);
  }
}

void Journal::append(const SubproblemResult& r) {
  if (!write_all(fd_, encode_record(r, plan_)))
    throw std::runtime_error(file_ + ": cannot append to the journal: " + std::strerror(errno));
  if (r.id < done_.size()) done_[r.id] = true;
  if (now_s() - last_sync_ >= 1.0) sync();
}

void Journal::sync() {
  ::fdatasync(fd_);
  last_sync_ = now_s();
}

}  // namespace hexcp::detail
