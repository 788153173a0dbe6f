// SPDX-License-Identifier: MIT
#include "platform/output_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>

#include "platform/atomic_file.h"

namespace fs = std::filesystem;

namespace brdfbake {

DirectoryLock::DirectoryLock(const std::string& dir) : dir_(dir), fd_(open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
  if (fd_ < 0) throw OutputError("cannot lock the output directory " + dir_ + ": " + std::strerror(errno));
  // Fail at once rather than wait: a CI job blocked behind another for minutes says nothing.
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    close(fd_);
    throw OutputError(error == EWOULDBLOCK ? "cannot bake into " + dir_ + ": another bake is writing into it (it holds the directory's lock); wait for it to finish"
                                           : "cannot lock the output directory " + dir_ + ": " + std::strerror(error));
  }
}

DirectoryLock::~DirectoryLock() { close(fd_); }

void DirectoryLock::check_in_place() const {
  struct stat locked {}, now {};
  if (stat(dir_.c_str(), &now) != 0) {
    throw OutputError("cannot write into " + dir_ + ": the output directory no longer exists (removed during the bake?)");
  }
  if (fstat(fd_, &locked) != 0 || locked.st_dev != now.st_dev || locked.st_ino != now.st_ino) {
    throw OutputError("cannot write into " + dir_ + ": the output directory was replaced by another during the bake");
  }
}

namespace {

/// One spelling per file: the absolute path with its directory's links and ".." resolved.
std::string file_identity(const std::string& path) {
  const fs::path p = fs::absolute(path);
  return (fs::weakly_canonical(p.parent_path()) / p.filename()).string();
}

}  // namespace

void check_distinct(const std::vector<PlannedFile>& files) {
  std::map<std::string, const PlannedFile*> seen;
  for (const PlannedFile& f : files) {
    const auto [at, fresh] = seen.emplace(file_identity(f.path), &f);
    if (!fresh) throw OutputError(at->second->writer + " and " + f.writer + " would both write " + f.path);
  }
}

}  // namespace brdfbake
