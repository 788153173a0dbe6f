// SPDX-License-Identifier: MIT
#include "progress.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace brdfbake::cli {

std::string human_duration(double seconds) {
  const long s = std::lround(seconds);
  char buf[48];
  if (s < 60) std::snprintf(buf, sizeof buf, "%ld s", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%ld min %02ld s", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld h %02ld min", s / 3600, s / 60 % 60);
  return buf;
}

std::string progress_text(const std::string& label, double fraction, double seconds, const std::string& when_done) {
  // The ETA is the stage's own: its elapsed time scaled by the fraction still to do.
  const std::string rest = fraction >= 1 ? when_done
                           : fraction > 0 ? "about " + human_duration(seconds * (1 - fraction) / fraction) + " to go"
                                          : "";
  char buf[64];
  std::snprintf(buf, sizeof buf, " %6.*f%%  ", fraction < 0.01 ? 3 : 1, 100 * fraction);
  return "brdfbake: " + label + buf + human_duration(seconds) + (rest.empty() ? "" : ", " + rest);
}

ProgressLine::ProgressLine(bool enabled, std::string when_done)
    : notes_(enabled), enabled_(enabled && isatty(STDERR_FILENO)), when_done_(std::move(when_done)) {}

ProgressLine::~ProgressLine() { end_line(); }

void ProgressLine::end_line() {
  if (shown_) std::fputs("\n", stderr);
  shown_ = false;
  width_ = 0;
}

ProgressFn ProgressLine::reporter(const std::string& label, const std::string& when_done) {
  if (!enabled_) return {};
  const auto start = std::chrono::steady_clock::now();
  return [this, label, done = when_done.empty() ? when_done_ : when_done, start, last = 0.0](double fraction) mutable {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (t < 1.0 || (t - last < 0.1 && fraction < 1)) return;
    last = t;
    // Padded so that a shorter line covers the end of the longer one before it.
    const std::string text = progress_text(label, fraction, t, done);
    std::fprintf(stderr, "\r%s%*s", text.c_str(), int(width_ > text.size() ? width_ - text.size() : 0), "");
    width_ = text.size();
    std::fflush(stderr);
    shown_ = true;
  };
}

void ProgressLine::note(const std::string& line) {
  if (!notes_) return;
  end_line();
  std::fprintf(stderr, "%s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace brdfbake::cli
