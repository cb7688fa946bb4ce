// hexcp — search: parts shared by the engines of the driver.
#include "search/engine_parts.hpp"

#include <cmath>
#include <exception>
#include <stdexcept>

namespace hexcp {

unsigned max_threads() {
  return 64 * std::max(1u, std::thread::hardware_concurrency());
}

unsigned resolved_threads(const SearchOptions& opt) {
  return opt.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : opt.threads;
}

std::size_t split_target(const SearchOptions& opt, unsigned workers) {
  if (opt.subproblems > 0) return opt.subproblems;
  return static_cast<std::size_t>(std::max(1u, opt.split)) * std::max(1u, workers);
}

namespace detail {

void check_search_options(const SearchOptions& opt) {
  if (opt.threads > max_threads())
    throw std::invalid_argument("threads: " + std::to_string(opt.threads) + " is more than " +
                                std::to_string(max_threads()) + " (64 per core)");
  for (double s : {opt.time_limit_s, opt.progress_every_s})
    if (!(std::isfinite(s) && s >= 0 && s <= max_seconds))
      throw std::invalid_argument("a time limit or progress period must be a number of seconds "
                                  "from 0 to 1e9");
}

void run_threads(unsigned n, const std::function<void(unsigned)>& body,
                 const std::function<void()>& on_error) {
  std::mutex m;
  std::exception_ptr first;
  auto fail = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(m);
    if (!first) {
      first = e;
      if (on_error) on_error();
    }
  };
  std::vector<std::thread> team;
  team.reserve(n);
  for (unsigned i = 0; i < n; ++i) {
    try {
      team.emplace_back([&, i] {
        try {
          body(i);
        } catch (...) {
          fail(std::current_exception());
        }
      });
    } catch (...) {  // the system refused another thread
      fail(std::current_exception());
      break;
    }
  }
  for (std::thread& t : team) t.join();
  if (first) std::rethrow_exception(first);
}

ProgressReporter::ProgressReporter(double period_s, std::function<void()> report) {
  if (!(period_s > 0) || !report) return;
  // At least a millisecond, at most max_seconds (a duration beyond the
  // clock's range would wrap around and fire at once, again and again).
  const auto period = std::chrono::milliseconds(
      static_cast<long long>(std::min(std::max(period_s, 1e-3), max_seconds) * 1000));
  thread_ = std::thread([this, period, report = std::move(report)] {
    std::unique_lock<std::mutex> lock(m_);
    while (!cv_.wait_for(lock, period, [&] { return finished_; })) report();
  });
}

void ProgressReporter::stop() {
  {
    std::lock_guard<std::mutex> lock(m_);
    finished_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

ProgressReporter::~ProgressReporter() { stop(); }

}  // namespace detail

}  // namespace hexcp
