// hexcp — the command: the job of a resumable search.
#include "app/job.hpp"

#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mesh/io.hpp"
#include "search/journal.hpp"

namespace hexcp::app {

namespace fs = std::filesystem;

namespace {

using detail::crc32_hex;

std::string slurp(const std::string& file) {
  std::string bytes;
  if (!detail::read_file(file, &bytes)) throw std::runtime_error(file + ": cannot read");
  return bytes;
}

std::string job_file(const std::string& dir) { return (fs::path(dir) / "job").string(); }

}  // namespace

bool is_run_option(const std::string& name) {
  static const std::set<std::string> run = {
      "threads", "parallel", "time-limit", "progress", "copy-distance", "adaptive-distance",
      "json",    "quiet",    "mpi",        "work-dir", "resume",        "overwrite",
      "help"};
  return run.count(name) > 0;
}

bool has_job(const std::string& dir) { return fs::exists(job_file(dir)); }

Job create_job(const std::string& dir, const po::parsed_options& parsed, const std::string& boundary,
               const std::vector<std::string>& extra) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
  const std::string ext = fs::path(boundary).extension().string();
  const std::string copy_name = "boundary" + ext;
  const std::string bytes = slurp(boundary);
  write_atomically((fs::path(dir) / copy_name).string(), [&](std::ostream& o) { o << bytes; });
  // The kept options, one canonical "--name value..." each; paths absolute.
  std::vector<std::string> args;
  for (const po::option& o : parsed.options) {
    if (o.string_key.empty() || is_run_option(o.string_key)) continue;
    if (o.string_key == "boundary") {
      args.insert(args.begin(), copy_name);
      continue;
    }
    args.push_back("--" + o.string_key);
    for (const std::string& v : o.value)
      args.push_back(o.string_key == "output" ? fs::absolute(v).string() : v);
  }
  args.insert(args.end(), extra.begin(), extra.end());
  std::ostringstream body;
  body << "hexcp-job 1 " << HEXCP_VERSION << "\n";
  for (const std::string& a : args) {
    if (a.find('\n') != std::string::npos)
      throw std::runtime_error("an argument with a line break cannot be kept in " + job_file(dir));
    body << "arg " << a << "\n";
  }
  const std::string text = body.str();
  write_atomically(job_file(dir), [&](std::ostream& o) { o << text << "crc " << crc32_hex(text) << "\n"; });
  return read_job(dir);
}

Job read_job(const std::string& dir) {
  const std::string file = job_file(dir);
  if (!fs::exists(file))
    throw std::runtime_error(file + ": no job here (hexcp search BOUNDARY ... --work-dir " + dir +
                             " starts one)");
  const std::string all = slurp(file);
  const auto last = all.rfind("crc ");
  if (last == std::string::npos || (last > 0 && all[last - 1] != '\n') ||
      all.substr(last) != "crc " + crc32_hex(all.substr(0, last)) + "\n")
    throw std::runtime_error(file + ": the job file is damaged (checksum mismatch)");
  std::istringstream in(all.substr(0, last));
  std::string line;
  int lineno = 0;
  Job job;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1) {
      if (line.rfind("hexcp-job 1 ", 0) != 0)
        throw std::runtime_error(file + ":1: not a hexcp job file");
      if (line != std::string("hexcp-job 1 ") + HEXCP_VERSION)
        throw std::runtime_error(file + ":1: the job was started by another hexcp version (" +
                                 line.substr(12) + "; this is " + HEXCP_VERSION + ")");
      continue;
    }
    if (line.rfind("arg ", 0) != 0)
      throw std::runtime_error(file + ":" + std::to_string(lineno) + ": expected 'arg ...'");
    job.args.push_back(line.substr(4));
  }
  if (job.args.empty()) throw std::runtime_error(file + ": the job has no boundary");
  // The first argument names the boundary's copy beside the job.
  if (job.args[0].rfind("boundary.", 0) != 0 || job.args[0].find('/') != std::string::npos)
    throw std::runtime_error(file + ":2: expected the boundary's copy (boundary.EXT), found '" +
                             job.args[0].substr(0, 40) + "'");
  const std::string boundary = (fs::path(dir) / job.args[0]).string();
  std::string copy;
  try {
    copy = slurp(boundary);
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": the job's copy of the boundary: " + e.what());
  }
  job.fingerprint = crc32_hex(all) + crc32_hex(copy);
  job.args[0] = boundary;
  return job;
}

}  // namespace hexcp::app
