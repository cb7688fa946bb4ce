// hexcp — search: a work directory belongs to one run at a time.
//
// Two runs that write one work directory at once would both record the same
// subproblems and both call the search complete, and their solution files
// would overwrite each other. Every run that writes a work directory (the
// command creating or resuming a job, the decomposed search itself, the MPI
// master) holds an exclusive flock(2) on DIR/lock for as long as it runs; a
// second run is refused with the holder's pid (which the holder writes into
// the lock file). The lock is the kernel's: it goes away with the process,
// however it ends (kill -9 included), so a stale lock cannot block a resume.
// Worker processes forked by the holder share its lock.
//
// Within one process the lock is taken once per directory: acquiring it
// again (the command, then run_search) shares the first hold.
#pragma once

#include <memory>
#include <string>

namespace hexcp {

class WorkDirLock {
 public:
  /// Takes the lock of `dir` (an existing directory) for this process, or
  /// shares this process's hold of it. Throws InputError naming the
  /// directory (and the holder's pid) if another process holds it.
  static std::shared_ptr<WorkDirLock> acquire(const std::string& dir);
  ~WorkDirLock();
  WorkDirLock(const WorkDirLock&) = delete;
  WorkDirLock& operator=(const WorkDirLock&) = delete;

 private:
  WorkDirLock(std::string key, int fd) : key_(std::move(key)), fd_(fd) {}
  std::string key_;
  int fd_;
};

}  // namespace hexcp
