// SPDX-License-Identifier: MIT
// Reading an input file (a table, a recipe, a preset) whatever the path names: a regular file is
// read by its size, checked against a cap before anything is allocated; a pipe, /dev/stdin or a
// device is read until its end and refused once past the cap (so /dev/zero cannot fill memory).
// Files are opened O_NONBLOCK, so that a FIFO without a writer cannot hang the open; reads that a
// signal interrupts (SIGINT, SIGTERM: no SA_RESTART, see cli/main.cpp) stop with Interrupted.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "brdfbake/errors.h"

namespace brdfbake {

/// An input that cannot be read as one: missing, a directory, larger than its cap, a read error.
/// The message is one line, starting with the path.
struct InputError : UserError {
  using UserError::UserError;
};

/// An input file opened for reading; `what` names it in messages ("the recipe file").
class InputFile {
 public:
  InputFile(std::string path, std::string what);
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  /// Whether the path is a regular file (its size is then known before reading).
  bool regular() const { return regular_; }
  /// Reads until `count` bytes have been read in all or the input ends; returns all read so far.
  const std::string& read_to(uint64_t count);
  /// Reads the rest and returns every byte; InputError if the input holds more than `cap` bytes.
  std::string read_all(uint64_t cap);

 private:
  [[noreturn]] void fail(const std::string& why) const;
  std::string path_, what_;
  int fd_ = -1;
  bool regular_ = false, ended_ = false;
  uint64_t size_ = 0;  ///< a regular file's size
  std::string bytes_;
};

/// The bytes of the input at `path`, at most `cap` of them (InputFile::read_all).
std::string read_input(const std::string& path, uint64_t cap, const std::string& what);

/// Throws InputError unless `path` names a regular file (links followed): for an input that a
/// library opens by its path (an OpenColorIO config), where a FIFO would block it forever.
void require_regular_input(const std::string& path, const std::string& what);

}  // namespace brdfbake
