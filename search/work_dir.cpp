// hexcp — search: the lock of a work directory.
#include "search/work_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>

#include "mesh/error.hpp"

namespace hexcp {

namespace {

std::mutex g_registry_mutex;
std::map<std::string, std::weak_ptr<WorkDirLock>> g_registry;  // this process's holds

/// The pid the holder wrote into the lock file, or "unknown".
std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t k = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = k > 0 ? std::string(buf, static_cast<std::size_t>(k)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos ? "unknown" : pid;
}

}  // namespace

std::shared_ptr<WorkDirLock> WorkDirLock::acquire(const std::string& dir) {
  std::error_code ec;
  const std::string key = std::filesystem::weakly_canonical(dir, ec).string();
  std::lock_guard<std::mutex> guard(g_registry_mutex);
  if (auto held = g_registry[key].lock()) return held;
  const std::string file = (std::filesystem::path(dir) / "lock").string();
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError(file + ": cannot open the work directory's lock: " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    const std::string pid = holder_of(fd);
    ::close(fd);
    if (e == EWOULDBLOCK)
      throw InputError(dir + ": the work directory is in use by another hexcp run (pid " + pid +
                       "): a work directory belongs to one run at a time; wait for that run to "
                       "end, or stop it, then resume");
    throw InputError(file + ": cannot lock the work directory: " + std::strerror(e));
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) < 0) {
    // The lock holds all the same; only the message for others suffers.
  }
  std::shared_ptr<WorkDirLock> lock(new WorkDirLock(key, fd));
  g_registry[key] = lock;
  return lock;
}

WorkDirLock::~WorkDirLock() {
  std::lock_guard<std::mutex> guard(g_registry_mutex);
  ::close(fd_);  // releases the flock
  if (g_registry[key_].expired()) g_registry.erase(key_);
}

}  // namespace hexcp
