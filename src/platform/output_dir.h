// SPDX-License-Identifier: MIT
// The output directory of a bake: one bake at a time (a lock held from before the stale-temporary
// sweep until after the commit), and every file the bake will write distinct from every other.
#pragma once

#include <string>
#include <vector>

namespace brdfbake {

/// An exclusive flock(2) on the directory itself (no lock file: a refused bake leaves the
/// directory exactly as it was). The kernel drops it when the process ends, however it ends.
class DirectoryLock {
 public:
  /// Locks `dir` or throws OutputError at once, naming it, when another bake holds it.
  explicit DirectoryLock(const std::string& dir);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

  /// Throws OutputError unless `dir` still names the directory locked (it may have been removed,
  /// or replaced, during the bake).
  void check_in_place() const;

 private:
  std::string dir_;
  int fd_;
};

/// A file a bake will write and what writes it ("table 'a' (png)", "--report", "the manifest").
struct PlannedFile {
  std::string path;
  std::string writer;
};

/// Throws OutputError naming both writers if two planned files are one file (the same path after
/// resolving the directories' links and "..").
void check_distinct(const std::vector<PlannedFile>& files);

}  // namespace brdfbake
