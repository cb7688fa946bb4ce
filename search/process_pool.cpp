// hexcp — search: worker processes for the decomposed search.
#include "search/process_pool.hpp"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace hexcp::detail {

namespace {

/// Reads one line (with its '\n') from fd into *line, buffering in *buf;
/// false at the end of the input.
bool read_line(int fd, std::string* buf, std::string* line) {
  while (true) {
    const auto nl = buf->find('\n');
    if (nl != std::string::npos) {
      *line = buf->substr(0, nl + 1);
      buf->erase(0, nl + 1);
      return true;
    }
    char chunk[65536];
    const ssize_t k = ::read(fd, chunk, sizeof chunk);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    buf->append(chunk, static_cast<std::size_t>(k));
  }
}

[[noreturn]] void worker_main(DecomposedJob& job, DriverStop& stop, int in, int out) {
  try {
    std::unique_ptr<Gecode::Space> root = job.make_root();
    std::string buf, line;
    while (read_line(in, &buf, &line)) {
      std::uint64_t id = 0;
      Path path;
      if (!decode_subproblem(line, &id, &path)) throw std::runtime_error("a damaged subproblem line");
      SubproblemResult r;
      const bool done = job.solve(id, path, *root, stop, &r);
      if (!write_all(out, done ? encode_record(r) : "aborted " + std::to_string(id) + "\n")) _exit(0);
    }
    _exit(0);
  } catch (const std::exception& e) {
    std::string msg = std::string("error ") + e.what();
    for (char& c : msg)
      if (c == '\n') c = ' ';
    (void)write_all(out, msg + "\n");
  } catch (...) {
    (void)write_all(out, "error unknown\n");
  }
  _exit(1);
}

}  // namespace

ProcessPool::ProcessPool(DecomposedJob& job, DriverStop& stop, const SearchOptions& opt,
                         unsigned workers)
    : job_(job), stop_(stop), opt_(opt) {
  // Buffered output would be written once more by every worker.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t parent = ::getpid();
  for (unsigned i = 0; i < workers; ++i) {
    int to[2], from[2];
    if (::pipe(to) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    if (::pipe(from) != 0) {
      ::close(to[0]);
      ::close(to[1]);
      throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
      for (int fd : {to[0], to[1], from[0], from[1]}) ::close(fd);
      finish();
      throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    }
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) _exit(1);  // the parent died before the line above
      ::close(to[1]);
      ::close(from[0]);
      for (const Worker& w : w_) {  // the earlier workers' pipes
        ::close(w.to);
        ::close(w.from);
      }
      worker_main(job_, stop_, to[0], from[1]);
    }
    ::close(to[0]);
    ::close(from[1]);
    Worker w;
    w.pid = pid;
    w.to = to[1];
    w.from = from[0];
    w_.push_back(w);
  }
}

ProcessPool::~ProcessPool() { finish(); }

void ProcessPool::finish() {
  for (Worker& w : w_) {
    if (w.to >= 0) ::close(w.to);
    if (w.from >= 0) ::close(w.from);
    w.to = w.from = -1;
  }
  for (Worker& w : w_) {
    if (w.pid > 0) {
      int status;
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    w.pid = -1;
  }
}

void ProcessPool::run(const std::vector<std::uint64_t>& todo) {
  // A worker gone away must not kill the parent with SIGPIPE.
  struct IgnorePipe {
    void (*old)(int) = std::signal(SIGPIPE, SIG_IGN);
    ~IgnorePipe() { std::signal(SIGPIPE, old); }
  } ignore_pipe;
  todo_ = &todo;
  next_ = 0;
  stopping_ = signalled_ = false;
  error_.clear();
  for (Worker& w : w_) hand_out(w);
  while (poll_workers()) {
  }
  finish();
  if (!error_.empty()) throw std::runtime_error(error_);
}

void ProcessPool::hand_out(Worker& w) {
  if (!stopping_ && next_ < todo_->size()) {
    const std::uint64_t id = (*todo_)[next_++];
    if (write_all(w.to, encode_subproblem(id, job_.path(id)))) {
      w.busy = true;
      return;
    }
    fail("a worker process stopped reading");
  }
  if (w.to >= 0) ::close(w.to);  // no more work: the worker ends
  w.to = -1;
}

void ProcessPool::fail(const std::string& why) {
  if (error_.empty()) error_ = why;
  stopping_ = true;
}

void ProcessPool::stop_workers() {
  // Stop the subproblems in progress (a signal from the terminal has
  // reached the workers already; one sent to hexcp alone has not).
  signalled_ = true;
  for (Worker& w : w_)
    if (w.busy && w.pid > 0) ::kill(w.pid, SIGTERM);
  for (Worker& w : w_)
    if (!w.busy && w.to >= 0) {
      ::close(w.to);
      w.to = -1;
    }
}

bool ProcessPool::poll_workers() {
  std::vector<pollfd> fds;
  std::vector<Worker*> who;
  for (Worker& w : w_)
    if (w.from >= 0) {
      fds.push_back({w.from, POLLIN, 0});
      who.push_back(&w);
    }
  if (fds.empty()) return false;
  if (!stopping_ && ((opt_.interrupt && opt_.interrupt->load()) || job_.halt().load()))
    stopping_ = true;
  if (stopping_ && !signalled_) stop_workers();
  const int n = ::poll(fds.data(), fds.size(), 100);
  if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
  if (n <= 0) {
    if (!stopping_ && stop_.should_stop()) stopping_ = true;  // the time limit (workers stop too)
    return true;
  }
  for (std::size_t i = 0; i < fds.size(); ++i)
    if (fds[i].revents & (POLLIN | POLLHUP | POLLERR)) read_worker(*who[i]);
  return true;
}

void ProcessPool::read_worker(Worker& w) {
  // One read per readiness; complete lines are taken from the buffer.
  char chunk[65536];
  const ssize_t k = ::read(w.from, chunk, sizeof chunk);
  if (k < 0 && errno == EINTR) return;
  if (k <= 0) {  // the worker has ended
    ::close(w.from);
    w.from = -1;
    if (w.busy && !stopping_) fail("a worker process ended in the middle of a subproblem");
    w.busy = false;
    return;
  }
  w.buf.append(chunk, static_cast<std::size_t>(k));
  for (std::size_t nl; (nl = w.buf.find('\n')) != std::string::npos;) {
    const std::string line = w.buf.substr(0, nl + 1);
    w.buf.erase(0, nl + 1);
    w.busy = false;
    if (line.rfind("aborted ", 0) == 0) {
      stopping_ = true;
    } else if (line.rfind("error ", 0) == 0) {
      fail("a worker process: " + line.substr(6, line.size() - 7));
    } else if (!job_.record_line(line, "a worker process", &error_)) {
      stopping_ = true;
    }
    hand_out(w);
  }
}

}  // namespace hexcp::detail
