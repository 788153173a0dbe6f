// SPDX-License-Identifier: MIT
// The base of every error that is the user's to fix (a malformed recipe, a bad option, an
// unreadable input, an output that cannot be written), as against a bug (InternalError, tables/bake.h).
#pragma once

#include <stdexcept>
#include <string>

namespace brdfbake {

/// Bad input: the message is one line saying what and where; the process exits with exit_code().
struct UserError : std::runtime_error {
  explicit UserError(const std::string& what, int exit_code = 2) : std::runtime_error(what), exit_code_(exit_code) {}
  explicit UserError(const char* what) : UserError(std::string(what)) {}
  /// 2 unless the thrower says otherwise.
  int exit_code() const { return exit_code_; }

 private:
  int exit_code_;
};

}  // namespace brdfbake
