// SPDX-License-Identifier: MIT
// What a running bake shows a person on stderr: the progress line of each table (and of each trial
// of a size = "auto" search) and notes above it.
#pragma once

#include <string>

#include "brdfbake/integrate/parallel.h"

namespace brdfbake::cli {

/// A duration as a person reads it: "42 s", "7 min 05 s", "52 h 38 min".
std::string human_duration(double seconds);

/// The line "brdfbake: LABEL  42.0%  12 s, about 17 s to go" for `fraction` done after `seconds`.
std::string progress_text(const std::string& label, double fraction, double seconds, const std::string& when_done);

/// The progress line on stderr: only on a terminal, only once a stage has run for a second; none
/// of it (and no note) when not `enabled` (--quiet).
/// Each stage (a table, a trial size) has its own start, percentage and ETA.
class ProgressLine {
 public:
  /// `when_done`: what follows a table's last texel ("writing", or "comparing" for --check).
  explicit ProgressLine(bool enabled, std::string when_done = "writing");
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// The reporter of one stage; at 100 % the line says `when_done` (default: the line's own).
  ProgressFn reporter(const std::string& label, const std::string& when_done = "");

  /// A line of its own on stderr (terminal or not), above the progress line.
  void note(const std::string& line);

 private:
  void end_line();
  bool notes_;    ///< notes at all (not --quiet)
  bool enabled_;  ///< the progress line: not --quiet, and stderr is a terminal
  std::string when_done_;
  bool shown_ = false;
  size_t width_ = 0;  ///< the length of the line shown
};

}  // namespace brdfbake::cli
