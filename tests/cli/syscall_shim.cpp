// SPDX-License-Identifier: MIT
// Test support, LD_PRELOADed into brdfbake by the output-safety tests (tests/cli/interrupt_test.cpp):
// logs every fsync and rename to $BRDFBAKE_SHIM_LOG, one line each ("fsync PATH", "rename FROM TO"),
// with $BRDFBAKE_SHIM_SIGNAL = N raises signal N just before the first rename, that is inside a
// bake's commit: a signal that lands there every time, which no timed kill can promise; with
// $BRDFBAKE_SHIM_FAIL_RENAME = N the N-th rename fails with EIO.
#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <string>

namespace {

void log_line(const std::string& line) {
  const char* path = std::getenv("BRDFBAKE_SHIM_LOG");
  if (!path) return;
  const int fd = open(path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  const std::string l = line + "\n";
  if (write(fd, l.data(), l.size()) < 0) {}  // a test log: nothing to do about a failed write
  close(fd);
}

std::string path_of(int fd) {
  char buf[4096];
  const ssize_t n = readlink(("/proc/self/fd/" + std::to_string(fd)).c_str(), buf, sizeof buf);
  return n > 0 ? std::string(buf, static_cast<size_t>(n)) : "?";
}

/// Logs the rename, raises the signal asked for at the first; returns whether this rename is to
/// fail (the N-th, for $BRDFBAKE_SHIM_FAIL_RENAME = N), as a disk error would make it.
bool before_rename(const char* from, const char* to) {
  log_line(std::string("rename ") + from + " " + to);
  static int count = 0;
  if (const char* signal = std::getenv("BRDFBAKE_SHIM_SIGNAL"); signal && count == 0) raise(std::atoi(signal));
  const char* fail = std::getenv("BRDFBAKE_SHIM_FAIL_RENAME");
  if (++count != (fail ? std::atoi(fail) : 0)) return false;
  errno = EIO;
  return true;
}

template <class F>
F next(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

int fsync(int fd) {
  log_line("fsync " + path_of(fd));
  return next<int (*)(int)>("fsync")(fd);
}

int fdatasync(int fd) {
  log_line("fsync " + path_of(fd));
  return next<int (*)(int)>("fdatasync")(fd);
}

int rename(const char* from, const char* to) {
  if (before_rename(from, to)) return -1;
  return next<int (*)(const char*, const char*)>("rename")(from, to);
}

int renameat(int from_dir, const char* from, int to_dir, const char* to) {
  if (before_rename(from, to)) return -1;
  return next<int (*)(int, const char*, int, const char*)>("renameat")(from_dir, from, to_dir, to);
}

int renameat2(int from_dir, const char* from, int to_dir, const char* to, unsigned flags) {
  if (before_rename(from, to)) return -1;
  return next<int (*)(int, const char*, int, const char*, unsigned)>("renameat2")(from_dir, from, to_dir, to, flags);
}

}  // extern "C"
