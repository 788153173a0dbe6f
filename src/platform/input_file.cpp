// SPDX-License-Identifier: MIT
#include "platform/input_file.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "platform/cancel.h"
#include "brdfbake/util/text.h"

namespace brdfbake {

namespace {

/// Blocks until `fd` has data or its end (a pipe whose writer has not written yet). poll() is
/// never restarted after a signal handler, whatever SA_RESTART says: a stop arrives here as EINTR.
void wait_readable(int fd) {
  pollfd p{fd, POLLIN, 0};
  while (poll(&p, 1, -1) < 0) {
    if (errno != EINTR) return;  // the read that follows reports the error
    throw_if_stopped();
  }
}

}  // namespace

InputFile::InputFile(std::string path, std::string what) : path_(std::move(path)), what_(std::move(what)) {
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, signals or not.
  while ((fd_ = ::open(path_.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)) < 0 && errno == EINTR) throw_if_stopped();
  // A missing file keeps the short message it has always had ("FILE: cannot read the recipe file").
  if (fd_ < 0) fail(errno == ENOENT ? "" : std::strerror(errno));
  struct stat st {};
  const bool known = fstat(fd_, &st) == 0;
  const int error = errno;
  regular_ = known && S_ISREG(st.st_mode);
  size_ = regular_ ? static_cast<uint64_t>(st.st_size) : 0;
  if (known && !S_ISDIR(st.st_mode)) return;
  ::close(fd_);  // the destructor does not run for a constructor that throws
  fd_ = -1;
  fail(known ? "it is a directory" : std::strerror(error));
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void InputFile::fail(const std::string& why) const {
  throw InputError(one_line(path_ + ": cannot read " + what_ + (why.empty() ? "" : ": " + why)));
}

const std::string& InputFile::read_to(uint64_t count) {
  if (regular_) bytes_.reserve(static_cast<size_t>(std::min(count, size_)));
  char buffer[1 << 16];
  while (!ended_ && bytes_.size() < count) {
    throw_if_stopped();  // a large file is read in 64 KiB steps: a stop does not wait for its end
    const size_t want = static_cast<size_t>(std::min<uint64_t>(sizeof buffer, count - bytes_.size()));
    const ssize_t got = ::read(fd_, buffer, want);
    if (got > 0) {
      bytes_.append(buffer, static_cast<size_t>(got));
    } else if (got == 0) {
      ended_ = true;  // also a FIFO that no writer has opened
    } else if (errno == EAGAIN || errno == EWOULDBLOCK) {
      wait_readable(fd_);
    } else if (errno == EINTR) {
      throw_if_stopped();
    } else {
      fail(std::strerror(errno));
    }
  }
  return bytes_;
}

std::string InputFile::read_all(uint64_t cap) {
  // A regular file states its size: refused before reading. Anything else is read up to one byte
  // past the cap, which is what tells "exactly the cap" from "more".
  if (regular_ && size_ > cap) fail(std::to_string(size_) + " bytes, more than the " + std::to_string(cap) + " it may hold");
  read_to(cap + 1);
  if (bytes_.size() > cap) fail("more than the " + std::to_string(cap) + " bytes it may hold");
  return std::move(bytes_);
}

std::string read_input(const std::string& path, uint64_t cap, const std::string& what) {
  return InputFile(path, what).read_all(cap);
}

void require_regular_input(const std::string& path, const std::string& what) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    throw InputError(one_line(path + ": cannot read " + what + ": " + std::strerror(errno)));
  }
  if (!S_ISREG(st.st_mode)) {
    throw InputError(one_line(path + ": cannot read " + what + ": not a regular file (" +
                              (S_ISDIR(st.st_mode) ? "a directory" : S_ISFIFO(st.st_mode) ? "a pipe" : "a device or socket") + ")"));
  }
}

}  // namespace brdfbake
